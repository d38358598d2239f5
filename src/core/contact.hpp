#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/body.hpp"
#include "core/effect.hpp"

namespace hlpm {

// Repulsive-only contact between unbonded particles closer than r0 (docs/model.md 3.5). Choice: the
// linear law of the softer of the two materials, F = S (r0 - d) along the line of centres, only
// in compression. Pairs joined by an intact bond are left to the bond.
//
// Candidates come from a cell grid: every pair closer than r0 + skin goes into a per-particle
// neighbour list, rebuilt once some particle has moved half a skin since the last build. Each
// particle sums its own list in list order, so the result does not depend on the thread count.
class Contact final : public Effect {
 public:
  // stiffness_override > 0 replaces the per-pair softer stiffness; skin as a fraction of r0.
  Contact(const Body& body, double stiffness_override, double skin_fraction, double min_mass);

  std::string name() const override { return "contact"; }
  // Two particles whose bond broke in this evaluation repel from the same evaluation on.
  EffectPhase phase() const override { return EffectPhase::AfterBreaks; }
  // Must run after the axial bonds of the same step: a pair whose bond broke in this
  // evaluation is in contact from this evaluation on.
  void add_forces(ForceContext& ctx) override;
  double potential_energy(const State& s) const override;
  double max_frequency_squared() const override;
  void save(Archive& a, const std::string& prefix) const override;
  void restore(const Archive& a, const std::string& prefix) override;

  std::size_t rebuilds() const { return rebuilds_; }
  std::size_t candidate_pairs() const { return neighbours_.size() / 2; }
  double max_stiffness() const { return max_stiffness_; }

 private:
  void rebuild(const State& s);
  bool needs_rebuild(const State& s) const;
  double pair_stiffness(std::size_t a, std::size_t b) const;
  // The lattice bond in this packed slot is still intact.
  bool bonded(std::uint32_t slot) const {
    const BondSlot b = lattice_.unpack(slot);
    return bonded_[b.direction_index()][b.owner] != 0;
  }

  TriangularLattice lattice_;
  double r0_;
  double skin_;
  double min_mass_;
  double max_stiffness_ = 0;
  std::vector<double> stiffness_;         // per grid point: its material's S0 (0: absent)
  std::array<std::vector<std::uint8_t>, kDirections> bonded_;  // intact bonds, from the break events
  std::vector<std::uint32_t> present_;    // the particles, in grid order
  // Neighbour lists (CSR): for particle k, neighbours_[begin_[k] .. begin_[k+1]) and the slot of
  // the lattice bond that joins them, or -1 when they never were lattice neighbours.
  std::vector<std::uint32_t> begin_;
  std::vector<std::uint32_t> neighbours_;
  std::vector<std::int64_t> bond_slot_;
  std::vector<double> x_built_, y_built_;
  // The cell grid, kept between rebuilds so a rebuild allocates nothing new.
  std::vector<std::uint32_t> cell_start_, cell_items_;
  std::size_t rebuilds_ = 0;
  bool built_ = false;
};

}  // namespace hlpm
