#include "core/calibration.hpp"

#include <cmath>

namespace hlpm {

LatticeElasticity lattice_elasticity(double S0, double S_phi, double r0) {
  const double kappa = std::sqrt(3.0) / 2.0 * S0;
  const double mu = std::sqrt(3.0) / 4.0 * S0 + 1.5 * std::sqrt(3.0) * S_phi / r0;
  return {4.0 * kappa * mu / (kappa + mu) / r0, (kappa - mu) / (kappa + mu)};
}

double lattice_exact_bond_modulus(double youngs_modulus, double poisson_ratio) {
  return youngs_modulus / (std::sqrt(3.0) * (1.0 - poisson_ratio));
}

double bond_fracture_energy(double fracture_energy_erg_cm2, double r0) {
  const double thickness = r0;
  const double bonds_cut_per_length = 2.0 / r0;
  return fracture_energy_erg_cm2 * thickness / bonds_cut_per_length;
}

double lattice_fracture_energy(double bond_energy_erg, double r0) {
  return bond_energy_erg / bond_fracture_energy(1.0, r0);
}

}  // namespace hlpm
