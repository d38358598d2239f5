// The lattice's wave speeds (core/wave_speeds) against the lattice itself: the long-wave limit
// of its exact dispersion relation, built from the force code's own force constants.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/angular_springs.hpp"
#include "core/axial_bonds.hpp"
#include "core/wave_speeds.hpp"
#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {

constexpr double kR0 = 0.2;
// k r0 of the long waves measured below.
constexpr double kWaveNumberR0 = 0.01;

// The brittle plate's material: LJ (7,14), E = 150.706 GPa, 2 g/cm^3.
Material brittle() { return lj_material(7, 14, 1.50706e12, 2.0, kR0); }

// Phase speeds of the two long waves along the direction at `angle` (rad), from the dynamical
// matrix D(k) = (1/m) sum_l Phi_cl (cos(k.(R_l - R_c)) - 1) of a particle c in the middle of
// a patch, where Phi_cl = -dF_c/du_l is found by central differences of the effects' forces
// (sum_l Phi_cl = 0, which the "- 1" uses to keep the sum free of cancellation).
std::array<double, 2> long_wave_speeds(const Material& m, double angle) {
  const Body body = grid_body(m, kR0, 15, 15);
  const TriangularLattice& lat = body.lattice;
  const double mass = particle_mass(m.density, kR0);
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(std::make_unique<AxialBonds>("bonds", lat, m.law, body.bond, mass, 0.5));
  if (m.angular_stiffness > 0)
    effects.push_back(std::make_unique<AngularSprings>("angular", body, 0, m.angular_stiffness, mass, 0.5));
  State s;
  s.resize(lat.size());
  for (int j = 0; j < lat.ny; ++j)
    for (int i = 0; i < lat.nx; ++i) {
      s.x[lat.index(i, j)] = lat.x(i, j);
      s.y[lat.index(i, j)] = lat.y(j);
    }
  const std::size_t c = lat.index(7, 7);
  const auto forces = [&] {
    std::fill(s.fx.begin(), s.fx.end(), 0.0);
    std::fill(s.fy.begin(), s.fy.end(), 0.0);
    std::vector<BreakEvent> none;
    ForceContext ctx{s, none, 0.0};
    for (auto& e : effects) e->add_forces(ctx);
    return std::pair(s.fx, s.fy);
  };
  const double h = 1e-5 * kR0;
  const double k = kWaveNumberR0 / kR0;
  const double kx = k * std::cos(angle), ky = k * std::sin(angle);
  Eigen::Matrix2d D = Eigen::Matrix2d::Zero();
  for (int a = 0; a < 2; ++a) {
    double& u = a == 0 ? s.x[c] : s.y[c];
    const double u0 = u;
    u = u0 + h;
    const auto plus = forces();
    u = u0 - h;
    const auto minus = forces();
    u = u0;
    // Phi_lc (force on l per displacement of c) equals Phi_cl transposed; the sum over l at
    // R_l - R_c and the lattice's inversion symmetry make D real and symmetric.
    for (std::size_t l = 0; l < lat.size(); ++l) {
      const double phase = std::cos(kx * (s.x[l] - s.x[c]) + ky * (s.y[l] - s.y[c])) - 1.0;
      D(a, 0) -= (plus.first[l] - minus.first[l]) / (2 * h) * phase / mass;
      D(a, 1) -= (plus.second[l] - minus.second[l]) / (2 * h) * phase / mass;
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (D + D.transpose()));
  return {std::sqrt(eig.eigenvalues()[1]) / k, std::sqrt(eig.eigenvalues()[0]) / k};
}

}  // namespace

