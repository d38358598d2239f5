#pragma once
#include <array>
#include <vector>

#include "core/effect.hpp"

namespace hlpm {

// Bonds whose forces can be computed a particle row at a time (docs/model.md 2): a row's bonds
// are swept, and a row's total is final once its own bonds and the row below's are. The bond
// groups of a body (one per material, one per interface pair) take one pass together, row by
// row, each adding onto the groups before it, and the last advancing each row as soon as its
// force is final: one pass over memory instead of a force pass per group, then a kick and drift.
class RowPass {
 public:
  virtual ~RowPass() = default;
  // Before a pass: with every_row, each row's bond forces are kept, so that rows can be swept
  // and then gathered by any thread; without, only the last two rows' (one thread, in order).
  virtual void begin_pass(bool every_row) = 0;
  // The rows [first, last) that own this group's bonds; sweep(s, t) takes those of row t.
  virtual std::array<int, 2> owner_rows() const = 0;
  virtual void sweep(const State& s, int t) = 0;
  // Row t's force from this group's swept rows t and t-1, into fx, fy (onto what they hold,
  // with accumulate); with advance, also the row's kick and drift. Any row of the grid: a row
  // this group does not reach keeps its force's bits.
  virtual void gather(int t, State& s, Advance* advance, bool accumulate) = 0;
  // After the pass: the breaks, the compression flag and the energy the evaluation dissipated.
  virtual void end_pass(ForceContext& ctx) = 0;
};

// One pass of the groups, in their order, over a grid of `rows` rows: every particle's force
// is the sum the groups' add_forces would give from zero (from what fx, fy hold with onto; more
// than one group needs onto, and fx, fy cleared first), in the same order, to the bit; with
// advance, every particle is also kicked and drifted into its next arrays. With parallel, every
// row is swept first, then each row summed and advanced by any thread.
void run_row_pass(const std::vector<RowPass*>& groups, int rows, ForceContext& ctx, Advance* advance, bool onto,
                  bool parallel);

}  // namespace hlpm
