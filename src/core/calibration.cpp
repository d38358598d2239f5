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

}  // namespace hlpm
