#pragma once
#include <cstdint>
#include <vector>

#include "core/archive.hpp"

namespace hlpm {

// The dynamic state, one flat array per component so the loops stream through memory.
// Between steps, positions are at the integer time t = step*dt and velocities at the half
// step t - dt/2 (leapfrog, docs/model.md 2), except before the first step, where they are v(0).
struct State {
  std::vector<double> x, y;    // cm
  std::vector<double> vx, vy;  // cm/s
  std::vector<double> fx, fy;  // dyn, the forces of the last evaluation
  std::vector<double> mass;    // g (0 for absent grid points)
  // Per-component inverse mass; 0 for a component that is prescribed (grips, supports) or
  // for an absent point, so the update needs no branch.
  std::vector<double> inv_mass_x, inv_mass_y;
  double time = 0;  // s
  std::int64_t step = 0;

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    for (auto* a : {&x, &y, &vx, &vy, &fx, &fy, &mass, &inv_mass_x, &inv_mass_y}) a->assign(n, 0.0);
  }
  // Checkpoints: every array at its built size (another size is another body).
  void transfer(Transfer& t) {
    t("x", x);
    t("y", y);
    t("vx", vx);
    t("vy", vy);
    t("fx", fx);
    t("fy", fy);
    t("mass", mass);
    t("inv_mass_x", inv_mass_x);
    t("inv_mass_y", inv_mass_y);
    t("time", time);
    t("step", step);
  }
};

}  // namespace hlpm
