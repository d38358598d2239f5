// [[grip]] and [load]: the prescribed motions that drive a scene (docs/model.md 4), and the
// initial velocity profile between the grips.
#include <cmath>
#include <string>

#include "core/units.hpp"
#include "scene/builders.hpp"
#include "scene/edges.hpp"
#include "scene/scene_error.hpp"

namespace hlpm {

Grips build_grips(const Scene& scene, const Body& body) {
  Grips out;
  for (const GripSpec& g : scene.grips) {
    // A patch (an impactor's footprint) is no edge's grip for the initial velocity profile.
    const auto& range = g.edge == Edge::Top || g.edge == Edge::Bottom ? g.x_cm : g.y_cm;
    if (!range && g.edge == Edge::Top) out.top = out.parts.motions.size();
    if (!range && g.edge == Edge::Bottom) out.bottom = out.parts.motions.size();
    const bool horizontal = g.edge == Edge::Top || g.edge == Edge::Bottom;
    const bool hold_x = g.hold_tangential || !horizontal;
    const bool hold_y = g.hold_y && (g.hold_tangential || horizontal);
    out.parts.motions.emplace_back(std::string("grip_") + edge_name(g.edge),
                                   patch_particles(scene, body, g.edge, range, g.line, "grip"), hold_x, hold_y,
                                   ConstantVelocity{g.velocity_cm_s[0], g.velocity_cm_s[1]});
  }
  return out;
}

std::optional<Load> build_load(const Scene& scene, const Body& body, const Supports& supports) {
  if (!scene.load) return std::nullopt;
  const LoadSpec& ld = *scene.load;
  const TriangularLattice& lat = body.lattice;
  std::vector<std::uint32_t> particles = patch_particles(scene, body, ld.edge, ld.x_cm, ld.line, "load");
  Load out;
  LoadSetup& setup = out.setup;
  setup.filter_window = scene.output.load_filter_ms * units::s_per_ms;
  // The deflection is read at the bottom-surface particle nearest the load's mean x, relative
  // to those over the supports' centres.
  const std::vector<std::uint32_t> bottom_row = edge_particles(body, Edge::Bottom);
  for (double x : supports.centres_x) setup.support_particles.push_back(nearest_in_x(lat, bottom_row, x));
  setup.bottom_particle = nearest_in_x(lat, bottom_row, mean_x(lat, particles));
  const double speed = std::hypot(ld.velocity_cm_s[0], ld.velocity_cm_s[1]);
  setup.direction = {ld.velocity_cm_s[0] / speed, ld.velocity_cm_s[1] / speed};
  const MotionProfile profile =
      ld.ramp_ms > 0 ? MotionProfile(RampedVelocity{ld.velocity_cm_s[0], ld.velocity_cm_s[1], ld.ramp_ms * units::s_per_ms})
                     : MotionProfile(ConstantVelocity{ld.velocity_cm_s[0], ld.velocity_cm_s[1]});
  out.parts.motions.emplace_back("load", std::move(particles), ld.hold_x, true, profile);
  return out;
}

void set_initial_velocities(const Scene& scene, Simulation& sim, std::optional<std::size_t> top_grip,
                            std::optional<std::size_t> bottom_grip) {
  if (!scene.initial.velocity_profile) return;
  if (!top_grip || !bottom_grip)
    throw SceneError(scene.source_path, 1, "initial.velocity_profile", "true", "needs a top and a bottom grip");
  const PrescribedMotion& top = sim.motions()[*top_grip];
  const PrescribedMotion& bottom = sim.motions()[*bottom_grip];
  State& s = sim.state();
  const double y0 = s.y[bottom.particles().front()], y1 = s.y[top.particles().front()];
  const auto v0 = bottom.velocity(s.time), v1 = top.velocity(s.time);
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s.inv_mass_y[k] == 0) continue;
    const double w = (s.y[k] - y0) / (y1 - y0);
    s.vx[k] = v0[0] + w * (v1[0] - v0[0]);
    s.vy[k] = v0[1] + w * (v1[1] - v0[1]);
  }
}

}  // namespace hlpm
