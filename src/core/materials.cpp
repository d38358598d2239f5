#include "core/materials.hpp"

#include <cmath>

namespace hlpm {

double particle_mass(double density_g_cm3, double r0) {
  return density_g_cm3 * (std::sqrt(3.0) / 2.0) * r0 * r0 * r0;
}

}  // namespace hlpm
