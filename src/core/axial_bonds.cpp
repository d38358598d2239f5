#include "core/axial_bonds.hpp"

#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace hlpm {

namespace {

// The arithmetic of one row's bonds that is not the law's: the partner's offset and, for the
// single-precision loop, the direction's rest vector (ex, ey) and |e|^2 - r0^2.
template <class T>
struct RowFrame {
  std::ptrdiff_t off = 0;
  double ex = 0, ey = 0;
  T r0 = 0, mismatch = 0;
  T guard2 = 0;  // the compression guard's length squared
  T floor2 = 0;  // keeps 1/r finite for two unbonded points that coincide
  int n = 0;
};

// The bond loop: one row of one direction, in precision T, through the law's kernel and the
// group's failure test. No branches (the selects become blends) and only integer-sum
// reductions, so the compiler vectorises it; x and y point at the row's first owner, off at its
// partner. It counts the bonds that broke and the intact bonds shorter than the compression
// guard allows (a min reduction over doubles would not vectorise), and for a law with a history
// the bonds whose history grew.
template <class T, class Kernel, class Test, class Mask>
void bond_row(const Kernel& kernel, const Test& test, const RowFrame<T>& f, const double* __restrict x,
              const double* __restrict y, Mask* __restrict alive, T* __restrict fbx, T* __restrict fby,
              [[maybe_unused]] T* __restrict history, int& broke, int& compressed, int& grew) {
  int newly_broken = 0;
  int too_short = 0;
  [[maybe_unused]] int grown = 0;
  [[maybe_unused]] const float exf = static_cast<float>(f.ex), eyf = static_cast<float>(f.ey);
  [[maybe_unused]] const T r02 = f.r0 * f.r0;
  for (int i = 0; i < f.n; ++i) {
    BondStretch<T> b;
    T dx, dy;
    if constexpr (!detail::is_single<T>) {
      dx = x[i + f.off] - x[i];
      dy = y[i + f.off] - y[i];
      b.r2 = dx * dx + dy * dy;
      // floor2 is far below r2's last bit for any real bond; it only keeps 1/r finite for two
      // unbonded points that coincide, so that the product with keep = 0 stays 0.
      b.inv = 1.0 / std::sqrt(b.r2 + f.floor2);
      b.e_over_r = 1.0 - f.r0 * b.inv;
    } else {
      // docs/model.md 2.1: the bond's displacement from its rest vector is taken in double and
      // rounded: it is small, so float keeps its digits, and the extension follows from it
      // without cancellation: r^2 - r0^2 = mismatch + 2 e.u + u.u and e/r = (r^2 - r0^2) /
      // (r (r + r0)). Positions stay double, and so does the sum of a particle's forces.
      const auto ux = static_cast<float>(x[i + f.off] - x[i] - f.ex);
      const auto uy = static_cast<float>(y[i + f.off] - y[i] - f.ey);
      dx = exf + ux;
      dy = eyf + uy;
      const float c = f.mismatch + 2.0f * (exf * ux + eyf * uy) + (ux * ux + uy * uy);
      b.r2 = r02 + c;
      // The floor keeps e/r finite for two unbonded points that coincide; an intact bond never
      // comes near it.
      const float r2f = std::max(b.r2, f.floor2);
      b.inv = 1.0f / std::sqrt(r2f);
      b.e_over_r = c / (r2f + f.r0 * r2f * b.inv);
    }
    const int was = static_cast<int>(alive[i]);
    const int keep = was & static_cast<int>(test.intact(b.r2, i));
    if constexpr (detail::is_single<T>) b.inv *= static_cast<float>(keep);
    T f_over_r;
    if constexpr (Kernel::has_history) {
      // A bond intact before this evaluation takes its stretch into its history, also when it
      // breaks in it (its books then close at the state it broke in).
      const T before = history[i];
      const T now = kernel.advance_history(b, before, static_cast<T>(was));
      history[i] = now;
      // A history only grows; != rather than > lets GCC 12 vectorise the loop.
      grown += static_cast<int>(now != before);
      f_over_r = kernel.force_over_r(b, now);
    } else {
      f_over_r = kernel.force_over_r(b);
    }
    // A product, not a select: GCC 12 does not if-convert the select into a blend here.
    f_over_r *= static_cast<T>(keep);
    fbx[i] = f_over_r * dx;
    fby[i] = f_over_r * dy;
    alive[i] = static_cast<Mask>(keep);
    newly_broken += was - keep;
    too_short += keep & static_cast<int>(b.r2 < f.guard2);
  }
  broke += newly_broken;
  compressed += too_short;
  if constexpr (Kernel::has_history) grew += grown;
}

// The widest vector this build targets, in bytes: a loop over the byte mask takes that many
// bonds an iteration.
#if defined(__AVX512F__)
inline constexpr int kVectorBytes = 64;
#elif defined(__AVX__)
inline constexpr int kVectorBytes = 32;
#else
inline constexpr int kVectorBytes = 16;
#endif

// A row's bonds through bond_row: the whole iterations of the byte mask's vector as they are,
// the rest (up to kVectorBytes - 1 bonds, 62 of a beam's 254) with the mask widened to the
// lane width of T in a local copy, so that they too run in vectors of T instead of one by one
// in the loop's scalar remainder. Each bond's arithmetic is the same in any lane, so the bits
// are those of one loop over the row.
template <class T, class Kernel, class Test>
void bond_row_split(const Kernel& kernel, const Test& test, const RowFrame<T>& f, const double* x, const double* y,
                    std::uint8_t* alive, T* fbx, T* fby, T* history, int& broke, int& compressed, int& grew) {
  // A rest shorter than one vector of T stays in the loop's scalar remainder (the plate's rows
  // of 320 and 321 bonds): the second loop would cost more than it saves.
  const int rest = f.n % kVectorBytes;
  if (rest * static_cast<int>(sizeof(T)) < kVectorBytes)
    return bond_row(kernel, test, f, x, y, alive, fbx, fby, history, broke, compressed, grew);
  const int bulk = f.n - rest;
  RowFrame<T> head = f;
  head.n = bulk;
  if (bulk > 0) bond_row(kernel, test, head, x, y, alive, fbx, fby, history, broke, compressed, grew);
  using Lane = std::conditional_t<detail::is_single<T>, std::int32_t, std::int64_t>;
  std::array<Lane, kVectorBytes> wide;
  RowFrame<T> tail = f;
  tail.n = f.n - bulk;
  for (int i = 0; i < tail.n; ++i) wide[static_cast<std::size_t>(i)] = alive[bulk + i];
  bond_row(kernel, test.from(bulk), tail, x + bulk, y + bulk, wide.data(), fbx + bulk, fby + bulk,
           history ? history + bulk : nullptr, broke, compressed, grew);
  for (int i = 0; i < tail.n; ++i) alive[bulk + i] = static_cast<std::uint8_t>(wide[static_cast<std::size_t>(i)]);
}

}  // namespace

