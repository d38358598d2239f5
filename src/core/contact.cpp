#include "core/contact.hpp"

#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace hlpm {

Contact::Contact(const Body& body, double stiffness_override, double skin_fraction, double min_mass)
    : lattice_(body.lattice), r0_(body.lattice.spacing), skin_(skin_fraction * body.lattice.spacing), min_mass_(min_mass) {
  const std::size_t n = lattice_.size();
  stiffness_.assign(n, 0.0);
  open_.assign(n, 0);
  is_candidate_.assign(n, 0);
  bonded_ = body.bond;
  std::array<std::uint32_t, 6> other{}, slot{};
  for (std::size_t k = 0; k < n; ++k) {
    if (!body.present(k)) continue;
    stiffness_[k] = stiffness_override > 0 ? stiffness_override
                                           : body.materials[static_cast<std::size_t>(body.material[k])].law.stiffness_at_rest();
    max_stiffness_ = std::max(max_stiffness_, stiffness_[k]);
    const int count = lattice_neighbours(k, other, slot);
    bool edge = count < 6;
    for (int q = 0; q < count; ++q) {
      if (bonded(slot[static_cast<std::size_t>(q)])) continue;
      // A missing point at a row's end (the odd rows' last point, half a spacing past a body's
      // end) is outside, as a point beyond the grid is: k faces it as an edge particle does.
      // A missing point between two present ones in its row is a gap something can close.
      const std::uint32_t o = other[static_cast<std::size_t>(q)];
      if (!body.present(o) && at_row_end(o)) edge = true;
      else mark_open(k);
    }
    if (edge) edge_.push_back(static_cast<std::uint32_t>(k));
  }
}

bool Contact::at_row_end(std::size_t k) const {
  const int i = lattice_.column_row(k)[0];
  return i == 0 || i == lattice_.nx - 1;
}

double Contact::pair_stiffness(std::size_t a, std::size_t b) const { return std::min(stiffness_[a], stiffness_[b]); }

int Contact::lattice_neighbours(std::size_t k, std::array<std::uint32_t, 6>& other,
                                std::array<std::uint32_t, 6>& slot) const {
  const int nx = lattice_.nx;
  const auto [i, j] = lattice_.column_row(k);
  int count = 0;
  const auto add = [&](int pi, int pj, BondDirection d, bool k_owns) {
    if (pi < 0 || pi >= nx || pj < 0 || pj >= lattice_.ny) return;
    const std::size_t q = lattice_.index(pi, pj);
    other[static_cast<std::size_t>(count)] = static_cast<std::uint32_t>(q);
    slot[static_cast<std::size_t>(count)] = lattice_.pack({d, k_owns ? k : q});
    ++count;
  };
  // k's own three bonds, then the three it is the partner of (owned by the neighbour).
  for (int d = 0; d < kDirections; ++d) {
    const auto dir = static_cast<BondDirection>(d);
    const auto [pi, pj] = lattice_.partner(dir, i, j);
    add(pi, pj, dir, true);
  }
  const int odd = j & 1;
  add(i - 1, j, BondDirection::East, false);
  add(i - 1 + odd, j - 1, BondDirection::NorthEast, false);  // its NorthEast partner is k
  add(i + odd, j - 1, BondDirection::NorthWest, false);      // its NorthWest partner is k
  return count;
}

bool Contact::mark_open(std::size_t k) {
  if (open_[k]) return false;
  open_[k] = 1;
  ++open_count_;
  stale_ = true;
  return true;
}

bool Contact::needs_rebuild(const State& s) const {
  if (stale_ || !built_) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  double worst = 0;
  const std::size_t count = candidates_.size();
#pragma omp parallel for schedule(static) reduction(max : worst) if (parallel_worthwhile(count))
  for (std::size_t c = 0; c < count; ++c) {
    const std::size_t k = candidates_[c];
    const double dx = s.x[k] - x_built_[c], dy = s.y[k] - y_built_[c];
    worst = std::max(worst, dx * dx + dy * dy);
  }
  // A non-finite position makes worst NaN: rebuild never helps then; the run's finite check reports it.
  return worst > limit2;
}

