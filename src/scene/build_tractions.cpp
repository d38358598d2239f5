// [[traction]]: dead loads on an edge or a patch of it (docs/model.md 4).
#include <limits>
#include <memory>
#include <string>

#include "core/edge_traction.hpp"
#include "core/units.hpp"
#include "scene/builders.hpp"
#include "scene/edges.hpp"

namespace hlpm {

Parts build_tractions(const Scene& scene, const Body& body) {
  Parts out;
  const TriangularLattice& lat = body.lattice;
  for (const TractionSpec& t : scene.tractions) {
    const auto& range = t.edge == Edge::Top || t.edge == Edge::Bottom ? t.x_cm : t.y_cm;
    std::vector<std::uint32_t> particles = patch_particles(scene, body, t.edge, range, t.line, "traction");
    // Each particle carries the traction over its tributary length along the edge (the step
    // between its neighbours there) times the thickness t = r0 (docs/model.md 1, 4).
    const double area = edge_step(lat, t.edge) * lat.spacing;
    const std::array<double, 2> force{t.traction_MPa[0] * units::dyn_per_cm2_per_MPa * area,
                                      t.traction_MPa[1] * units::dyn_per_cm2_per_MPa * area};
    const double off = t.until_ms ? *t.until_ms * units::s_per_ms : std::numeric_limits<double>::infinity();
    out.effects.push_back({std::make_unique<EdgeTraction>(std::string("traction_") + edge_name(t.edge),
                                                          std::move(particles), force, t.from_ms * units::s_per_ms, off),
                           kSpansParticleSets});
  }
  return out;
}

}  // namespace hlpm
