#pragma once
#include <memory>
#include <vector>

#include "core/effect.hpp"

namespace hlpm {

// The leapfrog is stable while omega_max * dt < 2 (docs/model.md 2). Eq. 21 takes omega for ONE
// spring, sqrt(k/m); the triangular lattice's highest mode is sqrt(6k/m), so its limit is
// 2/sqrt(6k/m), 2.45 times smaller. Each effect bounds the omega^2 it adds; the bounds add
// (the largest eigenvalue of a sum is at most the sum of the largest ones).
double stable_time_step(const std::vector<std::unique_ptr<Effect>>& effects);

// A tighter bound for bodies of several materials. particle_sets, one per effect: e's set
// >= 0 says that it touches only the particles of that set (a material's own bonds and
// angular springs); kSpansParticleSets that it spans sets (interface bonds, contact, damping). The mass-weighted stiffness of effects on
// disjoint particle sets is block diagonal, so its largest eigenvalue is the largest block's:
//   omega^2 <= max over sets (sum of that set's bounds) + sum of the spanning effects' bounds.
double stable_time_step(const std::vector<std::unique_ptr<Effect>>& effects, const std::vector<int>& particle_sets);
// The same bound for effects that carry their particle sets.
double stable_time_step(const std::vector<PlacedEffect>& effects);

// Eq. 21 as the paper states it: the single-spring limit 2/sqrt(k/m). Shown unsafe by a test.
double single_bond_time_step(double stiffness, double mass);

// 2/sqrt(6k/m): the limit of a uniform triangular lattice of central springs.
double lattice_time_step(double stiffness, double mass);

}  // namespace hlpm
