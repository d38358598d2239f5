#include "core/angular_springs.hpp"

#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hlpm {

double angular_spring_stiffness(double youngs_modulus_dyn_cm2, double poisson_ratio, double r0) {
  const double nu = poisson_ratio;
  return std::sqrt(3.0) * (1.0 - 3.0 * nu) * youngs_modulus_dyn_cm2 * r0 * r0 / (18.0 * (1.0 - nu * nu));
}

namespace {

constexpr double kPi = std::numbers::pi;
// cos and sin of the rest angle phi0 = 60 deg.
constexpr double kCos0 = 0.5;
constexpr double kSin0 = 0.86602540378443864676;

// atan2(y, x), within a few units in the last place, with selects instead of branches and no
// library call, so that the loops over a row of triangles vectorise on any instruction set.
// Cephes' atan: |z| <= 0.66 by a rational function, the rest by atan(t) = pi/4 + atan((t - 1)/(t + 1))
// and the octant's symmetries; kPio2Lo is the part of pi/2 a double cannot hold.
inline double atan2_branchless(double y, double x) {
  constexpr double kPio2Lo = 6.123233995736765886130e-17;
  const double ax = std::abs(x), ay = std::abs(y);
  const bool swap = ay > ax;  // |y/x| > 1: pi/2 - atan(x/y)
  const double lo = swap ? ax : ay, hi = swap ? ay : ax;
  const bool mid = lo > 0.66 * hi;  // lo/hi in (0.66, 1]
  const double num = mid ? lo - hi : lo;
  const double den = mid ? lo + hi : hi;
  const double z = num / (den > 0 ? den : 1.0);  // atan2(0, 0) = 0
  const double z2 = z * z;
  const double p = (((-8.750608600031904122785e-1 * z2 - 1.615753718733365076637e1) * z2 - 7.500855792314704667340e1) * z2 -
                    1.228866684490136173410e2) * z2 - 6.485021904942025371773e1;
  const double q = ((((z2 + 2.485846490142306297962e1) * z2 + 1.650270098316988542046e2) * z2 + 4.328810604912902668951e2) * z2 +
                    4.853903996359136964868e2) * z2 + 1.945506571482613964425e2;
  double r = z + z * (z2 * p / q);
  r = mid ? 0.25 * kPi + (r + 0.5 * kPio2Lo) : r;
  r = swap ? (0.5 * kPi - r) + kPio2Lo : r;
  r = x < 0 ? (kPi - r) + 2 * kPio2Lo : r;
  return std::copysign(r, y);
}

// The spring at corner c of a counter-clockwise triangle (c, a, b): phi is the signed angle from
// a - c to b - c, so an inverted triangle is resisted instead of read as another 60 degrees.
// dphi/da = (u_y, -u_x)/|u|^2 and dphi/db = (-w_y, w_x)/|w|^2; the centre takes minus their sum.
// phi - phi0 comes straight from the cross and dot products rotated by -phi0 (the sine and cosine
// of the deviation, times |u||w|), on the branch phi in (-pi, pi]: phi - phi0 in (-4pi/3, 2pi/3].
struct Corner {
  double fax, fay, fbx, fby, energy;
};

inline Corner corner(double cx, double cy, double ax, double ay, double bx, double by, double K, double alive) {
  const double ux = ax - cx, uy = ay - cy, wx = bx - cx, wy = by - cy;
  const double cross = ux * wy - uy * wx, dot = ux * wx + uy * wy;
  const double deviation = atan2_branchless(cross * kCos0 - dot * kSin0, dot * kCos0 + cross * kSin0);
  const double dphi = deviation > 2.0 * kPi / 3.0 ? deviation - 2.0 * kPi : deviation;
  const double coeff = -K * dphi * alive;
  const double iu = coeff / (ux * ux + uy * uy);
  const double iw = coeff / (wx * wx + wy * wy);
  return {iu * uy, -iu * ux, -iw * wy, iw * wx, 0.5 * K * dphi * dphi * alive};
}

struct TriangleForces {
  double f0x, f0y, f1x, f1y, f2x, f2y, energy;
};

inline TriangleForces triangle(double x0, double y0, double x1, double y1, double x2, double y2, double K, double a0,
                               double a1, double a2) {
  const Corner c0 = corner(x0, y0, x1, y1, x2, y2, K, a0);
  const Corner c1 = corner(x1, y1, x2, y2, x0, y0, K, a1);
  const Corner c2 = corner(x2, y2, x0, y0, x1, y1, K, a2);
  TriangleForces t;
  // Each corner's force is the sum of its three roles (centre, first arm, second arm), in a
  // fixed order.
  t.f0x = -(c0.fax + c0.fbx) + c1.fbx + c2.fax;
  t.f0y = -(c0.fay + c0.fby) + c1.fby + c2.fay;
  t.f1x = c0.fax - (c1.fax + c1.fbx) + c2.fbx;
  t.f1y = c0.fay - (c1.fay + c1.fby) + c2.fby;
  t.f2x = c0.fbx + c1.fax - (c2.fax + c2.fbx);
  t.f2y = c0.fby + c1.fay - (c2.fay + c2.fby);
  t.energy = c0.energy + c1.energy + c2.energy;
  return t;
}

inline TriangleForces triangle(const double* x, const double* y, std::size_t k0, std::size_t k1, std::size_t k2,
                               double K, double a0, double a1, double a2) {
  return triangle(x[k0], y[k0], x[k1], y[k1], x[k2], y[k2], K, a0, a1, a2);
}

// The forces of a row of n triangles of one kind: corner 0 at p[i], corners 1 and 2 at fixed
// offsets o1, o2 from it; the row's slots start at k0. Streams only, so the loop vectorises.
[[gnu::noinline]] void triangle_row(const double* x, const double* y, std::ptrdiff_t o1, std::ptrdiff_t o2, std::size_t n, double K,
                  const std::array<std::vector<double>, 3>& alive, std::array<std::vector<double>, 3>& fx,
                  std::array<std::vector<double>, 3>& fy, std::size_t k0) {
  const double* __restrict p0x = x;
  const double* __restrict p0y = y;
  const double* __restrict p1x = x + o1;
  const double* __restrict p1y = y + o1;
  const double* __restrict p2x = x + o2;
  const double* __restrict p2y = y + o2;
  const double* __restrict a0 = alive[0].data() + k0;
  const double* __restrict a1 = alive[1].data() + k0;
  const double* __restrict a2 = alive[2].data() + k0;
  double* __restrict g0x = fx[0].data() + k0;
  double* __restrict g0y = fy[0].data() + k0;
  double* __restrict g1x = fx[1].data() + k0;
  double* __restrict g1y = fy[1].data() + k0;
  double* __restrict g2x = fx[2].data() + k0;
  double* __restrict g2y = fy[2].data() + k0;
  // The vectoriser cannot prove seventeen streams apart by itself.
#pragma omp simd
  for (std::size_t i = 0; i < n; ++i) {
    const TriangleForces f = triangle(p0x[i], p0y[i], p1x[i], p1y[i], p2x[i], p2y[i], K, a0[i], a1[i], a2[i]);
    g0x[i] = f.f0x;
    g0y[i] = f.f0y;
    g1x[i] = f.f1x;
    g1y[i] = f.f1y;
    g2x[i] = f.f2x;
    g2y[i] = f.f2y;
  }
}

// Columns of row j that own a triangle of kind t (all three corners inside the grid).
std::array<int, 2> triangle_columns(const TriangularLattice& lat, int t, int j) {
  if (j < 0 || j >= lat.ny - 1) return {0, 0};
  if (t == 0) return {0, lat.nx - 1};
  return (j & 1) ? std::array<int, 2>{0, lat.nx - 1} : std::array<int, 2>{1, lat.nx};
}

// The two bonds (direction, owner) that meet at corner c of triangle (t, k) in row j.
std::array<std::array<std::size_t, 2>, 2> corner_bonds(const TriangularLattice& lat, int t, std::size_t k, int j,
                                                       int c) {
  constexpr std::size_t E = 0, NE = 1, NW = 2;
  if (t == 0) {
    const std::array<std::size_t, 2> e{E, k}, ne{NE, k}, nw{NW, k + 1};
    if (c == 0) return {e, ne};
    if (c == 1) return {nw, e};
    return {ne, nw};
  }
  const std::size_t k_nw = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(k) + lat.partner_offset(BondDirection::NorthWest, j));
  const std::array<std::size_t, 2> ne{NE, k}, nw{NW, k}, e{E, k_nw};
  if (c == 0) return {ne, nw};
  if (c == 1) return {e, ne};
  return {nw, e};
}

}  // namespace

