#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/angular_springs.hpp"
#include "core/body.hpp"
#include "core/calibration.hpp"

using namespace hlpm;

namespace {

constexpr double r0 = 0.05;

Body patch(int columns, int rows) {
  BodyDefinition def;
  def.spacing = r0;
  Material m;
  m.name = std::string(1, 'm');  // GCC 12's -Wrestrict misreads operator=(const char*) here
  m.density = 1.2;
  def.materials.push_back(m);
  def.regions.push_back({0.0, r0 * (columns - 0.5), 0.0, r0 * std::sqrt(3.0) / 2.0 * (rows - 1), 0, false});
  return build_body(def);
}

State reference_state(const Body& b) {
  State s;
  s.resize(b.lattice.size());
  for (int j = 0; j < b.lattice.ny; ++j)
    for (int i = 0; i < b.lattice.nx; ++i) {
      const std::size_t k = b.lattice.index(i, j);
      s.x[k] = b.lattice.x(i, j);
      s.y[k] = b.lattice.y(j);
      s.mass[k] = particle_mass(1.2, r0);
    }
  return s;
}

void perturb(State& s, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (std::size_t k = 0; k < s.size(); ++k) {
    s.x[k] += u(rng);
    s.y[k] += u(rng);
  }
}

void forces(AngularSprings& a, State& s) {
  std::fill(s.fx.begin(), s.fx.end(), 0.0);
  std::fill(s.fy.begin(), s.fy.end(), 0.0);
  std::vector<BreakEvent> none;
  ForceContext ctx{s, none, 0.0};
  a.add_forces(ctx);
}

const double S_phi = angular_spring_stiffness(3.0e10, 0.2, r0);

}  // namespace

TEST_CASE("beam: angular springs: six per interior particle, none across a missing bond", "[beam][angular]") {
  const Body b = patch(7, 6);
  AngularSprings a("a", b, 0, S_phi, particle_mass(1.2, r0), 0.1);
  // A strip between two rows of 7 particles holds 7 + 7 - 2 = 12 triangles; 5 strips, 3 springs each.
  CHECK(a.spring_count() == 5u * 12u * 3u);
  CHECK(angular_spring_stiffness(3.0e10, 1.0 / 3.0, r0) == Approx(0.0).margin(1e-20));
}

TEST_CASE("beam: angular springs: forces are the exact gradient of the energy", "[beam][angular]") {
  const Body b = patch(6, 5);
  AngularSprings a("a", b, 0, S_phi, particle_mass(1.2, r0), 0.1);
  State s = reference_state(b);
  perturb(s, 0.08 * r0, 7);
  forces(a, s);
  double fmax = 0;
  for (std::size_t k = 0; k < s.size(); ++k) fmax = std::max({fmax, std::abs(s.fx[k]), std::abs(s.fy[k])});
  REQUIRE(fmax > 0);
  const double h = 1e-7 * r0;
  for (std::size_t k = 0; k < s.size(); ++k)
    for (int c = 0; c < 2; ++c) {
      auto& coord = c == 0 ? s.x : s.y;
      const double keep = coord[k];
      coord[k] = keep + h;
      const double up = a.potential_energy(s);
      coord[k] = keep - h;
      const double down = a.potential_energy(s);
      coord[k] = keep;
      const double numeric = -(up - down) / (2 * h);
      const double analytic = c == 0 ? s.fx[k] : s.fy[k];
      INFO("particle " << k << " component " << c);
      CHECK(analytic == Approx(numeric).margin(1e-6 * fmax));
    }
}

