#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/body.hpp"
#include "core/bond_failure.hpp"
#include "core/bond_law.hpp"
#include "core/bond_scatter.hpp"
#include "core/effect.hpp"
#include "core/lattice.hpp"
#include "core/precision.hpp"
#include "core/row_pass.hpp"

namespace hlpm {

// Axial bonds of one law (one material, or one interface pair). The bonds of a lattice
// direction form one slot per particle, so a row's bonds stream through memory with the
// partner at a fixed offset; one loop, written once, serves every law.
class AxialBonds final : public Effect, public RowPass {
 public:
  // members[d][k] = 1 for each bond slot of this group. max_compression bounds the
  // compression (1 - r/r0) the stable step is computed for. With scatter, each bond breaks at
  // its own length (docs/model.md 3.6); without, no per-bond array exists. With single precision
  // the loop computes in float (docs/model.md 2.1); only that precision's arrays exist.
  AxialBonds(std::string name, const TriangularLattice& lattice, const BondLaw& law,
             const std::array<std::vector<std::uint8_t>, kDirections>& members, double min_mass,
             double max_compression, const BondScatter* scatter = nullptr,
             Precision precision = Precision::Double);

  std::string name() const override { return name_; }
  EffectPhase phase() const override { return EffectPhase::Bonds; }
  void add_forces(ForceContext& ctx) override;
  // On one thread row by row (the forces of row t are final once rows t-1 and t are swept);
  // on several, every row swept and then each summed and advanced.
  RowPass* row_pass() override { return this; }
  void begin_pass(bool every_row) override;
  std::array<int, 2> owner_rows() const override { return {row_begin_, row_end_}; }
  void sweep(const State& s, int t) override { sweep_pass_(s, t); }
  void gather(int t, State& s, Advance* advance, bool accumulate) override;
  void end_pass(ForceContext& ctx) override { finish_evaluation(ctx); }
  double potential_energy(const State& s) const override;
  double max_frequency_squared() const override;
  bool over_compressed() const override { return over_compressed_; }
  void set_compression_allowance(double c) override { max_compression_ = c; }
  double min_length_ratio(const State& s) const override;
  double sampled_min_length_ratio() const override { return sampled_min_ratio_; }
  void transfer(Transfer& t) override;
  void append_intact_bonds(std::vector<std::uint32_t>& ends) const override;
  std::string describe_particle(const State& s, std::size_t k) const override;

  const BondLaw& law() const { return law_; }
  Precision precision() const { return precision_; }
  std::size_t bond_count() const { return bond_count_; }
  // 1 while the bond in slot (d, k) is intact; for readers of the state (tracker, output).
  bool intact(int d, std::size_t k) const;
  // Rebuilds from a bond state (checkpoints): alive[d][k] for each member slot.
  std::size_t intact_count() const;
  bool scattered() const { return !break2_[0].empty(); }
  // The tensile break length of the bond in slot (d, k), cm: its own with scatter.
  double break_length(int d, std::size_t k) const;
  // The law's state of the bond in slot (d, k): the cohesive law's largest strain reached
  // (docs/model.md 3.7); 0 for a law without a history.
  double history(int d, std::size_t k) const;

 private:
  // The bond forces on the partners, of every row (add_forces, which may split rows between
  // threads; allocated on its first use) and of the last two rows (step_alone on one thread), in the
  // precision the loop computes in.
  template <class T>
  struct ForceRows {
    std::array<std::vector<T>, kDirections> all_x, all_y;
    std::array<std::array<std::vector<T>, kDirections>, 2> ring_x, ring_y;
    // A row of +0 and one of -0: x - (+0) and x + (-0) are x, bit for bit (-0 included), so a
    // contribution a row lacks reads from these and the fused pass needs no branch.
    std::vector<T> plus_zero, minus_zero;
  };