AngularSprings::AngularSprings(std::string name, const Body& body, int material, double stiffness, double min_mass,
                               double max_compression)
    : name_(std::move(name)),
      lattice_(body.lattice),
      stiffness_(stiffness),
      min_mass_(min_mass),
      max_compression_(max_compression) {
  const TriangularLattice& lat = lattice_;
  const std::size_t n = lat.size();
  for (auto& kind : alive_)
    for (auto& a : kind) a.assign(n, 0.0);
  int first = lat.ny, last = -1;
  for (int t = 0; t < 2; ++t)
    for (int j = 0; j < lat.ny; ++j) {
      const auto [c0, c1] = triangle_columns(lat, t, j);
      for (int i = c0; i < c1; ++i) {
        const std::size_t k = lat.index(i, j);
        const auto v = corners(t, k);
        if (body.material[v[0]] != material || body.material[v[1]] != material || body.material[v[2]] != material)
          continue;
        for (int c = 0; c < 3; ++c) {
          const auto b = corner_bonds(lat, t, k, j, c);
          if (!body.bond[b[0][0]][b[0][1]] || !body.bond[b[1][0]][b[1][1]]) continue;
          alive_[static_cast<std::size_t>(t)][static_cast<std::size_t>(c)][k] = 1.0;
          ++spring_count_;
          first = std::min(first, j);
          last = std::max(last, j);
        }
      }
    }
  row_begin_ = last < 0 ? 0 : first;
  row_end_ = last < 0 ? 0 : last + 1;
  for (int t = 0; t < 2; ++t)
    for (int c = 0; c < 3; ++c) {
      fx_[static_cast<std::size_t>(t)][static_cast<std::size_t>(c)].assign(n, 0.0);
      fy_[static_cast<std::size_t>(t)][static_cast<std::size_t>(c)].assign(n, 0.0);
    }
}

