#pragma once
// The body's edges as the builders of grips, supports and loads select them.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/body.hpp"
#include "scene/scene.hpp"

namespace hlpm {

// The particles of one edge: the top (bottom) row holding any particle, or the first (last)
// particle of each row.
std::vector<std::uint32_t> edge_particles(const Body& body, Edge edge);

// A patch of an edge: its particles whose coordinate along the edge (x on a top or bottom edge,
// y on a left or right one) lies in range when given (all of them when not). Throws SceneError
// naming table.x_cm (table.y_cm) at line when no particle of the edge is in the range.
std::vector<std::uint32_t> patch_particles(const Scene& scene, const Body& body, Edge edge,
                                           const std::optional<std::array<double, 2>>& range, long line,
                                           const char* table);

// The step between neighbouring particles along an edge, cm: r0 along a row (top, bottom),
// the row pitch r0 sqrt(3)/2 across rows (left, right).
double edge_step(const TriangularLattice& lattice, Edge edge);

// The mean reference x of the particles, cm.
double mean_x(const TriangularLattice& lattice, const std::vector<std::uint32_t>& particles);

// The particle whose reference x is nearest to x, the first of equals.
std::uint32_t nearest_in_x(const TriangularLattice& lattice, const std::vector<std::uint32_t>& particles, double x);

}  // namespace hlpm
