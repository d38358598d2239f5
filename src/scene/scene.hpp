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

struct GripSpec {
  std::string edge;                         // "top", "bottom", "left", "right"
  std::array<double, 2> velocity_cm_s{0, 0};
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

  double step_fraction = 0.9;     // of the stable limit
  double max_compression = 0.05;  // 1 - r/r0 the stable step allows for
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
  double sample_interval_ms = 0.01;
  double speed_window_ms = 0.1;
};

}  // namespace hlpm
