#include "scene/edges.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "scene/scene_error.hpp"

namespace hlpm {

std::vector<std::uint32_t> edge_particles(const Body& body, Edge edge) {
  const TriangularLattice& lat = body.lattice;
  std::vector<std::uint32_t> out;
  auto row_has = [&](int j) {
    for (int i = 0; i < lat.nx; ++i)
      if (body.present(lat.index(i, j))) return true;
    return false;
  };
  if (edge == Edge::Top || edge == Edge::Bottom) {
    int j = edge == Edge::Top ? lat.ny - 1 : 0;
    const int step = edge == Edge::Top ? -1 : 1;
    while (j >= 0 && j < lat.ny && !row_has(j)) j += step;
    for (int i = 0; i < lat.nx; ++i)
      if (j >= 0 && j < lat.ny && body.present(lat.index(i, j))) out.push_back(static_cast<std::uint32_t>(lat.index(i, j)));
  } else {
    for (int j = 0; j < lat.ny; ++j) {
      for (int t = 0; t < lat.nx; ++t) {
        const int i = edge == Edge::Left ? t : lat.nx - 1 - t;
        if (body.present(lat.index(i, j))) {
          out.push_back(static_cast<std::uint32_t>(lat.index(i, j)));
          break;
        }
      }
    }
  }
  return out;
}

std::vector<std::uint32_t> patch_particles(const Scene& scene, const Body& body, Edge edge,
                                           const std::optional<std::array<double, 2>>& range, long line,
                                           const char* table) {
  const TriangularLattice& lat = body.lattice;
  const int along = edge == Edge::Top || edge == Edge::Bottom ? 0 : 1;
  std::vector<std::uint32_t> particles;
  for (std::uint32_t k : edge_particles(body, edge)) {
    const double c = lat.position(k)[static_cast<std::size_t>(along)];
    const double tol = 1e-6 * lat.spacing;
    if (!range || (c >= (*range)[0] - tol && c <= (*range)[1] + tol)) particles.push_back(k);
  }
  if (particles.empty()) {
    std::ostringstream v;
    if (range) v << "[" << (*range)[0] << ", " << (*range)[1] << "]";
    throw SceneError(scene.source_path, line, std::string(table) + (along == 0 ? ".x_cm" : ".y_cm"), v.str(),
                     std::string("a range holding at least one particle of the ") + edge_name(edge) + " edge");
  }
  return particles;
}

double edge_step(const TriangularLattice& lattice, Edge edge) {
  return edge == Edge::Top || edge == Edge::Bottom ? lattice.spacing : lattice.row_pitch();
}

double mean_x(const TriangularLattice& lattice, const std::vector<std::uint32_t>& particles) {
  double sum = 0;
  for (std::uint32_t k : particles) sum += lattice.position(k)[0];
  return sum / static_cast<double>(particles.size());
}

std::uint32_t nearest_in_x(const TriangularLattice& lattice, const std::vector<std::uint32_t>& particles, double x) {
  std::uint32_t best_k = particles.front();
  double best_dx = std::numeric_limits<double>::max();
  for (std::uint32_t k : particles) {
    const double dx = std::abs(lattice.position(k)[0] - x);
    if (dx < best_dx) best_dx = dx, best_k = k;
  }
  return best_k;
}

}  // namespace hlpm