namespace {

// The springs' energy and forces written directly from phi = atan2(cross, dot), phi0 = 60 deg, for a
// patch whose every triangle holds its three springs.
double atan2_energy(const AngularSprings& a, const Body& b, const State& s, std::vector<double>& fx,
                    std::vector<double>& fy, std::size_t& springs) {
  const TriangularLattice& lat = b.lattice;
  const double K = a.stiffness() * r0;
  fx.assign(s.size(), 0.0);
  fy.assign(s.size(), 0.0);
  springs = 0;
  double total = 0;
  for (int j = 0; j + 1 < lat.ny; ++j)
    for (int i = 0; i < lat.nx; ++i)
      for (int t = 0; t < 2; ++t) {
        const auto inside = [&](std::array<int, 2> p) { return p[0] >= 0 && p[0] < lat.nx && p[1] < lat.ny; };
        const bool complete = t == 0 ? inside(lat.partner(BondDirection::East, i, j)) && inside(lat.partner(BondDirection::NorthEast, i, j))
                                     : inside(lat.partner(BondDirection::NorthEast, i, j)) && inside(lat.partner(BondDirection::NorthWest, i, j));
        if (!complete) continue;
        const auto v = a.corners(t, lat.index(i, j));
        for (int c = 0; c < 3; ++c) {
          const std::size_t p0 = v[static_cast<std::size_t>(c)], p1 = v[static_cast<std::size_t>((c + 1) % 3)],
                            p2 = v[static_cast<std::size_t>((c + 2) % 3)];
          const double ux = s.x[p1] - s.x[p0], uy = s.y[p1] - s.y[p0], wx = s.x[p2] - s.x[p0], wy = s.y[p2] - s.y[p0];
          const double dphi = std::atan2(ux * wy - uy * wx, ux * wx + uy * wy) - std::acos(-1.0) / 3.0;
          total += 0.5 * K * dphi * dphi;
          const double iu = -K * dphi / (ux * ux + uy * uy), iw = -K * dphi / (wx * wx + wy * wy);
          fx[p1] += iu * uy;
          fy[p1] -= iu * ux;
          fx[p2] -= iw * wy;
          fy[p2] += iw * wx;
          fx[p0] -= iu * uy - iw * wy;
          fy[p0] -= -iu * ux + iw * wx;
          ++springs;
        }
      }
  return total;
}

}  // namespace

TEST_CASE("beam: angular springs: energy and forces are those of phi = atan2(cross, dot), to rounding", "[beam][angular]") {
  const Body b = patch(9, 8);
  AngularSprings a("a", b, 0, S_phi, particle_mass(1.2, r0), 0.1);
  // Small strains as in a run, and a scramble that turns triangles inside out and opens angles
  // past 180 degrees: every octant of the angle.
  for (const double amplitude : {0.01 * r0, 0.1 * r0, 0.6 * r0}) {
    State s = reference_state(b);
    perturb(s, amplitude, 5);
    forces(a, s);
    std::vector<double> fx, fy;
    std::size_t springs = 0;
    const double expected = atan2_energy(a, b, s, fx, fy, springs);
    REQUIRE(springs == a.spring_count());
    INFO("amplitude " << amplitude / r0 << " r0");
    CHECK(a.potential_energy(s) == Approx(expected).epsilon(1e-11));
    double fmax = 0, worst = 0;
    for (std::size_t k = 0; k < s.size(); ++k) fmax = std::max({fmax, std::abs(fx[k]), std::abs(fy[k])});
    for (std::size_t k = 0; k < s.size(); ++k) worst = std::max({worst, std::abs(s.fx[k] - fx[k]), std::abs(s.fy[k] - fy[k])});
    REQUIRE(fmax > 0);
    CHECK(worst <= 1e-11 * fmax);
  }
}

TEST_CASE("beam: angular springs: forces sum to zero, no net torque, none under a rigid rotation", "[beam][angular]") {
  const Body b = patch(6, 5);
  AngularSprings a("a", b, 0, S_phi, particle_mass(1.2, r0), 0.1);
  State s = reference_state(b);
  perturb(s, 0.1 * r0, 11);
  forces(a, s);
  double sx = 0, sy = 0, torque = 0, fmax = 0, arm = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    sx += s.fx[k];
    sy += s.fy[k];
    torque += s.x[k] * s.fy[k] - s.y[k] * s.fx[k];
    fmax = std::max({fmax, std::abs(s.fx[k]), std::abs(s.fy[k])});
    arm = std::max(arm, std::hypot(s.x[k], s.y[k]));
  }
  CHECK(std::abs(sx) < 1e-12 * fmax * static_cast<double>(s.size()));
  CHECK(std::abs(sy) < 1e-12 * fmax * static_cast<double>(s.size()));
  CHECK(std::abs(torque) < 1e-12 * fmax * arm * static_cast<double>(s.size()));

  // The reference lattice turned rigidly by 0.7 rad: every angle is still 60 degrees.
  State r = reference_state(b);
  const double c = std::cos(0.7), sn = std::sin(0.7);
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double x = r.x[k], y = r.y[k];
    r.x[k] = c * x - sn * y + 1.0;
    r.y[k] = sn * x + c * y - 2.0;
  }
  forces(a, r);
  for (std::size_t k = 0; k < r.size(); ++k) {
    CHECK(std::abs(r.fx[k]) < 1e-9 * fmax);
    CHECK(std::abs(r.fy[k]) < 1e-9 * fmax);
  }
  CHECK(a.potential_energy(r) < 1e-18 * a.potential_energy(s) + 1e-300);
  // The deformed state turned rigidly keeps its energy.
  State t = s;
  for (std::size_t k = 0; k < t.size(); ++k) {
    t.x[k] = c * s.x[k] - sn * s.y[k];
    t.y[k] = sn * s.x[k] + c * s.y[k];
  }
  CHECK(a.potential_energy(t) == Approx(a.potential_energy(s)).epsilon(1e-10));
}