AxialBonds::AxialBonds(std::string name, const TriangularLattice& lattice, const BondLaw& law,
                       const std::array<std::vector<std::uint8_t>, kDirections>& members, double min_mass,
                       double max_compression, const BondScatter* scatter, Precision precision)
    : name_(std::move(name)),
      lattice_(lattice),
      law_(law),
      precision_(precision),
      min_mass_(min_mass),
      max_compression_(max_compression) {
  // Own only the rows that hold this group's bonds, so a thin layer costs only its rows.
  int first = lattice.ny, last = -1;
  for (int d = 0; d < kDirections; ++d)
    for (int j = 0; j < lattice.ny; ++j)
      for (int i = 0; i < lattice.nx; ++i)
        if (members[d][lattice.index(i, j)]) {
          first = std::min(first, j);
          last = std::max(last, j);
        }
  if (last < 0) first = last = 0;
  else ++last;
  row_begin_ = first;
  row_end_ = last;
  base_ = lattice.index(0, row_begin_);
  const std::size_t n = static_cast<std::size_t>(row_end_ - row_begin_) * static_cast<std::size_t>(lattice.nx);
  for (int d = 0; d < kDirections; ++d) {
    alive_[d].assign(members[d].begin() + static_cast<std::ptrdiff_t>(base_),
                     members[d].begin() + static_cast<std::ptrdiff_t>(base_ + n));
    status_[d] = alive_[d];
    bond_count_ += static_cast<std::size_t>(std::count(alive_[d].begin(), alive_[d].end(), 1));
  }
  row_breaks_.assign(static_cast<std::size_t>(row_end_ - row_begin_), 0);
  row_compressed_.assign(row_breaks_.size(), 0);
  const double r0 = law_.rest_length();
  for (int d = 0; d < kDirections; ++d) {
    const auto p = lattice.partner(static_cast<BondDirection>(d), 0, 0);
    rest_vector_[d] = {lattice.x(p[0], p[1]) - lattice.x(0, 0), lattice.y(p[1]) - lattice.y(0)};
    const double e2 = rest_vector_[d][0] * rest_vector_[d][0] + rest_vector_[d][1] * rest_vector_[d][1];
    rest_mismatch_[d] = static_cast<float>(e2 - r0 * r0);
  }
  allocate_history();
  if (!scatter) return;
  // Each bond's break length from its own failure strain; a slot without a bond keeps the law's.
  const double strain = law_.failure_strain(), rb = law_.break_length();
  for (int d = 0; d < kDirections; ++d) {
    break2_[d].assign(alive_[d].size(), rb * rb);
    for (std::size_t l = 0; l < alive_[d].size(); ++l) {
      if (!alive_[d][l]) continue;
      const double r = r0 * (1.0 + strain * scatter_factor(*scatter, d, base_ + l));
      break2_[d][l] = r * r;
    }
    if (precision_ == Precision::Single) break2_single_[d].assign(break2_[d].begin(), break2_[d].end());
  }
}

