// [[support]]: hold patches and rigid tools (docs/model.md 4).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <tuple>

#include "core/rigid_tools.hpp"
#include "scene/builders.hpp"
#include "scene/edges.hpp"
#include "scene/scene_error.hpp"

namespace hlpm {

namespace {

// A roller or a platen under (over) the edge's row, touching its particles' discs (radius
// r0/2) at rest; its stiffness, unless the scene sets one, the stiffest S0 it can touch.
RigidTool rigid_tool(const Scene& scene, const Body& body, const SupportSpec& sp, std::string name) {
  const TriangularLattice& lat = body.lattice;
  const std::vector<std::uint32_t> row = edge_particles(body, sp.edge);
  const double row_y = lat.position(row.front())[1];
  const bool roller = sp.kind == SupportKind::Roller;
  RigidTool t;
  t.name = std::move(name);
  t.radius = roller ? sp.radius_cm : (sp.radius_cm > 0 ? sp.radius_cm : lat.spacing);
  if (roller) t.x_left = t.x_right = sp.center_x_cm;
  else std::tie(t.x_left, t.x_right) = std::pair((*sp.x_cm)[0], (*sp.x_cm)[1]);
  const double side = sp.edge == Edge::Bottom ? -1.0 : 1.0;
  t.y = row_y + side * (0.5 * lat.spacing + t.radius);
  t.candidates = tool_candidates(body, t.x_left, t.x_right, t.y, t.radius, 3.0 * lat.spacing);
  bool touches = false;
  for (std::uint32_t k : row) {
    const double x = lat.position(k)[0];
    touches = touches || std::abs(x - std::clamp(x, t.x_left, t.x_right)) <= 0.5 * lat.spacing + 1e-9;
  }
  if (!touches) {
    std::ostringstream v;
    if (roller) v << sp.center_x_cm;
    else v << "[" << t.x_left << ", " << t.x_right << "]";
    throw SceneError(scene.source_path, sp.line, roller ? "support.center_x_cm" : "support.x_cm", v.str(),
                     std::string("a position over the particles of the ") + edge_name(sp.edge) + " edge");
  }
  double stiffest = 0;
  for (std::uint32_t k : t.candidates)
    stiffest = std::max(stiffest, body.materials[static_cast<std::size_t>(body.material[k])].law.stiffness_at_rest());
  t.stiffness = sp.stiffness_dyn_per_cm > 0 ? sp.stiffness_dyn_per_cm : stiffest;
  return t;
}

}  // namespace

Supports build_supports(const Scene& scene, const Body& body) {
  Supports out;
  std::vector<RigidTool> tools;
  std::vector<double> tool_centres_x;
  for (std::size_t i = 0; i < scene.supports.size(); ++i) {
    const SupportSpec& sp = scene.supports[i];
    std::string name = "support_" + std::string(edge_name(sp.edge)) + "_" + std::to_string(i);
    if (sp.kind != SupportKind::Hold) {
      tools.push_back(rigid_tool(scene, body, sp, std::move(name)));
      tool_centres_x.push_back(0.5 * (tools.back().x_left + tools.back().x_right));
      continue;
    }
    std::vector<std::uint32_t> particles = patch_particles(scene, body, sp.edge, sp.x_cm, sp.line, "support");
    out.holds.push_back(out.parts.motions.size());
    out.centres_x.push_back(mean_x(body.lattice, particles));
    out.parts.motions.emplace_back(std::move(name), std::move(particles), false, true, ConstantVelocity{0, 0});
  }
  out.centres_x.insert(out.centres_x.end(), tool_centres_x.begin(), tool_centres_x.end());
  if (!tools.empty())
    out.parts.effects.push_back(
        {std::make_unique<RigidTools>(std::move(tools), 0.5 * body.lattice.spacing, lightest_particle_mass(body)),
         kSpansParticleSets});
  return out;
}

}  // namespace hlpm
