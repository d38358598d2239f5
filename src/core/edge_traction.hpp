#pragma once
// A traction on part of the body's surface (docs/model.md 4): dead loads that stay fixed in
// direction and size while they act.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/effect.hpp"

namespace hlpm {

// The same force on each of its particles while t_on <= t < t_off, and none outside that
// window: a traction suddenly applied (and, with a finite t_off, suddenly removed). It adds no
// stiffness, so the stable step does not see it. Its work on the body between two evaluations
// is the trapezoid rule's 1/2 (F_k + F_k+1) . (x_k+1 - x_k) summed over its particles, the rule
// under which the leapfrog's energy of a linear lattice is conserved exactly with the load on
// (docs/model.md 4), and the simulation books it as external work.
class EdgeTraction : public Effect {
 public:
  // force: dyn per particle; t_on, t_off: s.
  EdgeTraction(std::string name, std::vector<std::uint32_t> particles, std::array<double, 2> force, double t_on,
               double t_off);

  std::string name() const override { return name_; }
  EffectPhase phase() const override { return EffectPhase::Positions; }
  void add_forces(ForceContext& ctx) override;
  double work_last_step() const override { return work_; }
  void transfer(Transfer& t) override;

  const std::vector<std::uint32_t>& particles() const { return particles_; }
  std::array<double, 2> force_per_particle() const { return force_; }

 private:
  bool active(double t) const { return t >= t_on_ && t < t_off_; }

  std::string name_;
  std::vector<std::uint32_t> particles_;
  std::array<double, 2> force_;
  double t_on_, t_off_;
  // The particles' positions and whether the force acted, at the last evaluation.
  std::vector<double> last_x_, last_y_;
  double last_on_ = 0;
  bool evaluated_ = false;
  double work_ = 0;  // erg, between the last two evaluations
};

}  // namespace hlpm