std::array<std::size_t, 3> AngularSprings::corners(int t, std::size_t k) const {
  const int j = static_cast<int>(k / static_cast<std::size_t>(lattice_.nx));
  const auto at = [&](BondDirection d) {
    return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(k) + lattice_.partner_offset(d, j));
  };
  if (t == 0) return {k, at(BondDirection::East), at(BondDirection::NorthEast)};
  return {k, at(BondDirection::NorthEast), at(BondDirection::NorthWest)};
}

std::size_t AngularSprings::intact_count() const {
  std::size_t c = 0;
  for (const auto& kind : alive_)
    for (const auto& a : kind) c += static_cast<std::size_t>(std::count(a.begin(), a.end(), 1.0));
  return c;
}

void AngularSprings::kill_springs_of(std::uint32_t slot, const State& s) {
  const TriangularLattice& lat = lattice_;
  const BondSlot b = lat.unpack(slot);
  const int d = b.direction_index();
  const std::size_t k = b.owner;
  const int i = static_cast<int>(k % static_cast<std::size_t>(lat.nx));
  const int j = static_cast<int>(k / static_cast<std::size_t>(lat.nx));
  // The (triangle kind, owner, corner, corner) pairs whose springs use bond (d, k); see corner_bonds.
  struct Hit {
    int t;
    std::ptrdiff_t owner;
    int c0, c1;
  };
  Hit hits[2];
  int count = 0;
  const auto K = static_cast<std::ptrdiff_t>(k);
  if (d == 0) {
    hits[count++] = {0, K, 0, 1};
    if (j >= 1) hits[count++] = {1, K - lat.partner_offset(BondDirection::NorthWest, j - 1), 1, 2};
  } else if (d == 1) {
    hits[count++] = {0, K, 0, 2};
    hits[count++] = {1, K, 0, 1};
  } else {
    hits[count++] = {1, K, 0, 2};
    if (i >= 1) hits[count++] = {0, K - 1, 1, 2};
  }
  for (int h = 0; h < count; ++h) {
    const auto owner = static_cast<std::size_t>(hits[h].owner);
    const auto v = corners(hits[h].t, owner);
    for (int c : {hits[h].c0, hits[h].c1}) {
      double& alive = alive_[static_cast<std::size_t>(hits[h].t)][static_cast<std::size_t>(c)][owner];
      if (alive == 0.0) continue;
      const std::size_t p0 = v[static_cast<std::size_t>(c)], p1 = v[static_cast<std::size_t>((c + 1) % 3)],
                        p2 = v[static_cast<std::size_t>((c + 2) % 3)];
      released_last_ += corner(s.x[p0], s.y[p0], s.x[p1], s.y[p1], s.x[p2], s.y[p2], stiffness_ * lat.spacing, 1.0).energy;
      alive = 0.0;
    }
  }
}

