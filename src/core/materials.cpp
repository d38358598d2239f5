#include "core/materials.hpp"

#include <cmath>

namespace hlpm {

LennardJonesLaw lennard_jones_from_G(double p, double q, double r0, double G) {
  LennardJonesLaw lj;
  lj.p = p;
  lj.q = q;
  lj.r0 = r0;
  lj.G = G;
  lj.H = G * std::pow(r0, q - p);
  return lj;
}

LennardJonesLaw lennard_jones_from_modulus(double p, double q, double r0, double E_dyn_cm2) {
  return lennard_jones_from_G(p, q, r0, E_dyn_cm2 * std::pow(r0, p + 2) / (q - p));
}

LinearBrittleLaw linear_brittle_from_modulus(double r0, double E_dyn_cm2, double sigma_TS_dyn_cm2,
                                             double sigma_C_dyn_cm2) {
  LinearBrittleLaw lb;
  lb.r0 = r0;
  lb.S0 = E_dyn_cm2 * r0;
  lb.rt = r0 * (1.0 + sigma_TS_dyn_cm2 / E_dyn_cm2);
  lb.rc = sigma_C_dyn_cm2 > 0 ? r0 * (1.0 - sigma_C_dyn_cm2 / E_dyn_cm2) : 0.0;
  return lb;
}

double particle_mass(double density_g_cm3, double r0) {
  return density_g_cm3 * (std::sqrt(3.0) / 2.0) * r0 * r0 * r0;
}

}  // namespace hlpm
