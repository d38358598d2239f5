#include <catch2/catch.hpp>
#include <cmath>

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

}  // namespace

TEST_CASE("beam: virtual test: the affine closed form gives central springs E = 2/sqrt(3) S0/r0 and nu = 1/3",
          "[beam][virtual]") {
  const Affine a = affine_lattice(1.0, 0.0, 1.0);
  CHECK(a.E == Approx(2 / std::sqrt(3.0)).epsilon(1e-12));
  CHECK(a.nu == Approx(1.0 / 3.0).epsilon(1e-12));
  // Eq. 17's S_phi with S0 = E r0 / (sqrt(3) (1 - nu)) is the lattice-exact calibration: it
  // must return E and nu themselves.
  const double E = 3.0e10, nu = 0.2, r0 = 0.05;
  const double S_phi = std::sqrt(3.0) * (1 - 3 * nu) * E * r0 * r0 / (18 * (1 - nu * nu));
  const Affine exact = affine_lattice(E * r0 / (std::sqrt(3.0) * (1 - nu)), S_phi, r0);
  CHECK(exact.E == Approx(E).epsilon(1e-12));
  CHECK(exact.nu == Approx(nu).epsilon(1e-12));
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
