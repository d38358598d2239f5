#include "core/body.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hlpm {

namespace {

struct Box {
  double x0, x1, y0, y1;
};

Box bounding_box(const BodyDefinition& def) {
  Box b{std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
        std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest()};
  for (const Region& r : def.regions) {
    if (r.hole) continue;
    b.x0 = std::min(b.x0, r.x_min);
    b.x1 = std::max(b.x1, r.x_max);
    b.y0 = std::min(b.y0, r.y_min);
    b.y1 = std::max(b.y1, r.y_max);
  }
  return b;
}

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

// True when segment p1-p2 crosses segment q1-q2 (touching an end counts).
bool segments_cross(double p1x, double p1y, double p2x, double p2y, const Notch& n) {
  const double rx = p2x - p1x, ry = p2y - p1y;
  const double sx = n.x_end - n.x_start, sy = n.y_end - n.y_start;
  const double denom = cross(rx, ry, sx, sy);
  if (denom == 0.0) return false;  // parallel: a bond along the notch line does not cross it
  const double qpx = n.x_start - p1x, qpy = n.y_start - p1y;
  const double t = cross(qpx, qpy, sx, sy) / denom;
  const double u = cross(qpx, qpy, rx, ry) / denom;
  return t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0;
}

}  // namespace

bool Region::contains(double x, double y, double tol) const {
  if (shape == RegionShape::Rectangle) return x >= x_min - tol && x <= x_max + tol && y >= y_min - tol && y <= y_max + tol;
  const double r = 0.5 * (x_max - x_min) + tol;
  const double dx = x - 0.5 * (x_min + x_max), dy = y - 0.5 * (y_min + y_max);
  return dx * dx + dy * dy <= r * r;
}

Body build_body(const BodyDefinition& def) {
  if (def.spacing <= 0) throw std::invalid_argument("lattice spacing must be positive");
  if (def.materials.empty()) throw std::invalid_argument("a body needs at least one material");
  const Box box = bounding_box(def);
  if (!(box.x1 >= box.x0 && box.y1 >= box.y0)) throw std::invalid_argument("a body needs a region");

  Body body;
  body.materials = def.materials;
  body.interface_override = def.interface_override;
  body.notches = def.notches;
  TriangularLattice& lat = body.lattice;
  lat = lattice_covering(def.spacing, box.x0, box.x1, box.y0, box.y1);
  const std::size_t n = lat.size();
  body.material.assign(n, -1);

  const double tol = 1e-6 * def.spacing;
  for (const Region& r : def.regions) {
    for (int j = 0; j < lat.ny; ++j) {
      const double y = lat.y(j);
      if (y < r.y_min - tol || y > r.y_max + tol) continue;
      for (int i = 0; i < lat.nx; ++i)
        if (r.contains(lat.x(i, j), y, tol))
          body.material[lat.index(i, j)] = r.hole ? std::int16_t{-1} : static_cast<std::int16_t>(r.material);
    }
  }

  body.original_bonds.assign(n, 0);
  for (int d = 0; d < kDirections; ++d) {
    body.bond[d].assign(n, 0);
    body.notch[d].assign(n, 0);
    const auto dir = static_cast<BondDirection>(d);
    for (int j = 0; j < lat.last_row(dir); ++j) {
      const auto [first, last] = lat.valid_columns(dir, j);
      for (int i = first; i < last; ++i) {
        const std::size_t k = lat.index(i, j);
        const auto [pi, pj] = lat.partner(dir, i, j);
        const std::size_t kp = lat.index(pi, pj);
        if (!body.present(k) || !body.present(kp)) continue;
        bool cut = false;
        for (const Notch& notch : def.notches)
          cut = cut || segments_cross(lat.x(i, j), lat.y(j), lat.x(pi, pj), lat.y(pj), notch);
        if (cut) {
          body.notch[d][k] = 1;
          continue;
        }
        body.bond[d][k] = 1;
        ++body.original_bonds[k];
        ++body.original_bonds[kp];
        ++body.bond_count;
      }
    }
  }
  body.particle_count = static_cast<std::size_t>(
      std::count_if(body.material.begin(), body.material.end(), [](std::int16_t m) { return m >= 0; }));
  return body;
}

std::size_t estimate_memory_bytes(const BodyDefinition& def) {
  const Box box = bounding_box(def);
  if (!(box.x1 >= box.x0 && box.y1 >= box.y0) || def.spacing <= 0) return 0;
  const double nx = std::floor((box.x1 - box.x0) / def.spacing) + 1;
  const double ny = std::floor((box.y1 - box.y0) / (def.spacing * std::sqrt(3.0) / 2.0)) + 1;
  // Per grid point: state (10 doubles), body (material, masks, counts), the bond effect's
  // three directions of masks and force slots, the fracture counts and the tracker's forest.
  const double per_point = 10 * 8 + 2 + 6 + 1 + kDirections * (2 + 16) + 4 + kDirections * 4 * 2;
  const double bytes = nx * ny * per_point;
  return bytes > 1.8e19 ? std::numeric_limits<std::size_t>::max() : static_cast<std::size_t>(bytes);
}

double lightest_particle_mass(const Body& body) {
  double lightest = std::numeric_limits<double>::max();
  for (const Material& m : body.materials) lightest = std::min(lightest, particle_mass(m.density, body.lattice.spacing));
  return lightest;
}

}  // namespace hlpm
