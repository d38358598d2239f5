#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace hlpm {

// A scene as written in its TOML file, after validation. Every field has its unit in its
// name; the defaults are the paper's (SPEC 6) where it gives one.
struct MaterialSpec {
  std::string name;
  std::string law = "lennard_jones";  // or "linear_brittle"
  double p = 0, q = 0;                // LJ exponents
  std::optional<double> youngs_modulus_GPa;
  std::optional<double> G;            // LJ attraction coefficient, CGS (instead of E)
  double tensile_strength_MPa = 0;    // linear_brittle
  double compressive_strength_MPa = 0;  // linear_brittle, 0: no compressive failure
  double density_g_cm3 = 0;
  double poisson_ratio = 1.0 / 3.0;
  // SPEC 3.3: "paper" maps E, nu to S0 = E r0 and Eq. 17's S_phi; "lattice-exact" picks the
  // bond stiffness so the lattice's measured E and nu are the targets.
  std::string calibration = "paper";
};

struct RegionSpec {
  std::string material;  // empty for a hole
  bool hole = false;
  std::array<double, 2> x_cm{0, 0};
  std::array<double, 2> y_cm{0, 0};
};

struct NotchSpec {
  std::array<double, 2> from_cm{0, 0};  // the mouth
  std::array<double, 2> to_cm{0, 0};    // the tip
};

// Particles of one edge (optionally those with x in x_cm) that move as prescribed (SPEC 4):
// a roller support ([[support]]: v_y = 0, x free) or the displacement-controlled load ([load]).
struct PatchMotionSpec {
  std::string role;  // "support" or "load"
  std::string edge;  // "top", "bottom", "left", "right"
  std::optional<std::array<double, 2>> x_cm;
  bool hold_x = false, hold_y = true;
  std::array<double, 2> velocity_cm_s{0, 0};
  long line = 1;  // of its table, for errors found when the body is built
};

struct GripSpec {
  std::string edge;                         // "top", "bottom", "left", "right"
  std::array<double, 2> velocity_cm_s{0, 0};
};

// Frames of the run ([output] frames_*, [render]); off unless frames_every_ms is given here or
// the command line asks for frames. Strings are the TOML values; render/ interprets them.
struct FramesSpec {
  std::optional<double> every_ms;                 // simulated time between frames
  std::optional<std::array<int, 2>> size_px;      // width, height; default 1920 x 1080
  std::string layout = "auto";                    // "auto", "single", "band_and_closeup"
  std::string view = "auto";                      // "auto", "fit", "window", "follow_tip"
  std::optional<std::array<double, 2>> window_x_cm, window_y_cm;  // view = "window"
  double closeup_width_cm = 0;                    // follow_tip: 0 lets the body's height decide
  std::optional<double> margin_cm;                // around the fitted body; default automatic
  bool bonds = false;                             // intact bonds as lines
  std::string material_outlines = "auto";         // "auto" (several materials), "on", "off"
  bool closeup_frames = false;                    // also closeup_NNNNNN.png, the close-up alone
};

struct Scene {
  std::string name;
  std::string description;
  std::string source_path;
  std::string source_text;  // the file as read, copied into the run directory

  double spacing_cm = 0;
  std::vector<MaterialSpec> materials;
  std::vector<RegionSpec> regions;
  std::vector<NotchSpec> notches;
  std::vector<GripSpec> grips;
  std::array<double, 2> interface_override{0, 0};  // stiffness dyn/cm, failure strain; 0: SPEC 3.4 rule
  std::vector<PatchMotionSpec> patch_motions;     // supports, then the load

  bool contact = false;              // SPEC 3.5: off unless the scene needs it
  double contact_stiffness = 0;      // dyn/cm; 0: the softer material's S0 per pair
  double contact_skin = 0.3;         // of r0: the neighbour lists' margin

  double step_fraction = 0.9;     // of the stable limit
  double max_compression = 0.1;  // 1 - r/r0 the stable step is first computed for
  bool adaptive_step = true;     // past it, widen the range and shorten the step (else fail)
  // A sample whose energy balance error exceeds this (a fraction) stops the run as failed: the
  // result would be numerically meaningless, not a physical outcome.
  double max_energy_error = 0.5;
  double end_ms = 12.0;
  double damping_per_s = 0.0;     // 0: no damping effect
  bool initial_velocity_profile = false;  // start the interior with the grips' linear profile

  std::optional<double> stop_tip_x_cm;  // stop delay_ms after the main crack's tip reaches it
  std::optional<double> stop_tip_y_cm;
  double stop_delay_ms = 1.0;

  // Direction and mouth of the main crack; by default the first notch's, else +x from the
  // body's lower-left corner.
  std::optional<std::array<double, 2>> crack_direction;
  std::optional<std::array<double, 2>> crack_mouth_cm;
  // crack.join: when two broken bonds are one crack (docs/model.md 5): "loose_chain" (also
  // across an intact bond the crack has turned into a loose chain, so a crack stepping between
  // row gaps stays one crack), "shared_particle", or "neighbours" (across any intact bond
  // between two damaged particles). See core/crack_join.hpp.
  std::string crack_join = "loose_chain";
  double sample_interval_ms = 0.01;
  double speed_window_ms = 0.1;

  FramesSpec frames;
  // HDF5 outputs ([output]): snapshots.h5 at this interval of simulated time (0: none) and
  // checkpoint.h5 at this one (0: only when the run is stopped by a signal).
  double snapshots_every_ms = 0.5;
  double checkpoint_every_ms = 1.0;
};

}  // namespace hlpm
