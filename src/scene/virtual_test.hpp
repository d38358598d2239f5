#pragma once
#include <cstddef>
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

// What a straight crack through the material's lattice dissipates (docs/model.md 3.2, 3.7),
// beside what its bonds are calibrated to: fracture energies in erg/cm^2.
struct VirtualFractureResult {
  int columns = 0, rows = 0;
  double ligament_cm = 0;        // the uncut length the crack has to run
  double nominal = 0;            // G the law's bonds dissipate along a straight crack (3.7's W)
  double released = 0;           // the broken bonds' energy (their books) over the ligament's area
  double work_of_fracture = 0;   // what the grips put in that did not stay in the strip, per area
  std::size_t bonds_across = 0;  // the intact bonds across the crack's row gap at the start
  std::size_t broken_bonds = 0;  // of them, those broken
  std::size_t broken_off_line = 0;
  // What the first bond to break held (loaded quasi-statically up to then), and the most any
  // bond held when it broke (the crack runs once it starts), over W.
  double first_break_energy = 0, largest_break_energy = 0;
  bool separated = false;  // every bond across the ligament broke
};

struct VirtualFractureOptions {
  int columns = 81;
  int rows = 24;                 // even: the crack runs between rows rows/2 - 1 and rows/2
  double notch_fraction = 0.25;  // of the strip's length, cut from the left edge
  // Loading time to the law's failure strain, in wave transits across the strip's height.
  double transits = 200;
  double damping = 1.0;  // times critical for the first mode across the height
};

// A strip of columns x rows particles of the material at the scene's spacing, notched from its
// left edge along the middle row gap and pulled apart by its top and bottom rows (both
// components held) under mass-proportional damping, from the matching velocity profile, to the
// law's failure strain, until the ligament is cut and the halves have come to rest. Throws
// SceneError for an unknown material.
VirtualFractureResult virtual_fracture_test(const Scene& scene, const std::string& material,
                                            const std::optional<std::string>& calibration,
                                            const VirtualFractureOptions& options = {});

}  // namespace hlpm
