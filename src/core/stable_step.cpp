#include "core/stable_step.hpp"

#include <cmath>
#include <limits>

namespace hlpm {

double stable_time_step(const std::vector<std::unique_ptr<Effect>>& effects) {
  double omega2 = 0;
  for (const auto& e : effects) omega2 += e->max_frequency_squared();
  return omega2 > 0 ? 2.0 / std::sqrt(omega2) : std::numeric_limits<double>::infinity();
}

double single_bond_time_step(double stiffness, double mass) { return 2.0 / std::sqrt(stiffness / mass); }

double lattice_time_step(double stiffness, double mass) { return 2.0 / std::sqrt(6.0 * stiffness / mass); }

}  // namespace hlpm