TEST_CASE("beam: angular springs: a spring dies with either of its bonds", "[beam][angular]") {
  const Body b = patch(7, 6);
  State s = reference_state(b);
  perturb(s, 0.05 * r0, 3);
  const std::size_t n = b.lattice.size();
  const std::size_t k = b.lattice.index(3, 2);
  // An interior bond lies in two triangles and carries two springs in each.
  for (int d = 0; d < kDirections; ++d) {
    AngularSprings a("a", b, 0, S_phi, particle_mass(1.2, r0), 0.1);
    const std::size_t before = a.intact_count();
    std::vector<BreakEvent> events{{static_cast<std::uint32_t>(static_cast<std::size_t>(d) * n + k), 0.0, 0.0}};
    const double energy_before = a.potential_energy(s);
    ForceContext ctx{s, events, 0.0};
    a.add_forces(ctx);
    CHECK(a.intact_count() == before - 4u);
    // The energy the dead springs held leaves as "dissipated", so the balance closes.
    CHECK(a.potential_energy(s) + a.dissipated_last_step() == Approx(energy_before).epsilon(1e-12));
    // A second bond of the same particle: when the two are adjacent (E-NE, NE-NW, 60 degrees
    // apart) the spring between them is already gone; NW and E are 120 degrees apart.
    const int d2 = (d + 1) % kDirections;
    events = {{static_cast<std::uint32_t>(static_cast<std::size_t>(d2) * n + k), 0.0, 0.0}};
    a.add_forces(ctx);
    CHECK(a.intact_count() == before - (d2 == 0 ? 8u : 7u));
  }
}

TEST_CASE("beam: angular springs: the stable-step bound covers the patch's fastest mode", "[beam][angular]") {
  const Body b = patch(9, 8);
  const double m = particle_mass(1.2, r0);
  AngularSprings a("a", b, 0, S_phi, m, 0.0);
  State s = reference_state(b);
  const auto n = static_cast<Eigen::Index>(2 * s.size());
  Eigen::MatrixXd H(n, n);
  const double h = 1e-6 * r0;
  for (Eigen::Index col = 0; col < n; ++col) {
    auto& coord = col % 2 == 0 ? s.x : s.y;
    const auto k = static_cast<std::size_t>(col / 2);
    const double keep = coord[k];
    coord[k] = keep + h;
    forces(a, s);
    Eigen::VectorXd up(n);
    for (std::size_t q = 0; q < s.size(); ++q) {
      up(static_cast<Eigen::Index>(2 * q)) = s.fx[q];
      up(static_cast<Eigen::Index>(2 * q + 1)) = s.fy[q];
    }
    coord[k] = keep - h;
    forces(a, s);
    for (std::size_t q = 0; q < s.size(); ++q) {
      H(static_cast<Eigen::Index>(2 * q), col) = -(up(static_cast<Eigen::Index>(2 * q)) - s.fx[q]) / (2 * h * m);
      H(static_cast<Eigen::Index>(2 * q + 1), col) = -(up(static_cast<Eigen::Index>(2 * q + 1)) - s.fy[q]) / (2 * h * m);
    }
    coord[k] = keep;
  }
  const Eigen::MatrixXd sym = 0.5 * (H + H.transpose());
  const double lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sym).eigenvalues().maxCoeff();
  const double bound = a.max_frequency_squared();
  INFO("fastest omega^2 " << lambda << ", bound " << bound << ", S_phi/(r0 m) " << S_phi / (r0 * m));
  CHECK(lambda <= bound);
  CHECK(lambda >= bound / 4);  // a bound, not a guess off by orders of magnitude
}

TEST_CASE("beam: lattice theory: central springs give E t = 2 S0/sqrt(3) and nu = 1/3", "[beam][angular]") {
  const LatticeElasticity c = lattice_elasticity(3e10 * r0, 0.0, r0);
  CHECK(c.youngs_modulus == Approx(2.0 / std::sqrt(3.0) * 3e10));
  CHECK(c.poisson_ratio == Approx(1.0 / 3.0));
  const double E = 3e10, nu = 0.2;
  const LatticeElasticity e =
      lattice_elasticity(lattice_exact_bond_modulus(E, nu) * r0, angular_spring_stiffness(E, nu, r0), r0);
  CHECK(e.youngs_modulus == Approx(E));
  CHECK(e.poisson_ratio == Approx(nu));
}
