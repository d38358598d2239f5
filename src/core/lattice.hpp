#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

namespace hlpm {

// The three lattice directions a bond can leave a particle in (the other three are the
// same bonds seen from the partner). Each bond is owned by its lower-left particle, so a
// direction's bonds form one slot per particle and the partner is a fixed offset along a row.
enum class BondDirection : std::uint8_t { East = 0, NorthEast = 1, NorthWest = 2 };
inline constexpr int kDirections = 3;

// One bond of the lattice: its direction and the particle that owns it (its lower-left end).
// Break events and archives carry it packed as direction * grid size + owner (BondSlot::pack).
struct BondSlot {
  BondDirection direction = BondDirection::East;
  std::size_t owner = 0;

  int direction_index() const { return static_cast<int>(direction); }
};

// A 2D triangular lattice on a rectangular grid: rows along x with spacing r0, row pitch
// r0*sqrt(3)/2, odd rows shifted by +r0/2 (docs/model.md 1). Particle (i, j) has index j*nx + i.
struct TriangularLattice {
  int nx = 0;           // particles per row
  int ny = 0;           // rows
  double spacing = 0;   // r0, cm
  double origin_x = 0;  // x of particle (0, 0), cm
  double origin_y = 0;  // y of row 0, cm

  std::size_t size() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  double row_pitch() const;
  double x(int i, int j) const { return origin_x + spacing * (i + ((j & 1) ? 0.5 : 0.0)); }
  double y(int j) const { return origin_y + row_pitch() * j; }
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  }
  // Column i and row j of particle index k (index's inverse), and its reference position.
  std::array<int, 2> column_row(std::size_t k) const {
    return {static_cast<int>(k % static_cast<std::size_t>(nx)), static_cast<int>(k / static_cast<std::size_t>(nx))};
  }
  std::array<double, 2> position(std::size_t k) const {
    const auto [i, j] = column_row(k);
    return {x(i, j), y(j)};
  }

  // Index offset from a particle in row j to its partner in direction d.
  std::ptrdiff_t partner_offset(BondDirection d, int j) const;
  // Partner (i', j') of (i, j) in direction d; may lie outside the grid.
  std::array<int, 2> partner(BondDirection d, int i, int j) const;
  // The columns i of row j whose partner in direction d lies inside the grid: [first, last).
  std::array<int, 2> valid_columns(BondDirection d, int j) const;
  // The packed slot of bond (d, owner) and back; the two particles a packed slot joins.
  std::uint32_t pack(BondSlot b) const {
    return static_cast<std::uint32_t>(static_cast<std::size_t>(b.direction) * size() + b.owner);
  }
  BondSlot unpack(std::uint32_t slot) const {
    return {static_cast<BondDirection>(slot / size()), slot % size()};
  }
  std::array<std::size_t, 2> bond_ends(BondSlot b) const {
    const int j = static_cast<int>(b.owner / static_cast<std::size_t>(nx));
    return {b.owner, static_cast<std::size_t>(static_cast<std::ptrdiff_t>(b.owner) + partner_offset(b.direction, j))};
  }
  std::array<std::size_t, 2> bond_ends(std::uint32_t slot) const { return bond_ends(unpack(slot)); }
  // Rows j whose bonds in direction d can exist: East in every row, the others below the top.
  int last_row(BondDirection d) const { return d == BondDirection::East ? ny : ny - 1; }
};

// Smallest grid of spacing r0 that covers [x0, x1] x [y0, y1], anchored so that a particle
// sits at (x0, y0).
TriangularLattice lattice_covering(double spacing, double x0, double x1, double y0, double y1);

}  // namespace hlpm
