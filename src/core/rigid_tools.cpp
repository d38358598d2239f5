#include "core/rigid_tools.hpp"

#include <algorithm>
#include <cmath>

namespace hlpm {

RigidTools::RigidTools(std::vector<RigidTool> tools, double particle_radius, double min_mass)
    : tools_(std::move(tools)), particle_radius_(particle_radius), min_mass_(min_mass) {
  for (const RigidTool& t : tools_) max_stiffness_ = std::max(max_stiffness_, t.stiffness);
  reactions_.assign(tools_.size(), {0.0, 0.0});
  contacts_.assign(tools_.size(), 0);
}

double RigidTools::overlap(const RigidTool& t, double x, double y, double& nx, double& ny) const {
  const double cx = std::clamp(x, t.x_left, t.x_right);
  const double dx = x - cx, dy = y - t.y;
  const double d = std::sqrt(dx * dx + dy * dy);
  const double o = t.radius + particle_radius_ - d;
  if (o <= 0 || d == 0) return 0.0;
  nx = dx / d;
  ny = dy / d;
  return o;
}

void RigidTools::add_forces(ForceContext& ctx) {
  State& s = ctx.state;
  for (std::size_t i = 0; i < tools_.size(); ++i) {
    const RigidTool& t = tools_[i];
    double rx = 0, ry = 0;
    std::size_t touching = 0;
    for (std::uint32_t k : t.candidates) {
      double nx = 0, ny = 0;
      const double o = overlap(t, s.x[k], s.y[k], nx, ny);
      if (o <= 0) continue;
      const double f = t.stiffness * o;
      s.fx[k] += f * nx;
      s.fy[k] += f * ny;
      rx += f * nx;
      ry += f * ny;
      ++touching;
    }
    reactions_[i] = {rx, ry};
    contacts_[i] = touching;
  }
}

double RigidTools::potential_energy(const State& s) const {
  double e = 0;
  for (const RigidTool& t : tools_)
    for (std::uint32_t k : t.candidates) {
      double nx = 0, ny = 0;
      const double o = overlap(t, s.x[k], s.y[k], nx, ny);
      if (o > 0) e += 0.5 * t.stiffness * o * o;
    }
  return e;
}

std::vector<std::uint32_t> tool_candidates(const Body& body, double x_left, double x_right, double y, double radius,
                                           double margin) {
  const TriangularLattice& lat = body.lattice;
  const double reach = radius + 0.5 * lat.spacing + margin;
  std::vector<std::uint32_t> out;
  for (int j = 0; j < lat.ny; ++j)
    for (int i = 0; i < lat.nx; ++i) {
      const std::size_t k = lat.index(i, j);
      if (!body.present(k)) continue;
      const double px = lat.x(i, j), py = lat.y(j);
      const double dx = px - std::clamp(px, x_left, x_right), dy = py - y;
      if (dx * dx + dy * dy <= reach * reach) out.push_back(static_cast<std::uint32_t>(k));
    }
  return out;
}

}  // namespace hlpm