  std::size_t local(std::size_t k) const { return k - base_; }
  void record_breaks(const State& s, std::vector<BreakEvent>& out, double time);
  // Calls f(failure, kernel, rows) with the group's failure test, the law's kernel and the force
  // rows, all in the simulation's precision: the loops are compiled for each combination.
  template <class F>
  void with_kernel(F&& f);
  // Calls f(failure) with the failure test of this group's bonds in precision T: the law's
  // tensile limit or each bond's own, and the compressive limit where the law has one.
  template <class T, class Law, class F>
  void with_failure(const Law& law, F&& f) const;
  // The bonds of owner row j through the law's kernel; rows(d, j) gives the row's force arrays.
  template <class Failure, class Kernel, class Rows>
  void sweep_row(const Failure& failure, const Kernel& kernel, const State& s, int j, Rows&& rows);
  // The total force on the particles of row t from the swept rows t and t-1 (rows(d, j) gives
  // them), into fx, fy (onto what they hold, with accumulate) in one pass; with advance, also
  // the row's kick and drift (step_alone).
  template <class T, class Rows>
  void gather_row(int t, State& s, Advance* advance, bool accumulate, const ForceRows<T>& force_rows,
                  Rows&& rows) const;
  template <class T>
  void ensure_zero_rows(ForceRows<T>& force_rows) const;
  // The rows(d, j) accessor of every row's bond forces, allocated on its first use.
  template <class T>
  auto every_row(ForceRows<T>& force_rows);
  // The rows(d, j) accessor of the last two rows' bond forces (j and j - 1), allocated by
  // ensure_ring_rows.
  template <class T>
  auto ring_rows(ForceRows<T>& force_rows);
  template <class T>
  void ensure_ring_rows(ForceRows<T>& force_rows) const;

  // Break events, the compression flag and the dissipated energy of the evaluation just swept.
  void finish_evaluation(ForceContext& ctx);
  void allocate_history();  // for a law with a history only
  // The history arrays of precision T; the energy row j's bonds have dissipated by their
  // histories, and its booking after a sweep in which grew of its histories grew.
  template <class T>
  std::array<std::vector<T>, kDirections>& history_rows();
  double dissipated_in_row(int j) const;
  void book_dissipation(int j, int grew);
  double history_of(int d, std::size_t l) const;  // by local slot; 0 without a history
  double bond_energy(int d, std::size_t l, double r) const;  // the stored energy of a bond at length r, erg
  // Calls visit(direction, owner, partner, local slot) for every bond slot of owner row j.
  template <class Visit>
  void for_each_bond_of_row(int j, Visit&& visit) const;
  // Calls visit(direction, local slot, length) for every intact bond, in slot order.
  template <class Visit>
  void for_each_intact(const State& s, Visit&& visit) const;

  std::string name_;
  TriangularLattice lattice_;
  BondLaw law_;
  Precision precision_ = Precision::Double;
  double min_mass_ = 0;
  double max_compression_ = 0;
  int row_begin_ = 0, row_end_ = 0;  // owner rows [begin, end)
  std::size_t base_ = 0;             // grid index of the first slot
  std::size_t bond_count_ = 0;
  std::array<std::vector<std::uint8_t>, kDirections> alive_;   // the hot loop's mask
  std::array<std::vector<std::uint8_t>, kDirections> status_;  // 0 no bond, 1 intact, 2 broken
  // Each bond's own break length squared, cm^2; empty without scatter (and its float copy,
  // empty unless single precision).
  std::array<std::vector<double>, kDirections> break2_;
  std::array<std::vector<float>, kDirections> break2_single_;
  // The rest vector of each direction, cm, from which the single-precision loop measures a
  // bond's displacement, and |rest vector|^2 - r0^2 (0 but for rounding).
  std::array<std::array<double, 2>, kDirections> rest_vector_{};
  std::array<float, kDirections> rest_mismatch_{};
  // The law's per-bond history (docs/model.md 3.7) in the loop's precision: empty for a law
  // without one. Per owner row: what its bonds have dissipated, erg, and what the last
  // evaluation added to it.
  std::array<std::vector<double>, kDirections> history_;
  std::array<std::vector<float>, kDirections> history_single_;
  std::vector<double> row_dissipated_, row_dissipating_;
  ForceRows<double> rows_double_;
  ForceRows<float> rows_single_;
  // The row pass under way: whether it keeps every row's forces, and its sweep of one row
  // through the law's kernel and the failure test chosen at its start.
  bool every_row_pass_ = false;
  std::function<void(const State&, int)> sweep_pass_;
  std::vector<int> row_breaks_;
  std::vector<int> row_compressed_;
  bool over_compressed_ = false;
  mutable double sampled_min_ratio_ = 1.0;  // of the last potential_energy pass
};

}  // namespace hlpm