void AxialBonds::allocate_history() {
  law_.visit([&](const auto& law) {
    if constexpr (std::decay_t<decltype(law)>::has_history) {
      // docs/model.md 3.7: only a law with a history has these arrays, in the loop's precision.
      for (int d = 0; d < kDirections; ++d) {
        if (precision_ == Precision::Single)
          history_single_[d].assign(alive_[d].size(), static_cast<float>(law.initial_history()));
        else
          history_[d].assign(alive_[d].size(), law.initial_history());
      }
      row_dissipated_.assign(row_breaks_.size(), 0.0);
      row_dissipating_.assign(row_breaks_.size(), 0.0);
    }
  });
}

double AxialBonds::break_length(int d, std::size_t k) const {
  if (break2_[d].empty() || k < base_ || k - base_ >= break2_[d].size()) return law_.break_length();
  return std::sqrt(break2_[d][k - base_]);
}

bool AxialBonds::intact(int d, std::size_t k) const {
  if (k < base_ || k - base_ >= alive_[d].size()) return false;
  return status_[d][k - base_] == 1;
}

std::size_t AxialBonds::intact_count() const {
  std::size_t c = 0;
  for (int d = 0; d < kDirections; ++d) c += static_cast<std::size_t>(std::count(status_[d].begin(), status_[d].end(), 1));
  return c;
}

template <class Failure, class Kernel, class Rows>
void AxialBonds::sweep_row(const Failure& failure, const Kernel& kernel, const State& s, int j, Rows&& rows) {
  using T = std::remove_pointer_t<decltype(rows(0, j).first)>;
  const double r0 = law_.rest_length();
  const double guard = r0 * (1.0 - max_compression_);
  RowFrame<T> frame;
  frame.r0 = static_cast<T>(r0);
  frame.guard2 = static_cast<T>(guard * guard);
  frame.floor2 = static_cast<T>(detail::is_single<T> ? 1e-4 * r0 * r0 : 1e-20 * r0 * r0);
  int broke = 0;
  int compressed = 0;
  int grew = 0;
  for (int d = 0; d < kDirections; ++d) {
    const auto dir = static_cast<BondDirection>(d);
    const auto [first, last] = lattice_.valid_columns(dir, j);
    if (last <= first) continue;
    const std::size_t k = lattice_.index(first, j);
    frame.off = lattice_.partner_offset(dir, j);
    frame.n = last - first;
    if constexpr (detail::is_single<T>) {
      std::tie(frame.ex, frame.ey) = std::pair(rest_vector_[d][0], rest_vector_[d][1]);
      frame.mismatch = rest_mismatch_[d];
    }
    const auto [bx, by] = rows(d, j);
    T* history = nullptr;
    if constexpr (Kernel::has_history) history = history_rows<T>()[static_cast<std::size_t>(d)].data() + local(k);
    bond_row_split(kernel, failure.row(d, local(k)), frame, s.x.data() + k, s.y.data() + k,
                   alive_[d].data() + local(k), bx + first, by + first, history, broke, compressed, grew);
  }
  row_breaks_[static_cast<std::size_t>(j - row_begin_)] = broke;
  row_compressed_[static_cast<std::size_t>(j - row_begin_)] = compressed;
  if constexpr (Kernel::has_history) book_dissipation(j, grew);
}

