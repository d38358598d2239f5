// A linear elastic-brittle material given its fracture energy (docs/model.md 3.2): its failure
// strain, its scaling with r0, and what a crack through its lattice dissipates.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "core/calibration.hpp"
#include "core/linear_brittle_law.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_loader.hpp"
#include "scene/virtual_test.hpp"

using namespace hlpm;

namespace {

// Soda-lime glass given by G (the branching benchmark's material), at spacing r0 cm.
Scene glass(double r0, const std::string& strength = "fracture_energy_J_m2 = 3.8") {
  return parse_scene(R"(name = "glass"
[lattice]
spacing_cm = )" + std::to_string(r0) + R"(
[[material]]
name = "glass"
law = "linear_brittle"
youngs_modulus_GPa = 72.0
density_g_cm3 = 2.44
)" + strength + R"(
[[region]]
material = "glass"
x_cm = [0.0, 2.0]
y_cm = [0.0, 1.0]
[time]
end_ms = 0.01
)",
                     "glass.toml");
}

}  // namespace

TEST_CASE("fracture energy: a linear bond breaks at sqrt(G / (E r0)), holding G r0^2 / 2", "[fracture_energy]") {
  for (const double r0 : {0.1, 0.05, 0.025}) {
    INFO("r0 = " << r0);
    const Material m = material_from_spec(glass(r0).materials.front(), r0);
    const auto& law = m.law.get<LinearBrittleLaw>();
    const double E = 72e10, G = 3.8e3;  // CGS
    CHECK(law.rt / law.r0 - 1.0 == Approx(std::sqrt(G / (E * r0))).epsilon(1e-12));
    CHECK(law.potential(law.rt) == Approx(G * r0 * r0 / 2).epsilon(1e-12));
    CHECK(lattice_fracture_energy(law.potential(law.rt), r0) == Approx(G).epsilon(1e-12));
  }
}

TEST_CASE("fracture energy: exactly one of strength and G, and a G past a failure strain of 1 is refused with its range",
          "[fracture_energy]") {
  auto message = [](double r0, const std::string& keys) {
    try {
      glass(r0, keys);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  CHECK_THAT(message(0.1, "fracture_energy_J_m2 = 3.8\ntensile_strength_MPa = 50"),
             Catch::Contains("exactly one of tensile_strength_MPa and fracture_energy_J_m2") &&
                 Catch::Contains("lattice.spacing_cm"));
  CHECK_THAT(message(0.1, ""), Catch::Contains("exactly one of"));
  // eps = sqrt(G / (E r0)) >= 1 for G >= E r0 = 7.2e10 erg/cm^2 = 7.2e7 J/m^2 at r0 = 0.1 cm.
  CHECK_THAT(message(0.1, "fracture_energy_J_m2 = 8e7"), Catch::Contains("fracture_energy_J_m2"));
  CHECK(message(0.1, "fracture_energy_J_m2 = 7e7") == "(accepted)");
}

TEST_CASE("fracture energy: a pre-cracked strip pulled apart: its bonds break holding W, and the energy per area "
          "does not depend on r0",
          "[fracture_energy][virtual]") {
  // Two spacings: the failure strain differs by sqrt(2), the energy per area must not. The
  // first bond breaks under slowly growing load and holds W = G r0^2 / 2; the crack then runs
  // between the fixed grips, and its bonds break past their failure length (docs/validation.md:
  // 1.125 G per area at both spacings, the most a bond held 1.38 W).
  std::array<double, 2> released{};
  int i = 0;
  for (const double r0 : {0.1, 0.05}) {
    INFO("r0 = " << r0);
    const VirtualFractureResult f = virtual_fracture_test(glass(r0), "glass", std::nullopt);
    INFO("released " << f.released / 1e3 << " J/m^2, work of fracture " << f.work_of_fracture / 1e3
                     << " J/m^2, nominal " << f.nominal / 1e3 << ", broken on the line " << f.broken_bonds
                     << ", elsewhere " << f.broken_off_line << ", first bond " << f.first_break_energy
                     << " W, largest " << f.largest_break_energy << " W");
    CHECK(f.nominal == Approx(3.8e3).epsilon(1e-9));
    CHECK(f.first_break_energy >= 1.0);
    CHECK(f.first_break_energy < 1.01);
    // The crack ran the ligament's length along its row gap: 2 bonds per r0 of it.
    CHECK(f.broken_bonds >= static_cast<std::size_t>(2 * f.ligament_cm / r0) - 2);
    CHECK(f.broken_off_line <= 2);
    // No bond breaks holding less than W, so the crack dissipates at least G per area.
    CHECK(f.released >= 0.99 * 3.8e3);
    released[static_cast<std::size_t>(i++)] = f.released;
  }
  CHECK(released[1] == Approx(released[0]).epsilon(0.01));
}
