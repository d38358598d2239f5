#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/state.hpp"

namespace hlpm {

// Particles that move exactly as prescribed (grips, roller supports, a displacement-controlled
// load; SPEC 4): a constrained component moves at a constant velocity, whatever the forces.
// The force that holds them on their path is recorded as the reaction.
class PrescribedMotion {
 public:
  PrescribedMotion(std::string name, std::vector<std::uint32_t> particles, bool hold_x, bool hold_y,
                   double vx, double vy);

  // Sets the constrained velocity components and zeroes their inverse mass, so the
  // integrator moves them with no branch.
  void apply(State& s) const;
  // The force the constraint exerts on its particles: minus the sum of the internal forces
  // on the constrained components, dyn.
  std::array<double, 2> reaction(const State& s) const;
  // Power the constraint puts in at the current forces, erg/s.
  double power(const State& s) const;

  const std::string& name() const { return name_; }
  const std::vector<std::uint32_t>& particles() const { return particles_; }
  double vx() const { return vx_; }
  double vy() const { return vy_; }

 private:
  std::string name_;
  std::vector<std::uint32_t> particles_;
  bool hold_x_, hold_y_;
  double vx_, vy_;
};

}  // namespace hlpm
