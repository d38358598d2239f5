#include "core/lattice.hpp"

#include <cmath>

namespace hlpm {

double TriangularLattice::row_pitch() const { return spacing * std::sqrt(3.0) / 2.0; }

std::ptrdiff_t TriangularLattice::partner_offset(BondDirection d, int j) const {
  const std::ptrdiff_t odd = j & 1;
  switch (d) {
    case BondDirection::East: return 1;
    case BondDirection::NorthEast: return nx + odd;
    case BondDirection::NorthWest: return nx - 1 + odd;
  }
  return 0;
}

std::array<int, 2> TriangularLattice::partner(BondDirection d, int i, int j) const {
  const int odd = j & 1;
  switch (d) {
    case BondDirection::East: return {i + 1, j};
    case BondDirection::NorthEast: return {i + odd, j + 1};
    case BondDirection::NorthWest: return {i - 1 + odd, j + 1};
  }
  return {i, j};
}

std::array<int, 2> TriangularLattice::valid_columns(BondDirection d, int j) const {
  if (j < 0 || j >= last_row(d)) return {0, 0};
  const int odd = j & 1;
  switch (d) {
    case BondDirection::East: return {0, nx - 1};
    case BondDirection::NorthEast: return {0, nx - odd};
    case BondDirection::NorthWest: return {1 - odd, nx};
  }
  return {0, 0};
}

TriangularLattice lattice_covering(double spacing, double x0, double x1, double y0, double y1) {
  TriangularLattice l;
  l.spacing = spacing;
  l.origin_x = x0;
  l.origin_y = y0;
  // A tolerance of a millionth of a spacing keeps a particle that sits on the far edge.
  const double eps = 1e-6;
  l.nx = static_cast<int>(std::floor((x1 - x0) / spacing + eps)) + 1;
  l.ny = static_cast<int>(std::floor((y1 - y0) / l.row_pitch() + eps)) + 1;
  return l;
}

}  // namespace hlpm
