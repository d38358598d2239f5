#include "core/contact.hpp"

#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace hlpm {

Contact::Contact(const Body& body, double stiffness_override, double skin_fraction, double min_mass)
    : lattice_(body.lattice), r0_(body.lattice.spacing), skin_(skin_fraction * body.lattice.spacing), min_mass_(min_mass) {
  const std::size_t n = lattice_.size();
  stiffness_.assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    if (!body.present(k)) continue;
    present_.push_back(static_cast<std::uint32_t>(k));
    stiffness_[k] = stiffness_override > 0 ? stiffness_override
                                           : body.materials[static_cast<std::size_t>(body.material[k])].law.stiffness_at_rest();
    max_stiffness_ = std::max(max_stiffness_, stiffness_[k]);
  }
  bonded_ = body.bond;
}

double Contact::pair_stiffness(std::size_t a, std::size_t b) const { return std::min(stiffness_[a], stiffness_[b]); }

bool Contact::needs_rebuild(const State& s) const {
  if (!built_) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  double worst = 0;
  const std::size_t count = present_.size();
#pragma omp parallel for schedule(static) reduction(max : worst) if (parallel_worthwhile(count))
  for (std::size_t a = 0; a < count; ++a) {
    const std::size_t k = present_[a];
    const double dx = s.x[k] - x_built_[k], dy = s.y[k] - y_built_[k];
    worst = std::max(worst, dx * dx + dy * dy);
  }
  // A non-finite position makes worst NaN: rebuild never helps then; the run's finite check reports it.
  return worst > limit2;
}

void Contact::rebuild(const State& s) {
  ++rebuilds_;
  built_ = true;
  x_built_ = s.x;
  y_built_ = s.y;
  const std::size_t n = lattice_.size();
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (std::uint32_t k : present_) {
    if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
    x0 = std::min(x0, s.x[k]);
    x1 = std::max(x1, s.x[k]);
    y0 = std::min(y0, s.y[k]);
    y1 = std::max(y1, s.y[k]);
  }
  const double reach = r0_ + skin_;
  // Cells at least as wide as the reach, and never more than a few per particle, so a particle
  // thrown far away cannot make the grid huge.
  double h = reach;
  const double max_cells = 4.0 * static_cast<double>(present_.size()) + 16.0;
  while (((x1 - x0) / h + 1) * ((y1 - y0) / h + 1) > max_cells) h *= 2;
  const auto gx = static_cast<std::size_t>((x1 - x0) / h) + 1;
  const auto gy = static_cast<std::size_t>((y1 - y0) / h) + 1;
  auto cell_of = [&](std::size_t k) {
    const auto cx = std::min(gx - 1, static_cast<std::size_t>(std::max(0.0, (s.x[k] - x0) / h)));
    const auto cy = std::min(gy - 1, static_cast<std::size_t>(std::max(0.0, (s.y[k] - y0) / h)));
    return cy * gx + cx;
  };
  cell_start_.assign(gx * gy + 1, 0);
  for (std::uint32_t k : present_) ++cell_start_[cell_of(k) + 1];
  for (std::size_t c = 0; c < gx * gy; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(present_.size());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::uint32_t k : present_) cell_items_[fill[cell_of(k)]++] = k;

  // The lattice bond slot joining a and b, -1 if they were never nearest neighbours.
  const auto slot_of = [&](std::size_t a, std::size_t b) -> std::int64_t {
    for (std::size_t owner : {a, b}) {
      const std::size_t other = owner == a ? b : a;
      const int i = static_cast<int>(owner % static_cast<std::size_t>(lattice_.nx));
      const int j = static_cast<int>(owner / static_cast<std::size_t>(lattice_.nx));
      for (int d = 0; d < kDirections; ++d) {
        const auto [pi, pj] = lattice_.partner(static_cast<BondDirection>(d), i, j);
        if (pi < 0 || pi >= lattice_.nx || pj >= lattice_.ny) continue;
        if (lattice_.index(pi, pj) == other) return lattice_.pack({static_cast<BondDirection>(d), owner});
      }
    }
    return -1;
  };

  begin_.assign(n + 1, 0);
  neighbours_.clear();
  bond_slot_.clear();
  const double reach2 = reach * reach;
  std::vector<std::uint32_t> found;
  std::size_t next = 0;
  for (std::size_t k = 0; k < n; ++k) {
    begin_[k] = static_cast<std::uint32_t>(neighbours_.size());
    if (next >= present_.size() || present_[next] != k) continue;
    ++next;
    const std::size_t c = cell_of(k);
    const std::size_t cx = c % gx, cy = c / gx;
    found.clear();
    for (std::size_t yy = cy > 0 ? cy - 1 : 0; yy <= std::min(gy - 1, cy + 1); ++yy)
      for (std::size_t xx = cx > 0 ? cx - 1 : 0; xx <= std::min(gx - 1, cx + 1); ++xx) {
        const std::size_t cell = yy * gx + xx;
        for (std::uint32_t q = cell_start_[cell]; q < cell_start_[cell + 1]; ++q) {
          const std::uint32_t o = cell_items_[q];
          if (o == k) continue;
          const double dx = s.x[o] - s.x[k], dy = s.y[o] - s.y[k];
          if (dx * dx + dy * dy < reach2) found.push_back(o);
        }
      }
    std::sort(found.begin(), found.end());
    for (std::uint32_t o : found) {
      neighbours_.push_back(o);
      bond_slot_.push_back(slot_of(k, o));
    }
  }
  begin_[n] = static_cast<std::uint32_t>(neighbours_.size());
}

