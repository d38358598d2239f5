#include "core/cohesive_law.hpp"

namespace hlpm {

double CohesiveLaw::secant(double kappa) const {
  const double s = peak_strain * (ultimate_strain - kappa) / (kappa * (ultimate_strain - peak_strain));
  return s > 0 ? s : 0.0;
}

double CohesiveLaw::force(double r, double kappa) const {
  const double e = r - r0;
  return e > 0 ? -secant(kappa) * S0 * e : -S0 * e;
}

double CohesiveLaw::energy(double r, double kappa) const {
  const double e = r - r0;
  return 0.5 * (e > 0 ? secant(kappa) : 1.0) * S0 * e * e;
}

double CohesiveLaw::dissipated(double kappa) const {
  // The envelope's work up to kappa less what the secant gives back, in closed form:
  // 1/2 S0 r0^2 eps0 epsu (kappa - eps0) / (epsu - eps0) for eps0 <= kappa <= epsu.
  return 0.5 * S0 * r0 * r0 * peak_strain * ultimate_strain * (std::min(kappa, ultimate_strain) - peak_strain) /
         (ultimate_strain - peak_strain);
}

CohesiveLaw cohesive_from_modulus(double r0, double E_dyn_cm2, double sigma_TS_dyn_cm2, double sigma_C_dyn_cm2,
                                  double bond_energy_erg) {
  CohesiveLaw c;
  c.r0 = r0;
  c.S0 = E_dyn_cm2 * r0;
  c.peak_strain = sigma_TS_dyn_cm2 / E_dyn_cm2;
  c.ultimate_strain = 2.0 * bond_energy_erg / (c.S0 * c.peak_strain * r0 * r0);
  c.rc = sigma_C_dyn_cm2 > 0 ? r0 * (1.0 - sigma_C_dyn_cm2 / E_dyn_cm2) : 0.0;
  return c;
}

}  // namespace hlpm