template <class T>
std::array<std::vector<T>, kDirections>& AxialBonds::history_rows() {
  if constexpr (detail::is_single<T>) return history_single_;
  else return history_;
}

void AxialBonds::book_dissipation(int j, int grew) {
  // docs/model.md 3.7: a bond's dissipated energy is a function of its history, so a row whose
  // histories grew is summed again, in slot order, whatever the thread that swept it.
  const auto r = static_cast<std::size_t>(j - row_begin_);
  row_dissipating_[r] = 0.0;
  if (grew == 0) return;
  const double now = dissipated_in_row(j);
  row_dissipating_[r] = now - row_dissipated_[r];
  row_dissipated_[r] = now;
}

double AxialBonds::dissipated_in_row(int j) const {
  double total = 0;
  law_.visit([&](const auto& law) {
    if constexpr (std::decay_t<decltype(law)>::has_history)
      for_each_bond_of_row(j, [&](int d, std::size_t, std::size_t, std::size_t l) {
        total += law.dissipated(history_of(d, l));
      });
  });
  return total;
}

double AxialBonds::history_of(int d, std::size_t l) const {
  if (!history_single_[d].empty()) return history_single_[d][l];
  if (!history_[d].empty()) return history_[d][l];
  return 0.0;
}

double AxialBonds::history(int d, std::size_t k) const {
  if (k < base_ || k - base_ >= alive_[d].size()) return 0.0;
  return history_of(d, k - base_);
}

double AxialBonds::bond_energy(int d, std::size_t l, double r) const {
  return law_.visit([&](const auto& law) { return law.energy_evaluator()(r, history_of(d, l)); });
}

template <class F>
void AxialBonds::with_kernel(F&& f) {
  // The kernel, the failure test and the precision are chosen once per evaluation.
  law_.visit([&](const auto& law) {
    auto in = [&](auto& force_rows) {
      using T = typename std::remove_reference_t<decltype(force_rows.all_x[0])>::value_type;
      with_failure<T>(law, [&](const auto& failure) {
        law.template with_kernel<T>([&](const auto& kernel) { f(failure, kernel, force_rows); });
      });
    };
    if (precision_ == Precision::Single) in(rows_single_);
    else in(rows_double_);
  });
}

template <class T, class Law, class F>
void AxialBonds::with_failure(const Law& law, F&& f) const {
  const double rt = law.break_length(), rc = law.compression_break_length();
  auto test = [&](auto own, auto compression) {
    BondFailure<T, decltype(own)::value, decltype(compression)::value> failure;
    failure.tension2 = static_cast<T>(rt * rt);
    failure.compression2 = static_cast<T>(rc * rc);
    if constexpr (decltype(own)::value)
      for (int d = 0; d < kDirections; ++d) {
        if constexpr (detail::is_single<T>) failure.own_tension2[d] = break2_single_[d].data();
        else failure.own_tension2[d] = break2_[d].data();
      }
    f(failure);
  };
  auto with_compression = [&](auto own) {
    if constexpr (Law::can_fail_in_compression) {
      if (rc > 0) return test(own, std::true_type{});
    }
    test(own, std::false_type{});
  };
  if (scattered()) with_compression(std::true_type{});
  else with_compression(std::false_type{});
}