void Contact::rebuild(const State& s) {
  ++rebuilds_;
  built_ = true;
  if (stale_) {
    // The open particles and their present lattice neighbours (active), and the grid's edge
    // particles (which a loose piece can reach from outside), in index order.
    std::array<std::uint32_t, 6> other{}, slot{};
    for (std::uint32_t k : candidates_) is_candidate_[k] = 0;
    candidates_.clear();
    for (std::uint32_t k : edge_) is_candidate_[k] = kEdge;
    const std::size_t n = lattice_.size();
    for (std::size_t k = 0; k < n; ++k) {
      if (!open_[k] || stiffness_[k] == 0.0) continue;
      is_candidate_[k] = kActive;
      const int count = lattice_neighbours(k, other, slot);
      for (int q = 0; q < count; ++q)
        if (stiffness_[other[static_cast<std::size_t>(q)]] != 0.0) is_candidate_[other[static_cast<std::size_t>(q)]] = kActive;
    }
    for (std::size_t k = 0; k < n; ++k)
      if (is_candidate_[k]) candidates_.push_back(static_cast<std::uint32_t>(k));
    stale_ = false;
  }
  const std::size_t count = candidates_.size();
  x_built_.resize(count);
  y_built_.resize(count);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (std::size_t c = 0; c < count; ++c) {
    const std::size_t k = candidates_[c];
    x_built_[c] = s.x[k];
    y_built_[c] = s.y[k];
    if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
    x0 = std::min(x0, s.x[k]);
    x1 = std::max(x1, s.x[k]);
    y0 = std::min(y0, s.y[k]);
    y1 = std::max(y1, s.y[k]);
  }
  begin_.assign(count + 1, 0);
  neighbours_.clear();
  bond_slot_.clear();
  if (count == 0) return;
  const double reach = r0_ + skin_;
  // Cells at least as wide as the reach, and never more than a few per candidate, so a particle
  // thrown far away cannot make the grid huge.
  double h = reach;
  const double max_cells = 4.0 * static_cast<double>(count) + 16.0;
  while (((x1 - x0) / h + 1) * ((y1 - y0) / h + 1) > max_cells) h *= 2;
  const auto gx = static_cast<std::size_t>((x1 - x0) / h) + 1;
  const auto gy = static_cast<std::size_t>((y1 - y0) / h) + 1;
  auto cell_of = [&](std::size_t k) {
    const auto cx = std::min(gx - 1, static_cast<std::size_t>(std::max(0.0, (s.x[k] - x0) / h)));
    const auto cy = std::min(gy - 1, static_cast<std::size_t>(std::max(0.0, (s.y[k] - y0) / h)));
    return cy * gx + cx;
  };
  cell_start_.assign(gx * gy + 1, 0);
  for (std::uint32_t k : candidates_) ++cell_start_[cell_of(k) + 1];
  for (std::size_t c = 0; c < gx * gy; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(count);
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::uint32_t k : candidates_) cell_items_[fill_[cell_of(k)]++] = k;

  const double reach2 = reach * reach;
  std::vector<std::uint32_t> found;
  std::array<std::uint32_t, 6> other{}, slot{};
  for (std::size_t c = 0; c < count; ++c) {
    const std::size_t k = candidates_[c];
    begin_[c] = static_cast<std::uint32_t>(neighbours_.size());
    const std::size_t cell0 = cell_of(k);
    const std::size_t cx = cell0 % gx, cy = cell0 / gx;
    found.clear();
    for (std::size_t yy = cy > 0 ? cy - 1 : 0; yy <= std::min(gy - 1, cy + 1); ++yy)
      for (std::size_t xx = cx > 0 ? cx - 1 : 0; xx <= std::min(gx - 1, cx + 1); ++xx) {
        const std::size_t cell = yy * gx + xx;
        for (std::uint32_t q = cell_start_[cell]; q < cell_start_[cell + 1]; ++q) {
          const std::uint32_t o = cell_items_[q];
          // Two edge particles that never lost a bond meet only if an intact body folds onto itself.
          if (o == k || (is_candidate_[k] != kActive && is_candidate_[o] != kActive)) continue;
          const double dx = s.x[o] - s.x[k], dy = s.y[o] - s.y[k];
          if (dx * dx + dy * dy < reach2) found.push_back(o);
        }
      }
    std::sort(found.begin(), found.end());
    const int near = lattice_neighbours(k, other, slot);
    for (std::uint32_t o : found) {
      neighbours_.push_back(o);
      std::int64_t joined = -1;
      for (int q = 0; q < near; ++q)
        if (other[static_cast<std::size_t>(q)] == o) joined = slot[static_cast<std::size_t>(q)];
      bond_slot_.push_back(joined);
    }
  }
  begin_[count] = static_cast<std::uint32_t>(neighbours_.size());
}

