#include "core/stable_step.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <limits>

namespace hlpm {

double stable_time_step(const std::vector<std::unique_ptr<Effect>>& effects) {
  double omega2 = 0;
  for (const auto& e : effects) omega2 += e->max_frequency_squared();
  return omega2 > 0 ? 2.0 / std::sqrt(omega2) : std::numeric_limits<double>::infinity();
}

double stable_time_step(const std::vector<std::unique_ptr<Effect>>& effects, const std::vector<int>& particle_sets) {
  std::map<int, double> per_set;
  double spanning = 0;
  for (std::size_t e = 0; e < effects.size(); ++e) {
    const int set = e < particle_sets.size() ? particle_sets[e] : -1;
    if (set < 0) spanning += effects[e]->max_frequency_squared();
    else per_set[set] += effects[e]->max_frequency_squared();
  }
  double largest = 0;
  for (const auto& [set, omega2] : per_set) largest = std::max(largest, omega2);
  const double omega2 = largest + spanning;
  return omega2 > 0 ? 2.0 / std::sqrt(omega2) : std::numeric_limits<double>::infinity();
}

double single_bond_time_step(double stiffness, double mass) { return 2.0 / std::sqrt(stiffness / mass); }

double lattice_time_step(double stiffness, double mass) { return 2.0 / std::sqrt(6.0 * stiffness / mass); }

}  // namespace hlpm
