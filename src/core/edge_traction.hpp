#pragma once
// A traction on part of the body's surface (docs/model.md 4): a dead load that stays fixed in
// direction and size while it acts.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/effect.hpp"

namespace hlpm {

// The same force on each of its particles while t_on <= t < t_off, and none outside that
// window: a traction suddenly applied (and, with a finite t_off, suddenly removed). It adds no
// stiffness, so the stable step does not see it. Its work on the body between two evaluations
// is the trapezoid rule's 1/2 (F_k + F_k+1) . (x_k+1 - x_k) summed over its particles: with the
// leapfrog's kinetic energy 1/2 m v(k-1/2) . v(k+1/2) that is exactly the kinetic energy the
// force adds (docs/model.md 4, 5), so the books balance with the load on; it goes into
// ForceContext::external_work. The first step's kick is dt/2 (docs/model.md 2) and its kinetic
// energy 1/2 m v(0)^2, so over the first step the same balance weighs F_0 by
// (x_1 - x_0 + dt v(0)) / 4 and F_1 by (x_1 - x_0) / 2.
class EdgeTraction : public Effect {
 public:
  // force: dyn per particle; t_on, t_off: s.
  EdgeTraction(std::string name, std::vector<std::uint32_t> particles, std::array<double, 2> force, double t_on,
               double t_off);

  std::string name() const override { return name_; }
  EffectPhase phase() const override { return EffectPhase::Positions; }
  void add_forces(ForceContext& ctx) override;
  void transfer(Transfer& t) override;

  const std::vector<std::uint32_t>& particles() const { return particles_; }
  std::array<double, 2> force_per_particle() const { return force_; }

 private:
  bool active(double t) const { return t >= t_on_ && t < t_off_; }

  std::string name_;
  std::vector<std::uint32_t> particles_;
  std::array<double, 2> force_;
  double t_on_, t_off_;
  // The particles' positions and whether the force acted (1 or 0), at the last evaluation.
  std::vector<double> last_x_, last_y_;
  double last_on_ = 0;
  // Evaluations so far (counted to 2), and at the first one dt times the particles' summed
  // velocity v(0), cm.
  int evaluations_ = 0;
  std::array<double, 2> first_drift_{0, 0};
};

}  // namespace hlpm
