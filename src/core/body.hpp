#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/lattice.hpp"
#include "core/materials.hpp"

namespace hlpm {

// A shape of the body: a rectangle, or the circle inscribed in its box (a square). It holds
// the particles whose position (after the odd-row shift of +r0/2) lies inside it (docs/model.md
// 1), so a body symmetric about a vertical line is built symmetric: x in [0, 12.7] at
// r0 = 0.05 cm gives 255 particles on even rows and 254 on odd rows. A strip with the same count
// on every row reaches r0/2 further: [0, 64.1] at r0 = 0.2 cm, 321 a row.
enum class RegionShape : std::uint8_t { Rectangle, Circle };

struct Region {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // cm: the rectangle, or the circle's box
  int material = 0;   // index into BodyDefinition::materials; ignored for holes
  bool hole = false;  // removes the particles it holds
  RegionShape shape = RegionShape::Rectangle;

  // A circle of centre (x, y) and radius r, cm.
  static Region circle(double x, double y, double r, int material, bool hole) {
    return {x - r, x + r, y - r, y + r, material, hole, RegionShape::Circle};
  }
  // Whether the point (x, y) lies in it, its edge widened by tol (cm): the membership rule.
  bool contains(double x, double y, double tol) const;
};

// A cut: bonds that cross the segment are never created (docs/model.md 6.1's edge crack). The notch
// runs from its mouth (start) to its tip (end); the crack tracker seeds the main crack here.
struct Notch {
  double x_start = 0, y_start = 0, x_end = 0, y_end = 0;  // cm
};

// Overrides of the interface-bond rule of docs/model.md 3.4 (0: use the rule).
struct InterfaceOverride {
  double stiffness = 0;       // S0, dyn/cm
  double failure_strain = 0;  // (rt - r0)/r0
};

struct BodyDefinition {
  double spacing = 0;  // r0, cm
  std::vector<Material> materials;
  std::vector<Region> regions;  // applied in order; a later region overwrites an earlier one
  std::vector<Notch> notches;
  InterfaceOverride interface_override;
};

// The built body on its lattice grid. Absent grid points (outside every region or in a hole)
// have material -1 and no bonds.
struct Body {
  TriangularLattice lattice;
  std::vector<Material> materials;
  InterfaceOverride interface_override;
  std::vector<std::int16_t> material;                        // per grid point, -1: absent
  std::array<std::vector<std::uint8_t>, kDirections> bond;   // 1 where an original bond exists
  std::array<std::vector<std::uint8_t>, kDirections> notch;  // 1 where a notch cut a bond
  std::vector<std::uint8_t> original_bonds;                  // per particle, 0..6
  std::vector<Notch> notches;
  std::size_t particle_count = 0;
  std::size_t bond_count = 0;

  bool present(std::size_t k) const { return material[k] >= 0; }
};

// Builds the grid, assigns materials and creates every nearest-neighbour bond not cut by a
// notch. Throws std::invalid_argument when the definition is inconsistent.
Body build_body(const BodyDefinition& def);

// Memory the body and its simulation will need, estimated before anything is allocated.
std::size_t estimate_memory_bytes(const BodyDefinition& def);

// The mass of a particle of the lightest material, g: the stable step's bound of an effect
// that may act on any particle (contact, rigid tools).
double lightest_particle_mass(const Body& body);

}  // namespace hlpm