namespace {

// One of the six bond-force rows a particle row's total is made of: column c of the target row
// reads row[c - shift] for c in [first, last); sign -1 for a bond the particle owns (its
// force on the partner, subtracted), +1 for a bond it is the partner of.
template <class T>
struct Contribution {
  const T* x = nullptr;
  const T* y = nullptr;
  int shift = 0, first = 0, last = 0;
};

// The six bond-force rows of one force component that a row's total is made of, from the
// interior's first column: the bonds the particles own (E, NE, NW, subtracted) and those they
// are the partners of (added).
template <class T>
struct SixRows {
  const T *owned0, *owned1, *owned2, *partnered0, *partnered1, *partnered2;
};

// The state of a row's particles from its first interior column, and where their next state goes.
struct RowState {
  const double *x, *y, *vx, *vy, *inv_mass_x, *inv_mass_y;
  double *x_next, *y_next, *vx_next, *vy_next;
};

// The interior of a row, where every contribution is in range: fx = (((((0 - o0) - o1) - o2) +
// i0) + i1) + i2, the order gather_row adds them in (onto fx with Accumulate); with Advancing,
// also the row's kick and drift (KickDrift, as every stepping path). No iteration reads what
// another writes (the next state goes to other arrays, the force rows are apart from fx), which
// simd asserts: GCC would otherwise need more run-time alias checks than it makes. The streams
// are copied into locals, so that no store can be taken to move them.
template <bool Advancing, bool Accumulate, class T>
std::int64_t gather_advance_loop(int n, const SixRows<T>& fx_rows, const SixRows<T>& fy_rows, double* gx, double* gy,
                                 const RowState& row, const KickDrift& leapfrog) {
  const SixRows<T> fxr = fx_rows, fyr = fy_rows;
  const RowState r = row;
  const KickDrift step = leapfrog;
  std::int64_t runaway = 0;
#pragma omp simd reduction(+ : runaway)
  for (int i = 0; i < n; ++i) {
    double u = Accumulate ? gx[i] : 0.0, w = Accumulate ? gy[i] : 0.0;
    u -= fxr.owned0[i]; u -= fxr.owned1[i]; u -= fxr.owned2[i];
    u += fxr.partnered0[i]; u += fxr.partnered1[i]; u += fxr.partnered2[i];
    w -= fyr.owned0[i]; w -= fyr.owned1[i]; w -= fyr.owned2[i];
    w += fyr.partnered0[i]; w += fyr.partnered1[i]; w += fyr.partnered2[i];
    gx[i] = u;
    gy[i] = w;
    if constexpr (Advancing)
      runaway += step(r.x[i], r.y[i], r.vx[i], r.vy[i], u, w, r.inv_mass_x[i], r.inv_mass_y[i], r.x_next[i],
                      r.y_next[i], r.vx_next[i], r.vy_next[i]);
  }
  return runaway;
}

template <class T>
void gather_advance_interior(const std::array<Contribution<T>, 6>& c, int c0, int c1, double* fx, double* fy,
                             const State& s, std::size_t k0, Advance* a, bool accumulate) {
  const std::size_t k = k0 + static_cast<std::size_t>(c0);
  const int n = c1 - c0;
  auto at = [&](std::size_t m, bool y) { return (y ? c[m].y : c[m].x) + (c0 - c[m].shift); };
  const SixRows<T> fx_rows{at(0, false), at(1, false), at(2, false), at(3, false), at(4, false), at(5, false)};
  const SixRows<T> fy_rows{at(0, true), at(1, true), at(2, true), at(3, true), at(4, true), at(5, true)};
  RowState row{};
  if (a)
    row = {s.x.data() + k, s.y.data() + k, s.vx.data() + k, s.vy.data() + k,
           s.inv_mass_x.data() + k, s.inv_mass_y.data() + k,
           a->x_next + k, a->y_next + k, a->vx_next + k, a->vy_next + k};
  auto run = [&](auto advancing, auto onto) {
    const std::int64_t runaway = gather_advance_loop<decltype(advancing)::value, decltype(onto)::value, T>(
        n, fx_rows, fy_rows, fx + k, fy + k, row, a ? a->leapfrog : KickDrift{});
    if constexpr (decltype(advancing)::value) a->runaway += runaway;
  };
  using yes = std::true_type;
  using no = std::false_type;
  if (a) {
    if (accumulate) run(yes{}, yes{});
    else run(yes{}, no{});
  } else {
    if (accumulate) run(no{}, yes{});
    else run(no{}, no{});
  }
}

}  // namespace

template <class T>
void AxialBonds::ensure_zero_rows(ForceRows<T>& force_rows) const {
  const auto nx = static_cast<std::size_t>(lattice_.nx);
  if (force_rows.plus_zero.size() == nx) return;
  force_rows.plus_zero.assign(nx, T(0));
  force_rows.minus_zero.assign(nx, -T(0));
}