TEST_CASE("Rayleigh speed: the classical value for lambda = mu and the root of the unsquared equation",
          "[waves]") {
  // lambda = mu: c_S/c_L = 1/sqrt(3), c_R = c_S sqrt(2 - 2/sqrt(3)) (the cubic's exact root).
  CHECK(rayleigh_speed_ratio(1.0 / std::sqrt(3.0)) == Approx(std::sqrt(2.0 - 2.0 / std::sqrt(3.0))).epsilon(1e-12));
  CHECK(rayleigh_speed_ratio(1.0 / std::sqrt(3.0)) == Approx(0.91940).epsilon(1e-5));
  for (double ratio : {0.3, 0.5, 1.0 / std::sqrt(3.0), 0.65, 0.7}) {
    INFO("c_S/c_L = " << ratio);
    const double x = std::pow(rayleigh_speed_ratio(ratio), 2), g = ratio * ratio;
    CHECK(x > 0.5);
    CHECK(x < 1.0);
    CHECK((2 - x) * (2 - x) == Approx(4 * std::sqrt(1 - x) * std::sqrt(1 - g * x)).epsilon(1e-10));
  }
}

TEST_CASE("central springs: c_L = r0 sqrt(9 S0 / 8m), c_S = c_L / sqrt(3)", "[waves]") {
  const double S0 = 3.0e11, m = 0.0138;
  const LatticeWaveSpeeds c = lattice_wave_speeds(S0, 0.0, m, kR0);
  CHECK(c.longitudinal == Approx(kR0 * std::sqrt(9.0 * S0 / (8.0 * m))).epsilon(1e-14));
  CHECK(c.shear == Approx(c.longitudinal / std::sqrt(3.0)).epsilon(1e-14));
  CHECK(c.rayleigh == Approx(0.919402 * c.shear).epsilon(1e-6));
}

TEST_CASE("wave speeds agree with the lattice's dispersion at long wavelength", "[waves]") {
  Material central = brittle();
  Material angular = brittle();
  angular.angular_stiffness = angular_spring_stiffness(1.50706e12, 0.2, kR0);
  REQUIRE(angular.angular_stiffness > 0);
  for (const Material* m : {&central, &angular}) {
    const LatticeWaveSpeeds c =
        lattice_wave_speeds(m->law.stiffness_at_rest(), m->angular_stiffness, particle_mass(m->density, kR0), kR0);
    for (double degrees : {0.0, 17.0, 30.0, 90.0}) {
      INFO("S_phi = " << m->angular_stiffness << ", direction " << degrees << " deg");
      const auto [longitudinal, shear] = long_wave_speeds(*m, degrees * std::numbers::pi / 180.0);
      // The lattice's dispersion lowers the speeds, and never raises them: every coupled pair
      // is one spacing apart, and 1 - cos(k.d) falls short of (k.d)^2 / 2 by at most
      // (k r0)^2 / 12 of it, so a speed falls short by at most (k r0)^2 / 24 = 4.2e-6 at
      // k r0 = 0.01 (1.0e-6 to 3.8e-6 measured). The central differences round at about 1e-10
      // (the 30 and 90 degree directions, equal by symmetry, agree to 2e-10).
      const double dispersion = kWaveNumberR0 * kWaveNumberR0 / 24;
      for (const auto& [measured, theory] : {std::pair{longitudinal, c.longitudinal}, std::pair{shear, c.shear}}) {
        INFO("measured / long-wave speed - 1: " << measured / theory - 1);
        CHECK(measured <= theory * (1 + 1e-9));
        CHECK(measured >= theory * (1 - dispersion));
      }
    }
  }
  // In the scene's terms (S0 = E r0, m = rho sqrt(3)/2 r0^3): c_L^2 = 9/(4 sqrt(3)) E/rho.
  const LatticeWaveSpeeds plate = *body_wave_speeds(grid_body(central, kR0, 5, 5));
  CHECK(plate.longitudinal == Approx(std::sqrt(9.0 / (4.0 * std::sqrt(3.0)) * 1.50706e12 / 2.0)).epsilon(1e-12));
}

TEST_CASE("a body of several materials has no single wave speed", "[waves]") {
  BodyDefinition def;
  def.spacing = kR0;
  def.materials = {brittle(), lj_material(3, 5, 1.5457e11, 2.0, kR0)};
  def.regions = {{0.0, 2.0, 0.0, 1.0, 0, false}, {1.0, 2.0, 0.0, 1.0, 1, false}};
  CHECK_FALSE(body_wave_speeds(build_body(def)).has_value());
}
