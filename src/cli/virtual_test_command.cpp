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
  VirtualFractureResult f;
  try {
    const Scene scene = load_scene(resolve_scene(options.test));
    const auto calibration = options.calibration.empty() ? std::nullopt : std::optional(options.calibration);
    r = virtual_tension_test(scene, options.material, calibration);
    f = virtual_fracture_test(scene, options.material, calibration);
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
    const double J_m2 = units::erg_per_cm2_per_J_per_m2;
    j["fracture_strip_columns"] = f.columns;
    j["fracture_strip_rows"] = f.rows;
    j["fracture_ligament_cm"] = f.ligament_cm;
    j["fracture_energy_nominal_J_m2"] = f.nominal / J_m2;
    j["fracture_energy_released_J_m2"] = f.released / J_m2;
    j["work_of_fracture_J_m2"] = f.work_of_fracture / J_m2;
    j["fracture_bonds_across"] = f.bonds_across;
    j["fracture_broken_bonds"] = f.broken_bonds;
    j["fracture_first_break_energy_over_W"] = f.first_break_energy;
    j["fracture_largest_break_energy_over_W"] = f.largest_break_energy;
    j["fracture_broken_off_line"] = f.broken_off_line;
    j["fracture_separated"] = f.separated;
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
    const double J_m2 = units::erg_per_cm2_per_J_per_m2;
    std::printf("\nvirtual fracture test: strip %d x %d particles notched from the left along its middle row gap, "
                "pulled apart by its top and bottom rows; ligament %.4g cm\n",
                f.columns, f.rows, f.ligament_cm);
    std::printf("%-34s %12s %12s %14s\n", "", "nominal", "released", "work of fracture");
    std::printf("%-34s %12.5g %12.5g %14.5g\n", "fracture energy (J/m^2)", f.nominal / J_m2, f.released / J_m2,
                f.work_of_fracture / J_m2);
    std::printf("bonds broken across the ligament %zu of %zu, elsewhere %zu; the first held %.4g W, the most %.4g W\n",
                f.broken_bonds, f.bonds_across, f.broken_off_line, f.first_break_energy, f.largest_break_energy);
  }
  return std::isfinite(r.E_measured) && std::isfinite(r.nu_measured) ? kExitOk : kExitSimulationFailed;
}

}  // namespace hlpm::cli
