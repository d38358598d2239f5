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

namespace {

// The bound over effects 0..count-1, effect e adding omega2(e) to the set set(e).
template <class Omega2, class Set>
double blockwise_time_step(std::size_t count, Omega2&& omega2_of, Set&& set_of) {
  std::map<int, double> per_set;
  double spanning = 0;
  for (std::size_t e = 0; e < count; ++e) {
    const int set = set_of(e);
    if (set < 0) spanning += omega2_of(e);
    else per_set[set] += omega2_of(e);
  }
  double largest = 0;
  for (const auto& [set, omega2] : per_set) largest = std::max(largest, omega2);
  const double omega2 = largest + spanning;
  return omega2 > 0 ? 2.0 / std::sqrt(omega2) : std::numeric_limits<double>::infinity();
}

}  // namespace

double stable_time_step(const std::vector<std::unique_ptr<Effect>>& effects, const std::vector<int>& particle_sets) {
  return blockwise_time_step(
      effects.size(), [&](std::size_t e) { return effects[e]->max_frequency_squared(); },
      [&](std::size_t e) { return particle_sets[e]; });
}

double stable_time_step(const std::vector<PlacedEffect>& effects) {
  return blockwise_time_step(
      effects.size(), [&](std::size_t e) { return effects[e].effect->max_frequency_squared(); },
      [&](std::size_t e) { return effects[e].particle_set; });
}

double single_bond_time_step(double stiffness, double mass) { return 2.0 / std::sqrt(stiffness / mass); }

double lattice_time_step(double stiffness, double mass) { return 2.0 / std::sqrt(6.0 * stiffness / mass); }

}  // namespace hlpm
