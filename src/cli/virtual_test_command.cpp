#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/units.hpp"
#include "scene/scene_loader.hpp"
#include "scene/virtual_test.hpp"

namespace hlpm::cli {

int virtual_test_command(const CalibrateOptions& options) {
  if (options.test.empty() || options.material.empty()) {
    std::cerr << "hlpm calibrate: --test SCENE and --material NAME go together (--calibration is optional)\n";
    return kExitBadInput;
  }
  if (!options.scene.empty()) {
    std::cerr << "hlpm calibrate: give the scene once, as --test SCENE\n";
    return kExitBadInput;
  }
  VirtualTestResult r;
  try {
    const Scene scene = load_scene(resolve_scene(options.test));
    r = virtual_tension_test(scene, options.material,
                             options.calibration.empty() ? std::nullopt : std::optional(options.calibration));
  } catch (const SceneError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "hlpm calibrate: " << options.test << ": " << e.what() << "\n";
    return kExitSimulationFailed;
  }
  const double GPa = units::dyn_per_cm2_per_GPa, MPa = units::dyn_per_cm2_per_MPa;
  if (options.json) {
    nlohmann::ordered_json j;
    j["material"] = r.material;
    j["calibration"] = r.calibration;
    j["direction"] = "x";
    j["patch_columns"] = r.columns;
    j["patch_rows"] = r.rows;
    j["E_nominal_GPa"] = r.E_nominal / GPa;
    j["E_measured_GPa"] = r.E_measured / GPa;
    j["nu_nominal"] = r.nu_nominal;
    j["nu_measured"] = r.nu_measured;
    j["strength_nominal_MPa"] = r.strength_nominal / MPa;
    j["strength_measured_MPa"] = r.strength_measured / MPa;
    j["strain_at_peak"] = r.strain_at_peak;
    j["E_lattice_theory_GPa"] = r.E_lattice_theory / GPa;
    j["nu_lattice_theory"] = r.nu_lattice_theory;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("virtual tension test along x: material '%s', calibration %s, patch %d x %d particles\n",
                r.material.c_str(), r.calibration.c_str(), r.columns, r.rows);
    std::printf("%-22s %12s %12s %14s\n", "", "nominal", "measured", "lattice theory");
    std::printf("%-22s %12.4f %12.4f %14.4f\n", "E (GPa)", r.E_nominal / GPa, r.E_measured / GPa,
                r.E_lattice_theory / GPa);
    std::printf("%-22s %12.4f %12.4f %14.4f\n", "nu", r.nu_nominal, r.nu_measured, r.nu_lattice_theory);
    std::printf("%-22s %12.3f %12.3f %14s\n", "tensile strength (MPa)", r.strength_nominal / MPa,
                r.strength_measured / MPa, "-");
    std::printf("\nmeasured: quasi-static tension of the patch (edges pulled in x, free in y, damped); theory: the\n"
                "infinite lattice's affine response to the same springs. strain at peak stress %.5f\n",
                r.strain_at_peak);
  }
  return std::isfinite(r.E_measured) && std::isfinite(r.nu_measured) ? kExitOk : kExitSimulationFailed;
}

}  // namespace hlpm::cli
