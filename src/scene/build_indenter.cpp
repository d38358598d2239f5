// [indenter]: a rigid striker with mass (docs/model.md 4.1).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/rigid_indenter.hpp"
#include "scene/builders.hpp"
#include "scene/scene_error.hpp"

namespace hlpm {

namespace {

StrikerOutline outline_of(const IndenterSpec& d) {
  switch (d.shape) {
    case StrikerShape::Flat:
      return StrikerOutline::flat(d.width_cm, d.radius_cm, d.height_cm);
    case StrikerShape::Wedge:
      return StrikerOutline::wedge(d.half_angle_deg * std::numbers::pi / 180.0, d.radius_cm, d.height_cm);
    case StrikerShape::Cylinder:
      break;
  }
  return StrikerOutline::cylinder(d.radius_cm);
}

}  // namespace

Parts build_indenter(const Scene& scene, const Body& body) {
  Parts out;
  if (!scene.indenter) return out;
  const IndenterSpec& d = *scene.indenter;
  IndenterDefinition def;
  def.outline = outline_of(d);
  // docs/model.md 4.1: the lattice is a slice of thickness t = r0, so the striker's share of it
  // is its mass per unit thickness times r0, as a particle's mass is rho A_cell r0.
  def.mass = d.mass_per_thickness_g_per_cm * body.lattice.spacing;
  def.tip = d.tip_cm;
  def.velocity = d.velocity_cm_s;
  def.gravity = d.gravity_cm_s2;
  def.hold_x = d.guided;
  double stiffest = 0;
  for (const Material& m : body.materials) stiffest = std::max(stiffest, m.law.stiffness_at_rest());
  def.stiffness = d.stiffness_dyn_per_cm > 0 ? d.stiffness_dyn_per_cm : stiffest;
  auto indenter = std::make_unique<RigidIndenter>(def, body);
  // It starts clear of the body: an overlap at t = 0 would launch the particles it covers.
  State rest;
  rest.resize(body.lattice.size());
  for (std::size_t k = 0; k < rest.size(); ++k) {
    const auto p = body.lattice.position(k);
    rest.x[k] = p[0];
    rest.y[k] = p[1];
  }
  if (indenter->contact_energy(rest) > 0) {
    std::ostringstream v;
    v << "[" << d.tip_cm[0] << ", " << d.tip_cm[1] << "]";
    throw SceneError(scene.source_path, d.line, "indenter.tip_cm", v.str(),
                     "a position where the striker overlaps no particle (at least r0/2 clear of the body)");
  }
  out.effects.push_back({std::move(indenter), kSpansParticleSets});
  return out;
}

}  // namespace hlpm
