#pragma once
#include <optional>
#include <string>

#include "scene/scene.hpp"

namespace hlpm {

// What the lattice of one material really does in uniaxial tension along x (the East bonds),
// beside the nominal values it was calibrated from (docs/model.md 3.3). Stresses in dyn/cm^2.
struct VirtualTestResult {
  std::string material;
  std::string calibration;
  int columns = 0, rows = 0;
  double E_nominal = 0, E_measured = 0;
  double nu_nominal = 0, nu_measured = 0;
  double strength_nominal = 0, strength_measured = 0;
  double strain_at_peak = 0;
  // The affine (infinite-lattice) prediction of core/calibration.hpp for the same springs.
  double E_lattice_theory = 0, nu_lattice_theory = 0;
};

struct VirtualTestOptions {
  int columns = 41;
  int rows = 24;
  // Loading time to the elastic window's end (strain 1e-3) and to the nominal failure strain,
  // in wave transits across the patch; both slow enough that the run is quasi-static.
  double elastic_transits = 100;
  double failure_transits = 400;
};

// A patch of columns x rows particles of the material at the scene's spacing, pulled apart by its
// left and right edges (x prescribed, y free, so it contracts freely) under mass-proportional
// damping near critical for the patch's first axial mode, starting from the matching linear
// velocity profile. Two runs: a slow one to strain 1e-3 gives E (the slope of the edges'
// mean stress over strain 2e-4..1e-3) and nu (of the interior's fitted strains, away from the
// free surfaces and the edges); a second one to 1.6 times the nominal failure strain gives the
// tensile strength (the peak stress). Throws SceneError for an unknown material.
VirtualTestResult virtual_tension_test(const Scene& scene, const std::string& material,
                                       const std::optional<std::string>& calibration,
                                       const VirtualTestOptions& options = {});

}  // namespace hlpm