void Contact::add_forces(ForceContext& ctx) {
  State& s = ctx.state;
  for (const BreakEvent& e : ctx.breaks) {
    const BondSlot b = lattice_.unpack(e.slot);
    bonded_[b.direction_index()][b.owner] = 0;
  }
  if (needs_rebuild(s)) rebuild(s);
  const double r02 = r0_ * r0_;
  const std::size_t count = present_.size();
  double* fx = s.fx.data();
  double* fy = s.fy.data();
#pragma omp parallel for schedule(static) if (parallel_worthwhile(count))
  for (std::size_t a = 0; a < count; ++a) {
    const std::size_t k = present_[a];
    double gx = 0, gy = 0;
    for (std::uint32_t q = begin_[k]; q < begin_[k + 1]; ++q) {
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
  for (std::uint32_t k : present_)
    for (std::uint32_t q = begin_[k]; q < begin_[k + 1]; ++q) {
      const std::size_t o = neighbours_[q];
      if (o < k) continue;
      const double d = std::hypot(s.x[k] - s.x[o], s.y[k] - s.y[o]);
      if (d >= r0_) continue;
      const std::int64_t slot = bond_slot_[q];
      if (slot >= 0 && bonded(static_cast<std::uint32_t>(slot))) continue;
      total += 0.5 * pair_stiffness(k, o) * (r0_ - d) * (r0_ - d);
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
void Contact::save(Archive& a, const std::string& prefix) const {
  for (int d = 0; d < kDirections; ++d) a.put(prefix + "bonded_" + std::to_string(d), bonded_[d]);
  a.put(prefix + "begin", begin_);
  a.put(prefix + "neighbours", neighbours_);
  a.put(prefix + "bond_slot", bond_slot_);
  a.put(prefix + "x_built", x_built_);
  a.put(prefix + "y_built", y_built_);
  a.put_int(prefix + "rebuilds", static_cast<std::int64_t>(rebuilds_));
  a.put_int(prefix + "built", built_ ? 1 : 0);
}

void Contact::restore(const Archive& a, const std::string& prefix) {
  for (int d = 0; d < kDirections; ++d) a.get(prefix + "bonded_" + std::to_string(d), bonded_[d]);
  a.get(prefix + "begin", begin_, true);
  a.get(prefix + "neighbours", neighbours_, true);
  a.get(prefix + "bond_slot", bond_slot_, true);
  a.get(prefix + "x_built", x_built_, true);
  a.get(prefix + "y_built", y_built_, true);
  rebuilds_ = static_cast<std::size_t>(a.get_int(prefix + "rebuilds"));
  built_ = a.get_int(prefix + "built") != 0;
}

}  // namespace hlpm
