#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/body.hpp"
#include "core/effect.hpp"

namespace hlpm {

// The outline of a rigid striker (docs/model.md 4.1): a convex polygon dilated by a radius,
// in the striker's own frame, whose origin is its tip (its lowest point). One vertex is a
// cylinder seen end-on, a rectangle a flat-ended striker with rounded corners, a triangle
// with its apex down a wedge with a rounded tip.
struct StrikerOutline {
  std::vector<std::array<double, 2>> vertices;  // cm, counter-clockwise
  double radius = 0;                            // cm, the dilation

  // A cylinder of radius r; a flat face of width w with corners rounded to c (<= w/2), height
  // h; a wedge of half-angle alpha (rad) with its tip rounded to c, height h.
  static StrikerOutline cylinder(double r);
  static StrikerOutline flat(double w, double c, double h);
  static StrikerOutline wedge(double alpha, double c, double h);

  // Signed distance (cm) of the point (x, y), in the striker's frame, from the polygon (not
  // the dilated outline): negative inside. n is the unit outward normal there (the direction
  // that increases the distance fastest).
  double polygon_distance(double x, double y, double& nx, double& ny) const;
  // The polygon's bounding box in the striker's frame: x_min, x_max, y_min, y_max, cm.
  std::array<double, 4> polygon_box() const;
};

// What a scene states of its striker, in the solver's units.
struct IndenterDefinition {
  StrikerOutline outline;
  double mass = 0;                   // g: of the lattice's slice, thickness r0 (docs/model.md 4.1)
  std::array<double, 2> tip{};       // cm, the initial position of its tip
  std::array<double, 2> velocity{};  // cm/s, initial
  double gravity = 0;                // cm/s^2 along -y, on the striker alone; 0: none
  double stiffness = 0;              // dyn/cm of overlap, per particle
  bool hold_x = true;                // guided: moves along y only
};

// The striker as sampled at an integer time t_k: what indenter.csv records.
struct IndenterReading {
  std::array<double, 2> tip{};            // cm
  std::array<double, 2> velocity{};       // cm/s, v(k) = (v(k-1/2) + v(k+1/2)) / 2
  std::array<double, 2> contact_force{};  // dyn, the particles' push on it
  std::size_t contacts = 0;               // particles it touched
};

// A rigid striker with mass (docs/model.md 4.1): a body of its own, two degrees of freedom
// (no rotation), that pushes every particle whose disc (radius r0/2) it overlaps by d > 0 with
// f = k d along the outline's outward normal and takes -f itself; frictionless, never pulls.
// Its motion is the particles' leapfrog (advance_own); its kinetic energy, the penalty
// springs' 1/2 k d^2 and, with gravity, M g (y - y(0)) are in the energy books.
class RigidIndenter final : public Effect {
 public:
  RigidIndenter(IndenterDefinition def, const Body& body);
  std::string name() const override { return "rigid_indenter"; }
  // Its forces depend on positions alone (its own and the particles'): before the bonds.
  EffectPhase phase() const override { return EffectPhase::Positions; }
  void add_forces(ForceContext& ctx) override;
  double potential_energy(const State& s) const override;
  double max_frequency_squared() const override;
  bool has_own_body() const override { return true; }
  double own_kinetic_energy(const KickDrift& step, bool first_step) const override;
  bool advance_own(const KickDrift& step, bool first_step) override;
  void transfer(Transfer& t) override;

  const IndenterDefinition& definition() const { return def_; }
  // At the last evaluation's time (after the step that followed it, its velocity too).
  const IndenterReading& reading() const { return reading_; }
  double kinetic_energy() const;  // erg, 1/2 M v^2 of reading().velocity
  std::array<double, 2> half_step_velocity() const { return {vx_, vy_}; }  // cm/s, v(k+1/2) after step k
  double contact_energy(const State& s) const;  // erg, the penalty springs'

 private:
  // The overlap of particle k's disc with the outline (<= 0: none) and the outward normal.
  double overlap(const State& s, std::size_t k, double& nx, double& ny) const;
  // Calls f(k, overlap, nx, ny) for every present particle the outline overlaps, ascending.
  template <class F>
  void for_each_touching(const State& s, F&& f) const;
  // The striker's force: the particles' push and its weight, dyn.
  double force_y() const { return reading_.contact_force[1] - def_.mass * def_.gravity; }

  IndenterDefinition def_;
  std::vector<std::uint8_t> present_;  // per grid point
  double particle_radius_;
  double min_mass_;
  double most_contacts_;       // particles its outline can touch at once
  std::array<double, 4> box_;  // the polygon's, in its frame
  double x_, y_, vx_, vy_;     // the tip at step k, the velocity at k - 1/2
  IndenterReading reading_;
};

}  // namespace hlpm