// Each particle's force is summed in one fixed order (outgoing bonds of E, NE, NW, then
// incoming E, NE, NW), whatever the thread count or the path; a float bond force is widened
// to double before it is added.
template <class T, class Rows>
void AxialBonds::gather_row(int t, State& s, Advance* advance, bool accumulate, const ForceRows<T>& force_rows,
                            Rows&& rows) const {
  const int nx = lattice_.nx;
  const bool owner = t >= row_begin_ && t < row_end_;
  const bool below_owner = t - 1 >= row_begin_ && t - 1 < row_end_;
  // The six contributions and the columns each reaches; a missing one reads a zero row.
  std::array<Contribution<T>, 6> c;
  for (int d = 0; d < kDirections; ++d) {
    const auto dir = static_cast<BondDirection>(d);
    Contribution<T>& out = c[static_cast<std::size_t>(d)];
    const auto [first, last] = lattice_.valid_columns(dir, t);
    if (owner && last > first) {
      const auto [bx, by] = rows(d, t);
      out = {bx, by, 0, first, last};
    } else {
      out = {force_rows.plus_zero.data(), force_rows.plus_zero.data(), 0, 0, nx};
    }
    Contribution<T>& in = c[static_cast<std::size_t>(3 + d)];
    const int src = dir == BondDirection::East ? t : t - 1;
    const auto [sfirst, slast] = lattice_.valid_columns(dir, src);
    if ((dir == BondDirection::East ? owner : below_owner) && slast > sfirst) {
      const auto [bx, by] = rows(d, src);
      const int shift = static_cast<int>(lattice_.partner_offset(dir, src) - static_cast<std::ptrdiff_t>(nx) * (t - src));
      in = {bx, by, shift, sfirst + shift, slast + shift};
    } else {
      in = {force_rows.minus_zero.data(), force_rows.minus_zero.data(), 0, 0, nx};
    }
  }
  int c0 = 0, c1 = nx;
  for (const Contribution<T>& k : c) {
    c0 = std::max(c0, k.first);
    c1 = std::min(c1, k.last);
  }
  const std::size_t k0 = lattice_.index(0, t);
  double* fx = s.fx.data();
  double* fy = s.fy.data();
  // The columns some contribution does not reach (a row's ends), one by one.
  auto edge_column = [&](int col) {
    const std::size_t k = k0 + static_cast<std::size_t>(col);
    double u = accumulate ? fx[k] : 0.0, w = accumulate ? fy[k] : 0.0;
    for (std::size_t m = 0; m < c.size(); ++m) {
      const Contribution<T>& from = c[m];
      if (col < from.first || col >= from.last) continue;
      if (m < 3) {
        u -= from.x[col - from.shift];
        w -= from.y[col - from.shift];
      } else {
        u += from.x[col - from.shift];
        w += from.y[col - from.shift];
      }
    }
    fx[k] = u;
    fy[k] = w;
    if (advance)
      advance->runaway += advance->leapfrog(s.x[k], s.y[k], s.vx[k], s.vy[k], u, w, s.inv_mass_x[k], s.inv_mass_y[k],
                                            advance->x_next[k], advance->y_next[k], advance->vx_next[k],
                                            advance->vy_next[k]);
  };
  if (c1 <= c0) {
    for (int col = 0; col < nx; ++col) edge_column(col);
    return;
  }
  for (int col = 0; col < c0; ++col) edge_column(col);
  gather_advance_interior(c, c0, c1, fx, fy, s, k0, advance, accumulate);
  for (int col = c1; col < nx; ++col) edge_column(col);
}

template <class T>
auto AxialBonds::every_row(ForceRows<T>& force_rows) {
  // The bond forces of every row at once, so that rows can be swept and gathered by any thread.
  if (force_rows.all_x[0].empty())
    for (int d = 0; d < kDirections; ++d) {
      force_rows.all_x[d].assign(alive_[d].size(), T(0));
      force_rows.all_y[d].assign(alive_[d].size(), T(0));
    }
  return [this, &force_rows](int d, int j) {
    const std::size_t l = local(lattice_.index(0, j));
    return std::pair<T*, T*>{force_rows.all_x[d].data() + l, force_rows.all_y[d].data() + l};
  };
}

void AxialBonds::add_forces(ForceContext& ctx) {
  State& s = ctx.state;
  const int rows = row_end_ - row_begin_;
  with_kernel([&](const auto& failure, const auto& kernel, auto& force_rows) {
    auto full = every_row(force_rows);
    ensure_zero_rows(force_rows);
#pragma omp parallel if (parallel_worthwhile(lattice_.size()))
    {
#pragma omp for schedule(static)
      for (int r = 0; r < rows; ++r) sweep_row(failure, kernel, s, row_begin_ + r, full);
      const int target_end = std::min(row_end_ + 1, lattice_.ny);
#pragma omp for schedule(static)
      // Onto what the effects before this one added (another material's bonds).
      for (int t = row_begin_; t < target_end; ++t) gather_row(t, s, nullptr, true, force_rows, full);
    }
  });
  finish_evaluation(ctx);
}

