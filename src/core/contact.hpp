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
// Where contact can act: a particle that still has all six bonds is fenced in by its neighbours
// (their bonds repel), so no unbonded particle comes within r0 of it; a contact pair is two
// particles that each lack a bond. Those that lack one inside the grid (a bond broken, cut by a
// notch, or towards a hole or an unbonded material) are open; the others that lack one lie on
// the grid's edge, or next to an absent point at a row's end, and face outside. Two edge particles that were never open would meet only if an
// intact body folded onto itself, so a pair needs an open particle or one of its lattice
// neighbours (kept as a margin): the active particles. The candidates are the active particles
// and the edge; a body with no open particle (an intact beam) pays nothing, and once one breaks,
// in proportion to its crack faces plus a pass over its edge.
//
// Every candidate pair closer than r0 + skin with an active member goes into a per-particle
// neighbour list (from a cell grid), rebuilt once a candidate has moved half a skin since the
// last build, or when a break opens new particles. Each particle sums its own list in index order,
// so the result does not depend on the thread count, nor on when the lists were built.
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
  bool idle_without_breaks() const override { return open_count_ == 0; }
  void transfer(Transfer& t) override;

  std::size_t rebuilds() const { return rebuilds_; }
  std::size_t candidate_count() const { return candidates_.size(); }
  std::size_t candidate_pairs() const { return neighbours_.size() / 2; }
  double max_stiffness() const { return max_stiffness_; }

 private:
  void rebuild(const State& s);
  bool needs_rebuild(const State& s) const;
  bool at_row_end(std::size_t k) const;
  // Marks k as lacking a bond; true when it was not marked yet.
  bool mark_open(std::size_t k);
  // The grid points adjacent to k inside the grid (up to six) and the packed slot of the bond
  // that would join each to k; returns how many.
  int lattice_neighbours(std::size_t k, std::array<std::uint32_t, 6>& other, std::array<std::uint32_t, 6>& slot) const;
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
  static constexpr std::uint8_t kEdge = 1, kActive = 2;  // is_candidate_ marks
  std::vector<std::uint8_t> open_;        // per grid point: 1 once it lacks a bond within the grid
  std::size_t open_count_ = 0;
  std::vector<std::uint32_t> edge_;       // the present particles on the grid's edge, ascending
  std::vector<std::uint32_t> candidates_; // active and edge particles, ascending
  bool stale_ = false;                    // open particles were added since the last build
  // Neighbour lists (CSR) of the candidates: for candidates_[c], neighbours_[begin_[c] ..
  // begin_[c+1]) and the slot of the lattice bond that joins them, or -1 when they never were
  // lattice neighbours; x_built_, y_built_ per candidate.
  std::vector<std::uint32_t> begin_;
  std::vector<std::uint32_t> neighbours_;
  std::vector<std::int64_t> bond_slot_;
  std::vector<double> x_built_, y_built_;
  // The cell grid and the per-grid-point marks, kept between rebuilds so a rebuild allocates
  // nothing new.
  std::vector<std::uint32_t> cell_start_, cell_items_, fill_;
  std::vector<std::uint8_t> is_candidate_;
  std::size_t rebuilds_ = 0;
  bool built_ = false;
};

}  // namespace hlpm
