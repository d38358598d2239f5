#include <catch2/catch.hpp>
#include <cmath>

#include "core/calibration.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"
#include "scene/virtual_test.hpp"

using namespace hlpm;

namespace {
const Scene& nu020() {
  static const Scene s = load_scene(HLPM_SOURCE_DIR "/experiments/beam_bare_nu020.toml");
  return s;
}
}  // namespace

TEST_CASE("beam: virtual test: lattice-exact at nu = 0.2 measures E and nu within 2% of the targets", "[beam][virtual]") {
  const VirtualTestResult r = virtual_tension_test(nu020(), "beam", std::string("lattice-exact"));
  INFO("E " << r.E_measured / 1e10 << " GPa, nu " << r.nu_measured << ", strength " << r.strength_measured / 1e7
            << " MPa");
  CHECK(r.calibration == "lattice-exact");
  CHECK(r.E_measured == Approx(3.0e10).epsilon(0.02));
  CHECK(r.nu_measured == Approx(0.2).epsilon(0.02));
  // The bonds keep the failure strain sigma_TS/E, so the lattice fails near sigma_TS.
  CHECK(r.strength_measured == Approx(6.0e8).epsilon(0.1));
}

namespace {

// The affine response of an infinite triangular lattice, derived here rather than taken from
// core/calibration, for bonds of stiffness S0 at rest and corner springs of energy
// 1/2 S_phi r0 dphi^2 (docs/model.md 3.3), spacing r0, thickness r0:
// - bonds: a particle owns 3 bonds and an area sqrt(3)/2 r0^2; a bond along n strains by
//   n.eps.n, so W = 1/2 S0 r0^2 sum_3 (n.eps.n)^2 / (sqrt(3)/2 r0^2), whose sum over the
//   directions 0, 60, 120 deg gives the 2D Lame constants lambda = mu = sqrt(3)/4 S0;
// - corners: a dilation turns no bond; a pure shear eps_xx = -eps_yy = e turns the bond at
//   angle t by -e sin 2t, so the corner between t and t + 60 deg opens by
//   -sqrt(3) e cos(2t + 60 deg). A particle owns 6 corners, t = 0, 60, ..., 300 deg, whose
//   cos^2 sum to 3: W = 9/2 S_phi r0 e^2 / (sqrt(3)/2 r0^2) = 2 mu_phi e^2, so the springs add
//   mu_phi = 3 sqrt(3)/2 S_phi / r0 to the shear modulus and nothing to the bulk modulus;
// - kappa = lambda + mu, E = 4 kappa mu / (kappa + mu) / r0, nu = (kappa - mu) / (kappa + mu).
struct Affine {
  double E, nu;
};
Affine affine_lattice(double S0, double S_phi, double r0) {
  const double kappa = std::sqrt(3.0) / 2.0 * S0;
  const double mu = std::sqrt(3.0) / 4.0 * S0 + 1.5 * std::sqrt(3.0) * S_phi / r0;
  return {4 * kappa * mu / (kappa + mu) / r0, (kappa - mu) / (kappa + mu)};
}

// The springs hlpm builds for a scene's material: S0, the bond law's slope at rest measured by
// a central difference of its force, and the material's angular stiffness.
struct Springs {
  double S0, S_phi, r0;
};
Springs built_springs(Scene scene, Calibration calibration) {
  REQUIRE(scene.materials.size() == 1);
  scene.materials.front().calibration = calibration;
  const BodyDefinition def = body_definition(scene);
  const double r0 = def.spacing, h = 1e-6 * r0;
  const BondLaw& law = def.materials.front().law;
  return {-(law.force(r0 + h) - law.force(r0 - h)) / (2 * h), def.materials.front().angular_stiffness, r0};
}

}  // namespace

TEST_CASE("beam: virtual test: the lattice-exact springs hlpm builds have E and nu in the affine closed form",
          "[beam][virtual]") {
  // The nominal E and nu of the scene, and of the same beam at nu = 1/3 (no angular springs).
  for (const double nu : {0.2, 1.0 / 3.0}) {
    INFO("nu = " << nu);
    Scene scene = nu020();
    scene.materials.front().poisson_ratio = nu;
    const Springs exact = built_springs(scene, Calibration::LatticeExact);
    const Affine a = affine_lattice(exact.S0, exact.S_phi, exact.r0);
    CHECK(a.E == Approx(3.0e10).epsilon(1e-8));
    CHECK(a.nu == Approx(nu).epsilon(1e-8));
    // The paper's S0 = E r0: central springs alone are 2/sqrt(3) stiffer than E, at nu = 1/3.
    const Springs paper = built_springs(scene, Calibration::Paper);
    CHECK(paper.S0 == Approx(3.0e10 * paper.r0).epsilon(1e-8));
    if (nu == 1.0 / 3.0) {
      CHECK(paper.S_phi == 0);
      const Affine central = affine_lattice(paper.S0, paper.S_phi, paper.r0);
      CHECK(central.E == Approx(2 / std::sqrt(3.0) * 3.0e10).epsilon(1e-8));
      CHECK(central.nu == Approx(1.0 / 3.0).epsilon(1e-8));
    }
    // The lattice theory the virtual test reports (E_lattice_theory) is this closed form.
    for (const Springs& s : {exact, paper}) {
      const LatticeElasticity t = lattice_elasticity(s.S0, s.S_phi, s.r0);
      const Affine c = affine_lattice(s.S0, s.S_phi, s.r0);
      CHECK(t.youngs_modulus == Approx(c.E).epsilon(1e-12));
      CHECK(t.poisson_ratio == Approx(c.nu).epsilon(1e-12));
    }
  }
}

TEST_CASE("beam: virtual test: the paper calibration measures the lattice's closed-form E and nu within 2%",
          "[beam][virtual]") {
  const VirtualTestResult r = virtual_tension_test(nu020(), "beam", std::nullopt);
  CHECK(r.calibration == "paper");
  CHECK(r.E_nominal == 3.0e10);
  CHECK(r.nu_nominal == 0.2);
  // The springs the scene's lattice really has: the bond law's slope at rest, measured by a
  // central difference of its force, and Eq. 17's S_phi of the nominal E and nu.
  const BodyDefinition def = body_definition(nu020());
  REQUIRE(def.materials.size() == 1);
  const double r0 = def.spacing, h = 1e-6 * r0;
  const BondLaw& law = def.materials.front().law;
  const double S0 = -(law.force(r0 + h) - law.force(r0 - h)) / (2 * h);
  const double E = r.E_nominal, nu = r.nu_nominal;
  const double S_phi = std::sqrt(3.0) * (1 - 3 * nu) * E * r0 * r0 / (18 * (1 - nu * nu));
  const Affine a = affine_lattice(S0, S_phi, r0);
  INFO("measured E " << r.E_measured / 1e10 << " GPa, nu " << r.nu_measured << "; closed form E " << a.E / 1e10
                     << " GPa, nu " << a.nu << "; strength " << r.strength_measured / 1e7 << " MPa");
  // The paper's S0 = E r0 makes the lattice stiffer than E: 1.326 E and nu = 0.234 at nu = 0.2.
  CHECK(a.E / E == Approx(1.326).epsilon(1e-3));
  CHECK(a.nu == Approx(0.234).epsilon(2e-3));
  CHECK(r.E_measured == Approx(a.E).epsilon(0.02));
  CHECK(r.nu_measured == Approx(a.nu).epsilon(0.02));
  CHECK(std::isfinite(r.strength_measured));
  CHECK(r.strength_measured > 0);
}
