#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/body.hpp"
#include "core/effect.hpp"

namespace hlpm {

// A rigid tool pressed against the body: a flat of length x_right - x_left whose ends are
// rounded with the given radius (x_left == x_right: a cylinder, a roller). Its axis lies at
// height y; a particle is a disc of radius r0/2. It pushes through a penalty law,
// f = stiffness * overlap along the normal from the axis, and never pulls; frictionless, so a
// roller leaves x free (docs/model.md 4).
struct RigidTool {
  std::string name;
  double x_left = 0, x_right = 0;  // cm, the flat's ends on the axis
  double y = 0;                    // cm, the axis
  double radius = 0;               // cm
  double stiffness = 0;            // dyn/cm of overlap, per particle
  std::vector<std::uint32_t> candidates;  // the particles that can reach it, ascending
};

// The one-sided supports of a scene (docs/model.md 4): fixed rigid tools. A fixed tool does no
// work; the energy its penalty springs hold is potential energy. The force each tool exerts
// is kept as its reaction.
class RigidTools final : public Effect {
 public:
  RigidTools(std::vector<RigidTool> tools, double particle_radius, double min_mass);
  std::string name() const override { return "rigid_tools"; }
  // Its forces depend on the positions alone: evaluated before the bonds.
  EffectPhase phase() const override { return EffectPhase::Positions; }
  void add_forces(ForceContext& ctx) override;
  double potential_energy(const State& s) const override;
  // A particle touches one tool at a time: its penalty spring adds stiffness/m to omega^2.
  double max_frequency_squared() const override { return max_stiffness_ / min_mass_; }

  const std::vector<RigidTool>& tools() const { return tools_; }
  // The force tool i exerted on the body at the last evaluation, dyn.
  std::array<double, 2> reaction(std::size_t i) const { return reactions_[i]; }
  void add_support_reaction(std::array<double, 2>& reaction) const override {
    for (const auto& r : reactions_) {
      reaction[0] += r[0];
      reaction[1] += r[1];
    }
  }
  // Particles of tool i in contact at the last evaluation.
  std::size_t contacts(std::size_t i) const { return contacts_[i]; }

 private:
  // The overlap of particle (x, y) with tool t and the unit normal out of the tool; overlap
  // <= 0: no contact.
  double overlap(const RigidTool& t, double x, double y, double& nx, double& ny) const;

  std::vector<RigidTool> tools_;
  double particle_radius_, min_mass_, max_stiffness_ = 0;
  std::vector<std::array<double, 2>> reactions_;
  std::vector<std::size_t> contacts_;
};

// The particles of body whose reference position lies within reach of a tool: its radius plus
// the particle radius plus margin from its flat (the tool and the body's surface move
// by less than margin over a run).
std::vector<std::uint32_t> tool_candidates(const Body& body, double x_left, double x_right, double y, double radius,
                                           double margin);

}  // namespace hlpm