template <class T>
void AxialBonds::ensure_ring_rows(ForceRows<T>& force_rows) const {
  const auto nx = static_cast<std::size_t>(lattice_.nx);
  for (auto* ring : {&force_rows.ring_x, &force_rows.ring_y})
    for (auto& row : *ring)
      for (auto& d : row)
        if (d.size() != nx) d.assign(nx, T(0));
}

template <class T>
auto AxialBonds::ring_rows(ForceRows<T>& force_rows) {
  return [&force_rows](int d, int j) {
    const std::size_t r = static_cast<std::size_t>(j & 1);
    return std::pair<T*, T*>{force_rows.ring_x[r][static_cast<std::size_t>(d)].data(),
                             force_rows.ring_y[r][static_cast<std::size_t>(d)].data()};
  };
}

void AxialBonds::begin_pass(bool every_row_kept) {
  every_row_pass_ = every_row_kept;
  // The kernel, the failure test and the precision are chosen once per pass, as per evaluation.
  with_kernel([&](const auto& failure, const auto& kernel, auto& force_rows) {
    ensure_zero_rows(force_rows);
    auto pass = [this, failure, kernel](auto rows) {
      sweep_pass_ = [this, failure, kernel, rows](const State& s, int t) { sweep_row(failure, kernel, s, t, rows); };
    };
    if (every_row_kept) {
      pass(every_row(force_rows));
    } else {
      ensure_ring_rows(force_rows);
      pass(ring_rows(force_rows));
    }
  });
}

void AxialBonds::gather(int t, State& s, Advance* advance, bool accumulate) {
  auto in = [&](auto& force_rows) {
    if (every_row_pass_) gather_row(t, s, advance, accumulate, force_rows, every_row(force_rows));
    else gather_row(t, s, advance, accumulate, force_rows, ring_rows(force_rows));
  };
  if (precision_ == Precision::Single) in(rows_single_);
  else in(rows_double_);
}

void AxialBonds::finish_evaluation(ForceContext& ctx) {
  bool any_break = false;
  over_compressed_ = false;
  for (std::size_t r = 0; r < row_breaks_.size(); ++r) {
    any_break = any_break || row_breaks_[r] > 0;
    over_compressed_ = over_compressed_ || row_compressed_[r] > 0;
  }
  if (any_break) record_breaks(ctx.state, ctx.breaks, ctx.state.time);
  for (double e : row_dissipating_) ctx.dissipated += e;
}

template <class Visit>
void AxialBonds::for_each_bond_of_row(int j, Visit&& visit) const {
  for (int d = 0; d < kDirections; ++d) {
    const auto dir = static_cast<BondDirection>(d);
    const auto [first, last] = lattice_.valid_columns(dir, j);
    const std::ptrdiff_t off = lattice_.partner_offset(dir, j);
    for (int i = first; i < last; ++i) {
      const std::size_t k = lattice_.index(i, j);
      visit(d, k, static_cast<std::size_t>(static_cast<std::ptrdiff_t>(k) + off), local(k));
    }
  }
}

template <class Visit>
void AxialBonds::for_each_intact(const State& s, Visit&& visit) const {
  for (int j = row_begin_; j < row_end_; ++j)
    for_each_bond_of_row(j, [&](int d, std::size_t k, std::size_t kp, std::size_t l) {
      if (status_[d][l] != 1) return;
      visit(d, l, std::sqrt((s.x[kp] - s.x[k]) * (s.x[kp] - s.x[k]) + (s.y[kp] - s.y[k]) * (s.y[kp] - s.y[k])));
    });
}

double AxialBonds::min_length_ratio(const State& s) const {
  double shortest = std::numeric_limits<double>::infinity();
  for_each_intact(s, [&](int, std::size_t, double r) { shortest = std::min(shortest, r); });
  return std::isfinite(shortest) ? shortest / law_.rest_length() : 1.0;
}

void AxialBonds::record_breaks(const State& s, std::vector<BreakEvent>& out, double time) {
  for (std::size_t r = 0; r < row_breaks_.size(); ++r) {
    if (row_breaks_[r] == 0) continue;
    for_each_bond_of_row(row_begin_ + static_cast<int>(r), [&](int d, std::size_t k, std::size_t kp, std::size_t l) {
      if (status_[d][l] != 1 || alive_[d][l] != 0) return;
      status_[d][l] = 2;
      const double length = std::sqrt((s.x[kp] - s.x[k]) * (s.x[kp] - s.x[k]) + (s.y[kp] - s.y[k]) * (s.y[kp] - s.y[k]));
      out.push_back({lattice_.pack({static_cast<BondDirection>(d), k}), time, bond_energy(d, l, length), 0.0,
                     length < law_.rest_length()});
    });
  }
}

