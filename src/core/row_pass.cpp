#include "core/row_pass.hpp"

#include <algorithm>

namespace hlpm {

namespace {

bool reaches(const RowPass& g, int t) {
  const auto [first, end] = g.owner_rows();
  return t >= first && t <= end;  // its owner rows and the row above them
}

// Row t of every group that reaches it, in order, each adding onto fx, fy, the last of them
// also advancing the row. Onto the bits fx, fy hold, a group that does not reach a row would
// add only zeros: a row no group reaches is advanced by the last group's gather alone.
void gather_row(const std::vector<RowPass*>& groups, int t, State& s, Advance* advance, bool onto) {
  std::size_t last = groups.size() - 1;
  while (last > 0 && !reaches(*groups[last], t)) --last;
  if (last == 0 && !reaches(*groups[0], t)) last = groups.size() - 1;
  for (std::size_t g = 0; g < last; ++g)
    if (reaches(*groups[g], t)) groups[g]->gather(t, s, nullptr, true);
  groups[last]->gather(t, s, advance, onto);
}

}  // namespace

void run_row_pass(const std::vector<RowPass*>& groups, int rows, ForceContext& ctx, Advance* advance, bool onto,
                  bool parallel) {
  State& s = ctx.state;
  for (RowPass* g : groups) g->begin_pass(parallel);
  if (parallel) {
    // The drift writes the next arrays, so no row's sweep sees a moved particle.
#pragma omp parallel
    {
      for (RowPass* g : groups) {
        const auto [first, end] = g->owner_rows();
#pragma omp for schedule(static)
        for (int t = first; t < end; ++t) g->sweep(s, t);
      }
      // Each thread counts its runaways apart; the integer total is the same for any split.
      Advance mine;
      if (advance) {
        mine = *advance;
        mine.runaway = 0;
      }
#pragma omp for schedule(static)
      for (int t = 0; t < rows; ++t) gather_row(groups, t, s, advance ? &mine : nullptr, onto);
      if (advance) {
#pragma omp atomic
        advance->runaway += mine.runaway;
      }
    }
  } else {
    for (int t = 0; t < rows; ++t) {
      for (RowPass* g : groups) {
        const auto [first, end] = g->owner_rows();
        if (t >= first && t < end) g->sweep(s, t);
      }
      // Row t's force is final: no later row's bonds add to it. Its kick and drift go to the
      // next state's arrays, so the bonds of row t+1 still see the positions of this step.
      gather_row(groups, t, s, advance, onto);
    }
  }
  for (RowPass* g : groups) g->end_pass(ctx);
}

}  // namespace hlpm
