#include <catch2/catch.hpp>
#include <cmath>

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

TEST_CASE("beam: virtual test: the paper calibration reports what the lattice gives", "[beam][virtual]") {
  const VirtualTestResult r = virtual_tension_test(nu020(), "beam", std::nullopt);
  INFO("E " << r.E_measured / 1e10 << " GPa, nu " << r.nu_measured << ", strength " << r.strength_measured / 1e7
            << " MPa");
  CHECK(r.calibration == "paper");
  CHECK(r.E_nominal == 3.0e10);
  CHECK(r.nu_nominal == 0.2);
  CHECK(std::isfinite(r.E_measured));
  CHECK(std::isfinite(r.nu_measured));
  CHECK(std::isfinite(r.strength_measured));
  CHECK(r.E_measured > 0);
  CHECK(r.strength_measured > 0);
}
