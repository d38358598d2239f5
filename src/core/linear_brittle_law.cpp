#include "core/linear_brittle_law.hpp"

#include <cmath>

namespace hlpm {

LinearBrittleLaw linear_brittle_from_modulus(double r0, double E_dyn_cm2, double sigma_TS_dyn_cm2,
                                             double sigma_C_dyn_cm2) {
  LinearBrittleLaw lb;
  lb.r0 = r0;
  lb.S0 = E_dyn_cm2 * r0;
  lb.rt = r0 * (1.0 + sigma_TS_dyn_cm2 / E_dyn_cm2);
  lb.rc = sigma_C_dyn_cm2 > 0 ? r0 * (1.0 - sigma_C_dyn_cm2 / E_dyn_cm2) : 0.0;
  return lb;
}

double linear_brittle_failure_strain(double S0, double r0, double W_erg) { return std::sqrt(2.0 * W_erg / (S0 * r0 * r0)); }

}  // namespace hlpm
