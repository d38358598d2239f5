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

// A patch of an edge: its particles with x in x_cm when given (all of them when not). Throws
// SceneError naming table.x_cm at line when no particle of the edge is in the range.
std::vector<std::uint32_t> patch_particles(const Scene& scene, const Body& body, Edge edge,
                                           const std::optional<std::array<double, 2>>& x_cm, long line,
                                           const char* table);

// The mean reference x of the particles, cm.
double mean_x(const TriangularLattice& lattice, const std::vector<std::uint32_t>& particles);

// The particle whose reference x is nearest to x, the first of equals.
std::uint32_t nearest_in_x(const TriangularLattice& lattice, const std::vector<std::uint32_t>& particles, double x);

}  // namespace hlpm
