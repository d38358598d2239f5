#pragma once
#include "core/effect.hpp"

namespace hlpm {

// Mass-proportional viscous damping F = -c m v on every free velocity component, with the
// half-step velocity v(k-1/2) (explicit). Off unless a scene sets a coefficient.
class Damping final : public Effect {
 public:
  explicit Damping(double coefficient_per_s) : c_(coefficient_per_s) {}
  std::string name() const override { return "damping"; }
  EffectPhase phase() const override { return EffectPhase::Velocities; }
  void add_forces(ForceContext& ctx) override;
  double dissipated_last_step() const override { return dissipated_; }
  double max_frequency_squared() const override { return 0.0; }

 private:
  double c_;
  double dissipated_ = 0;
};

}  // namespace hlpm