void AngularSprings::add_forces(ForceContext& ctx) {
  State& s = ctx.state;
  released_last_ = 0;
  for (const BreakEvent& b : ctx.breaks) kill_springs_of(b.slot, s);
  const TriangularLattice& lat = lattice_;
  const double K = stiffness_ * lat.spacing;
  const double* x = s.x.data();
  const double* y = s.y.data();

#pragma omp parallel if (parallel_worthwhile(lat.size()))
  {
#pragma omp for schedule(static)
    for (int j = row_begin_; j < row_end_; ++j) {
      for (int t = 0; t < 2; ++t) {
        const auto [first, last] = triangle_columns(lat, t, j);
        const std::ptrdiff_t o1 = t == 0 ? 1 : lat.partner_offset(BondDirection::NorthEast, j);
        const std::ptrdiff_t o2 = lat.partner_offset(t == 0 ? BondDirection::NorthEast : BondDirection::NorthWest, j);
        const auto tt = static_cast<std::size_t>(t);
        if (last <= first) continue;
        const std::size_t k0 = lat.index(first, j);
        triangle_row(x + k0, y + k0, o1, o2, static_cast<std::size_t>(last - first), K, alive_[tt], fx_[tt], fy_[tt], k0);
      }
    }

    // Gather: each particle sums its six triangle corners in one fixed order (up as corner
    // 0, 1, 2, then down as corner 0, 1, 2), whatever the thread count.
    double* fx = s.fx.data();
    double* fy = s.fy.data();
    const int target_end = std::min(row_end_ + 1, lat.ny);
#pragma omp for schedule(static)
    for (int j = row_begin_; j < target_end; ++j) {
      const bool owner_row = j < row_end_;
      const bool below = j - 1 >= row_begin_;
      const std::ptrdiff_t ne_below = below ? lat.partner_offset(BondDirection::NorthEast, j - 1) : 0;
      const std::ptrdiff_t nw_below = below ? lat.partner_offset(BondDirection::NorthWest, j - 1) : 0;
      for (int i = 0; i < lat.nx; ++i) {
        const std::size_t k = lat.index(i, j);
        const auto K_ = static_cast<std::ptrdiff_t>(k);
        double gx = 0, gy = 0;
        if (owner_row) {
          gx += fx_[0][0][k];
          gy += fy_[0][0][k];
          if (i >= 1) {
            gx += fx_[0][1][k - 1];
            gy += fy_[0][1][k - 1];
          }
        }
        // The owners in the row below whose NorthEast (NorthWest) partner is this particle; at
        // the row ends the offset arithmetic would wrap to another row's triangle.
        const int odd_below = (j - 1) & 1;
        const bool ne_owner = below && i - odd_below >= 0;
        const bool nw_owner = below && i + 1 - odd_below <= lat.nx - 1;
        const auto m_ne = static_cast<std::size_t>(K_ - ne_below);
        const auto m_nw = static_cast<std::size_t>(K_ - nw_below);
        if (ne_owner) {
          gx += fx_[0][2][m_ne];
          gy += fy_[0][2][m_ne];
        }
        if (owner_row) {
          gx += fx_[1][0][k];
          gy += fy_[1][0][k];
        }
        if (ne_owner) {
          gx += fx_[1][1][m_ne];
          gy += fy_[1][1][m_ne];
        }
        if (nw_owner) {
          gx += fx_[1][2][m_nw];
          gy += fy_[1][2][m_nw];
        }
        fx[k] += gx;
        fy[k] += gy;
      }
    }
  }
}

double AngularSprings::potential_energy(const State& s) const {
  const TriangularLattice& lat = lattice_;
  const double K = stiffness_ * lat.spacing;
  double total = 0;
  for (int j = row_begin_; j < row_end_; ++j)
    for (int t = 0; t < 2; ++t) {
      const auto [first, last] = triangle_columns(lat, t, j);
      const auto tt = static_cast<std::size_t>(t);
      for (int i = first; i < last; ++i) {
        const std::size_t k = lat.index(i, j);
        const auto v = corners(t, k);
        total += triangle(s.x.data(), s.y.data(), v[0], v[1], v[2], K, alive_[tt][0][k], alive_[tt][1][k],
                          alive_[tt][2][k])
                     .energy;
      }
    }
  return total;
}

double AngularSprings::max_frequency_squared() const {
  if (spring_count_ == 0) return 0.0;
  // At rest a triangle's three springs have Hessian K sum(g g^T) with |g_c|^2 = 3/r0^2 and, since
  // the three angles always sum to pi, g_0 + g_1 + g_2 = 0: the Gram matrix is (3/r0^2)(1, -1/2)
  // with largest eigenvalue 4.5/r0^2. A particle lies in six triangles, and the largest eigenvalue
  // of a sum of element matrices is at most (elements per particle) x (largest element's), so
  // omega^2 <= 27 K/(r0^2 m) = 27 S_phi/(r0 m). Compression to (1 - c) r0 scales |g|^2 by
  // 1/(1 - c)^2; the curvature term K (phi - phi0) grad^2 phi, zero at rest, is allowed 50%.
  const double r0 = lattice_.spacing;
  const double shrink = 1.0 - max_compression_;
  return 1.5 * 27.0 * stiffness_ / (r0 * min_mass_ * shrink * shrink);
}

void AngularSprings::transfer(Transfer& t) {
  for (std::size_t tri = 0; tri < 2; ++tri)
    for (std::size_t c = 0; c < 3; ++c) t("alive_" + std::to_string(tri) + std::to_string(c), alive_[tri][c]);
  t("max_compression", max_compression_);
  t("spring_count", spring_count_);
}

}  // namespace hlpm