double AxialBonds::potential_energy(const State& s) const {
  // One pass for the energy and the shortest bond: both are read at every sample.
  double total = 0;
  double shortest = std::numeric_limits<double>::infinity();
  law_.visit([&](const auto& law) {
    const auto energy = law.energy_evaluator();
    for_each_intact(s, [&](int d, std::size_t l, double r) {
      total += energy(r, history_of(d, l));
      shortest = std::min(shortest, r);
    });
  });
  sampled_min_ratio_ = std::isfinite(shortest) ? shortest / law_.rest_length() : 1.0;
  return total;
}

double AxialBonds::max_frequency_squared() const {
  // docs/model.md 2: the highest mode of a triangular lattice of central springs k is 6k/m.
  const double k = law_.max_stiffness(law_.rest_length() * (1.0 - max_compression_));
  return 6.0 * k / min_mass_;
}

void AxialBonds::transfer(Transfer& t) {
  for (int d = 0; d < kDirections; ++d) {
    t("alive_" + std::to_string(d), alive_[d]);
    t("status_" + std::to_string(d), status_[d]);
  }
  for (int d = 0; d < kDirections; ++d) {
    // A float history is stored as doubles, which hold every float exactly.
    if (!history_single_[d].empty()) {
      std::vector<double> h(history_single_[d].begin(), history_single_[d].end());
      t("history_" + std::to_string(d), h);
      if (t.restoring()) history_single_[d].assign(h.begin(), h.end());
    } else if (!history_[d].empty()) {
      t("history_" + std::to_string(d), history_[d]);
    }
  }
  t("max_compression", max_compression_);
  t("over_compressed", over_compressed_);
  t("sampled_min_ratio", sampled_min_ratio_);
  if (!t.restoring()) return;
  // The rows' dissipated energies are functions of the histories, summed as the loop sums them.
  for (std::size_t r = 0; r < row_dissipated_.size(); ++r) row_dissipated_[r] = dissipated_in_row(row_begin_ + static_cast<int>(r));
}

void AxialBonds::append_intact_bonds(std::vector<std::uint32_t>& ends) const {
  // Direction by direction, row by row: the order the frames have always drawn them in.
  for (int d = 0; d < kDirections; ++d) {
    const auto dir = static_cast<BondDirection>(d);
    for (int j = row_begin_; j < row_end_; ++j) {
      const auto [first, last] = lattice_.valid_columns(dir, j);
      const std::ptrdiff_t off = lattice_.partner_offset(dir, j);
      for (int i = first; i < last; ++i) {
        const std::size_t k = lattice_.index(i, j);
        if (status_[d][local(k)] != 1) continue;
        ends.push_back(static_cast<std::uint32_t>(k));
        ends.push_back(static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(k) + off));
      }
    }
  }
}

std::string AxialBonds::describe_particle(const State& s, std::size_t k) const {
  static const char* const kNames[kDirections] = {"E", "NE", "NW"};
  const int nx = lattice_.nx;
  const auto [i, j] = lattice_.column_row(k);
  std::ostringstream out;
  // The bonds k owns and those its neighbours own towards it.
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      const int oi = i + di, oj = j + dj;
      if (oi < 0 || oj < 0 || oi >= nx || oj >= lattice_.ny) continue;
      const std::size_t owner = lattice_.index(oi, oj);
      for (int d = 0; d < kDirections; ++d) {
        const auto p = lattice_.partner(static_cast<BondDirection>(d), oi, oj);
        const bool mine = owner == k;
        if (!mine && !(p[0] == i && p[1] == j)) continue;
        if (p[0] < 0 || p[1] < 0 || p[0] >= nx || p[1] >= lattice_.ny) continue;
        if (owner < base_ || owner - base_ >= status_[d].size() || status_[d][owner - base_] == 0) continue;
        const std::size_t other = mine ? lattice_.index(p[0], p[1]) : owner;
        const double r = std::hypot(s.x[other] - s.x[k], s.y[other] - s.y[k]);
        if (out.tellp() > 0) out << ", ";
        out << kNames[d] << (mine ? " to " : " from ") << other << ": ";
        if (status_[d][owner - base_] == 2)
          out << "broken";
        else
          out << "r/r0 = " << r / law_.rest_length();
      }
    }
  return out.str();
}

}  // namespace hlpm
