#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "core/state.hpp"

namespace hlpm {

// How a prescribed particle set moves: the family of motion profiles. Each gives its velocity
// at a time and the displacement between two times; the integrator, the energy books and the
// renderer ask the profile, never assume one.
struct ConstantVelocity {
  double vx = 0, vy = 0;  // cm/s

  std::array<double, 2> velocity(double /*t*/) const { return {vx, vy}; }
  // cm, from t0 to t1 (s)
  std::array<double, 2> displacement(double t0, double t1) const { return {vx * (t1 - t0), vy * (t1 - t0)}; }
};

// From rest to (vx, vy) at constant acceleration over ramp seconds, then constant: a load that
// starts gently excites the beam's flexural vibration less than a velocity jump does.
struct RampedVelocity {
  double vx = 0, vy = 0;  // cm/s, reached at t = ramp
  double ramp = 0;        // s, > 0

  // The fraction of the final velocity at t, and the time integral of that fraction from 0.
  double fraction(double t) const { return t >= ramp ? 1.0 : (t <= 0 ? 0.0 : t / ramp); }
  double travelled(double t) const { return t <= 0 ? 0.0 : (t < ramp ? 0.5 * t * t / ramp : t - 0.5 * ramp); }
  std::array<double, 2> velocity(double t) const { return {vx * fraction(t), vy * fraction(t)}; }
  std::array<double, 2> displacement(double t0, double t1) const {
    const double d = travelled(t1) - travelled(t0);
    return {vx * d, vy * d};
  }
};

using MotionProfile = std::variant<ConstantVelocity, RampedVelocity>;

// Particles that move exactly as prescribed (grips, roller supports, a displacement-controlled
// load; docs/model.md 4): a constrained component follows its profile, whatever the forces.
// The force that holds them on their path is recorded as the reaction.
class PrescribedMotion {
 public:
  PrescribedMotion(std::string name, std::vector<std::uint32_t> particles, bool hold_x, bool hold_y,
                   MotionProfile profile);
  PrescribedMotion(std::string name, std::vector<std::uint32_t> particles, bool hold_x, bool hold_y, double vx,
                   double vy)
      : PrescribedMotion(std::move(name), std::move(particles), hold_x, hold_y, ConstantVelocity{vx, vy}) {}

  // Sets the constrained velocity components (at the state's time) and zeroes their inverse
  // mass, so the integrator moves them with no branch.
  void apply(State& s) const;
  // False for a profile whose velocity changes: the simulation then sets the constrained
  // components before each drift (set_step_velocity).
  bool constant_velocity() const { return std::holds_alternative<ConstantVelocity>(profile_); }
  // The half-step velocity that carries the constrained components exactly along the profile
  // over [t, t + dt]: displacement(t, t + dt) / dt.
  void set_step_velocity(State& s, double t, double dt) const;
  // The force the constraint exerts on its particles: minus the sum of the internal forces
  // on the constrained components, dyn.
  std::array<double, 2> reaction(const State& s) const;
  // Power the constraint puts in at the current forces and time t, erg/s.
  double power(const State& s, double t) const;

  std::array<double, 2> velocity(double t) const;                  // cm/s
  std::array<double, 2> displacement(double t0, double t1) const;  // cm
  const std::string& name() const { return name_; }
  const std::vector<std::uint32_t>& particles() const { return particles_; }
  bool holds_x() const { return hold_x_; }
  bool holds_y() const { return hold_y_; }

 private:
  std::string name_;
  std::vector<std::uint32_t> particles_;
  bool hold_x_, hold_y_;
  MotionProfile profile_;
};

// The displacement-controlled load of a scene (docs/model.md 4), for its load-displacement record.
struct LoadSetup {
  std::size_t motion = 0;                  // index in Simulation::motions()
  std::array<double, 2> direction{0, -1};  // unit vector of the prescribed motion
  std::uint32_t bottom_particle = 0;       // bottom-surface particle nearest the load's mean x
  std::vector<std::size_t> support_motions;  // the supports that hold particles (kind "hold")
  // The bottom-surface particle over each support's centre, for the deflection relative to them.
  std::vector<std::uint32_t> support_particles;
  double filter_window = 0;  // s, of the trailing mean in load_filtered_N (0: none, the raw load)
};

}  // namespace hlpm