void Contact::add_forces(ForceContext& ctx) {
  State& s = ctx.state;
  for (BreakEvent& e : ctx.breaks) {
    const BondSlot b = lattice_.unpack(e.slot);
    bonded_[b.direction_index()][b.owner] = 0;
    const auto ends = lattice_.bond_ends(b);
    for (std::size_t p : ends) mark_open(p);
    // A pair that broke closer than r0 is in contact from this evaluation on: the overlap's
    // energy stays stored here, and only the rest leaves with the bond (docs/model.md 5).
    const double d = std::hypot(s.x[ends[1]] - s.x[ends[0]], s.y[ends[1]] - s.y[ends[0]]);
    if (d < r0_) e.kept += 0.5 * pair_stiffness(ends[0], ends[1]) * (r0_ - d) * (r0_ - d);
  }
  if (open_count_ == 0) return;
  if (needs_rebuild(s)) rebuild(s);
  const double r02 = r0_ * r0_;
  const std::size_t count = candidates_.size();
  double* fx = s.fx.data();
  double* fy = s.fy.data();
#pragma omp parallel for schedule(static) if (parallel_worthwhile(count))
  for (std::size_t c = 0; c < count; ++c) {
    const std::size_t k = candidates_[c];
    double gx = 0, gy = 0;
    for (std::uint32_t q = begin_[c]; q < begin_[c + 1]; ++q) {
      const std::size_t o = neighbours_[q];
      const double dx = s.x[k] - s.x[o], dy = s.y[k] - s.y[o];
      const double r2 = dx * dx + dy * dy;
      if (r2 >= r02) continue;
      const std::int64_t slot = bond_slot_[q];
      if (slot >= 0 && bonded(static_cast<std::uint32_t>(slot))) continue;
      // The floor keeps two coincident points finite; it is far below any real distance.
      const double d = std::sqrt(r2 + 1e-24 * r02);
      const double push = pair_stiffness(k, o) * (r0_ - d) / d;
      gx += push * dx;
      gy += push * dy;
    }
    fx[k] += gx;
    fy[k] += gy;
  }
}

double Contact::potential_energy(const State& s) const {
  if (!built_) return 0.0;
  double total = 0;
  for (std::size_t c = 0; c < candidates_.size(); ++c) {
    const std::size_t k = candidates_[c];
    for (std::uint32_t q = begin_[c]; q < begin_[c + 1]; ++q) {
      const std::size_t o = neighbours_[q];
      if (o < k) continue;
      const double d = std::hypot(s.x[k] - s.x[o], s.y[k] - s.y[o]);
      if (d >= r0_) continue;
      const std::int64_t slot = bond_slot_[q];
      if (slot >= 0 && bonded(static_cast<std::uint32_t>(slot))) continue;
      total += 0.5 * pair_stiffness(k, o) * (r0_ - d) * (r0_ - d);
    }
  }
  return total;
}

double Contact::max_frequency_squared() const {
  // A pair is either bonded or in contact, and no more than six particles fit within r0 of a
  // particle while their mutual distances stay above 0.87 r0 (seven would need a chord of
  // 2 r0 sin(180/7 deg)), so contacts bound like a lattice of central springs, 6 S/m; adding this
  // to the bonds' bound counts every pair twice, which is safe.
  return 6.0 * max_stiffness_ / min_mass_;
}

// The neighbour lists are saved as built: rebuilt at another state they could list the pairs
// in another order, and the sum of the forces would differ in the last bits.
void Contact::transfer(Transfer& t) {
  for (int d = 0; d < kDirections; ++d) t("bonded_" + std::to_string(d), bonded_[d]);
  t("open", open_);
  t("candidates", candidates_, Length::Any);
  t("stale", stale_);
  t("candidate_begin", begin_, Length::Any);
  t("neighbours", neighbours_, Length::Any);
  t("bond_slot", bond_slot_, Length::Any);
  t("candidate_x_built", x_built_, Length::Any);
  t("candidate_y_built", y_built_, Length::Any);
  t("rebuilds", rebuilds_);
  t("built", built_);
  if (!t.restoring()) return;
  // What follows from the fields: the open count, and the candidates' marks (active: open, or
  // a neighbour of an open one), as rebuild() sets them.
  open_count_ = static_cast<std::size_t>(std::count(open_.begin(), open_.end(), std::uint8_t{1}));
  std::fill(is_candidate_.begin(), is_candidate_.end(), std::uint8_t{0});
  for (std::uint32_t k : candidates_) is_candidate_[k] = kEdge;
  std::array<std::uint32_t, 6> other{}, slot{};
  for (std::uint32_t k : candidates_) {
    if (!open_[k]) continue;
    is_candidate_[k] = kActive;
    const int count = lattice_neighbours(k, other, slot);
    for (int q = 0; q < count; ++q)
      if (stiffness_[other[static_cast<std::size_t>(q)]] != 0.0) is_candidate_[other[static_cast<std::size_t>(q)]] = kActive;
  }
}

}  // namespace hlpm
