#pragma once
// A scene as written in its TOML file, after validation: one struct per table, whose member
// initialisers are that table's defaults (docs/scenes.md lists them). Every field has its unit
// in its name; options are enums from the moment the file is read.
#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/body.hpp"
#include "core/bond_law.hpp"
#include "core/crack_join.hpp"
#include "core/hole_field.hpp"
#include "core/option_names.hpp"
#include "core/precision.hpp"

namespace hlpm {

enum class Edge { Top, Bottom, Left, Right };
// [[support]] kind (docs/model.md 4): "hold" holds v_y = 0 on the edge's particles (pushes and
// pulls); "roller" and "platen" are rigid tools that push through a penalty law and never pull.
enum class SupportKind { Hold, Roller, Platen };
enum class StrikerShape { Cylinder, Flat, Wedge };
// docs/model.md 3.3: "paper" maps E, nu to S0 = E r0 and Eq. 17's S_phi; "lattice-exact" picks
// the bond stiffness so the lattice's measured E and nu are the targets.
enum class Calibration { Paper, LatticeExact };
enum class FrameLayout { Auto, Single, BandAndCloseup };
enum class FrameView { Auto, Fit, Window, FollowTip };
enum class MaterialOutlines { Auto, On, Off };

// The names a scene file uses for each option (core/option_names.hpp), in the order error
// messages list them; crack.join's are core/crack_join.hpp's.
inline constexpr OptionName<Edge> kEdgeNames[] = {
    {"top", Edge::Top}, {"bottom", Edge::Bottom}, {"left", Edge::Left}, {"right", Edge::Right}};
inline constexpr OptionName<SupportKind> kSupportKindNames[] = {
    {"hold", SupportKind::Hold}, {"roller", SupportKind::Roller}, {"platen", SupportKind::Platen}};
inline constexpr OptionName<StrikerShape> kStrikerShapeNames[] = {
    {"cylinder", StrikerShape::Cylinder}, {"flat", StrikerShape::Flat}, {"wedge", StrikerShape::Wedge}};
inline constexpr OptionName<Calibration> kCalibrationNames[] = {{"paper", Calibration::Paper},
                                                                {"lattice-exact", Calibration::LatticeExact}};
inline constexpr OptionName<FrameLayout> kFrameLayoutNames[] = {
    {"auto", FrameLayout::Auto}, {"single", FrameLayout::Single}, {"band_and_closeup", FrameLayout::BandAndCloseup}};
inline constexpr OptionName<FrameView> kFrameViewNames[] = {
    {"auto", FrameView::Auto}, {"fit", FrameView::Fit}, {"window", FrameView::Window}, {"follow_tip", FrameView::FollowTip}};
inline constexpr OptionName<MaterialOutlines> kMaterialOutlinesNames[] = {
    {"auto", MaterialOutlines::Auto}, {"on", MaterialOutlines::On}, {"off", MaterialOutlines::Off}};

inline const char* edge_name(Edge e) { return option_name(kEdgeNames, e); }

struct LatticeSpec {
  double spacing_cm = 0;  // r0; required
  long line = 1;          // of spacing_cm, for errors found when the body is built
};

// [[material]] law = "lennard_jones": F = -G/r^p + H/r^q (docs/model.md 3.1), given by E or by G.
struct LennardJonesSpec {
  using Law = LennardJonesLaw;
  double p = 0, q = 0;
  std::optional<double> youngs_modulus_GPa;
  std::optional<double> G;  // CGS, instead of E
};

// [[material]] law = "linear_brittle" (docs/model.md 3.2), its failure strain given by exactly one
// of a tensile strength (sigma_TS/E) or a fracture energy (the strain at which a bond holds its
// share of G at the scene's r0).
struct LinearBrittleSpec {
  using Law = LinearBrittleLaw;
  double youngs_modulus_GPa = 0;
  std::optional<double> tensile_strength_MPa;
  std::optional<double> fracture_energy_J_m2;
  double compressive_strength_MPa = 0;  // 0: no compressive failure
};

// [[material]] law = "cohesive": linear to sigma_TS, then softening to zero at the strain that
// dissipates the fracture energy (docs/model.md 3.7).
struct CohesiveSpec {
  using Law = CohesiveLaw;
  double youngs_modulus_GPa = 0;
  double tensile_strength_MPa = 0;      // the peak force at the strain sigma_TS/E
  double fracture_energy_J_m2 = 0;      // G_F: sets the ultimate strain at the scene's r0
  double compressive_strength_MPa = 0;  // 0: no compressive failure
};

// The `law` key of a [[material]]: one alternative per law, named by its core law's kind, the
// first the default. This variant is the one table of the laws a scene can name: the loader
// reads each alternative's keys, assemble.cpp calibrates it.
using LawSpec = std::variant<LennardJonesSpec, LinearBrittleSpec, CohesiveSpec>;

// [material.disorder]: scatter of the material's bond failure strains (docs/model.md 3.6).
struct DisorderSpec {
  std::string distribution = "weibull";  // "weibull" or "normal"
  double weibull_modulus = 0;
  double cov = 0;
  double seed = 1;  // a whole number
};

struct MaterialSpec {
  std::string name;
  LawSpec law;
  double density_g_cm3 = 0;
  double poisson_ratio = 1.0 / 3.0;
  Calibration calibration = Calibration::Paper;
  std::optional<DisorderSpec> disorder;

  // The nominal Young's modulus as the scene gives it (an LJ material given by G has none).
  std::optional<double> youngs_modulus_GPa() const;
};

// [[region]]: a rectangle (x_cm with y_cm or rows) or a circle (center_cm, radius_cm) of a
// material, or a hole (docs/model.md 1.1).
struct RegionSpec {
  std::string material;  // empty for a hole
  bool hole = false;
  RegionShape shape = RegionShape::Rectangle;
  std::array<double, 2> x_cm{0, 0};  // a circle's: its bounding box
  std::array<double, 2> y_cm{0, 0};
  std::array<double, 2> center_cm{0, 0};  // a circle's
  double radius_cm = 0;
};

// [[hole_field]] (docs/model.md 1.1): circles placed at random without overlap, holes or (with a
// material) inclusions, cut after every region. The loader places them (place_hole_field) and
// keeps what it placed, so a scene is the same body wherever it is assembled.
struct HoleFieldSpec {
  std::string material;                  // empty: holes
  std::optional<std::array<double, 2>> x_cm, y_cm;  // the box; default the body's extent
  std::size_t count = 0;                 // or, with area_fraction > 0, as many as it takes
  double area_fraction = 0;
  std::array<double, 2> radius_cm{0, 0};  // the range radii are drawn from, uniform
  double min_ligament_cm = 0;            // boundary to boundary, and to the box's edges
  double seed = 1;                       // a whole number
  long line = 1;                         // of its table
  std::vector<Circle> placed;            // cm, largest first
  std::array<double, 4> box_cm{0, 0, 0, 0};  // the box used: x_min, x_max, y_min, y_max
};

struct NotchSpec {
  std::array<double, 2> from_cm{0, 0};  // the mouth
  std::array<double, 2> to_cm{0, 0};    // the tip
};

// [[grip]]: the particles of an edge, or of a patch of it (x_cm on a top or bottom edge, y_cm on
// a left or right one: an impactor's footprint), move at a fixed velocity, both components held.
struct GripSpec {
  Edge edge = Edge::Top;
  std::optional<std::array<double, 2>> x_cm, y_cm;
  std::array<double, 2> velocity_cm_s{0, 0};
  // Not a scene key: the virtual material test holds only the component it pulls along.
  bool hold_y = true;
  // hold_tangential = false: the component along the edge is free (a frictionless footprint).
  bool hold_tangential = true;
  long line = 1;
};

// [[support]] (docs/model.md 4). kind "hold": the edge's particles (with x in x_cm on a top or
// bottom edge) hold v_y = 0 with x free. kind "roller": a rigid cylinder of radius_cm under
// (over) the edge at center_x_cm; kind "platen": a rigid flat spanning x_cm with its ends
// rounded to radius_cm (0: r0). Both touch the edge's row at rest and push only.
struct SupportSpec {
  Edge edge = Edge::Bottom;
  SupportKind kind = SupportKind::Hold;
  std::optional<std::array<double, 2>> x_cm;
  double center_x_cm = 0;
  double radius_cm = 0;
  double stiffness_dyn_per_cm = 0;  // 0: the stiffest S0 of the materials it can touch
  long line = 1;  // of its table, for errors found when the body is built
};

// [load]: displacement control, the patch moves exactly at its velocity (docs/model.md 4).
struct LoadSpec {
  Edge edge = Edge::Top;
  std::optional<std::array<double, 2>> x_cm;
  std::array<double, 2> velocity_cm_s{0, 0};
  bool hold_x = true;  // false lets the patch slide in x
  // > 0: from rest to velocity_cm_s at constant acceleration over this time (RampedVelocity).
  double ramp_ms = 0;
  long line = 1;
};

// [[traction]] (docs/model.md 4): a traction on an edge or a patch of it (x_cm on a top or bottom
// edge, y_cm on a left or right one), suddenly applied at from_ms and removed at until_ms; each
// particle carries the traction times its tributary length along the edge times t = r0.
struct TractionSpec {
  Edge edge = Edge::Top;
  std::optional<std::array<double, 2>> x_cm, y_cm;
  std::array<double, 2> traction_MPa{0, 0};  // the force per area on the body, x and y
  double from_ms = 0;
  std::optional<double> until_ms;  // none: to the end of the run
  long line = 1;
};

// [indenter] (docs/model.md 4.1): a rigid striker with mass, dropped on the body. Its outline:
// a cylinder of radius_cm; a flat face of width_cm with corners rounded to radius_cm; a wedge
// of half_angle_deg with its tip rounded to radius_cm; flats and wedges height_cm tall.
struct IndenterSpec {
  StrikerShape shape = StrikerShape::Cylinder;
  double radius_cm = 0;
  double width_cm = 0;
  double half_angle_deg = 0;
  double height_cm = 0;
  double mass_per_thickness_g_per_cm = 0;  // the striker's mass over the specimen's thickness
  std::array<double, 2> tip_cm{0, 0};      // its lowest point at t = 0
  std::array<double, 2> velocity_cm_s{0, 0};
  double gravity_cm_s2 = 0;          // along -y, on the striker; 0: none
  double stiffness_dyn_per_cm = 0;   // 0: the stiffest S0 of the materials
  bool guided = true;                // moves along y only
  long line = 1;
};

// [interface]: overrides of the interface-bond rule (docs/model.md 3.4); 0 keeps the rule.
struct InterfaceSpec {
  double stiffness_dyn_per_cm = 0;
  double failure_strain = 0;
};

// [contact] (docs/model.md 3.5): off unless the scene needs it.
struct ContactSpec {
  bool enabled = false;
  double stiffness_dyn_per_cm = 0;  // 0: the softer material's S0 per pair
  double skin = 0.3;                // of r0: the neighbour lists' margin
};

struct TimeSpec {
  double step_fraction = 0.9;    // of the stable limit
  double max_compression = 0.1;  // 1 - r/r0 the stable step is first computed for
  bool adaptive = true;          // past it, widen the range and shorten the step (else fail)
  // A sample whose energy balance error exceeds this (a fraction) stops the run as failed: the
  // result would be numerically meaningless, not a physical outcome.
  double max_energy_error = 0.5;
  // The arithmetic of the axial bond forces (docs/model.md 2.1).
  Precision precision = Precision::Double;
  double end_ms = 12.0;  // required
};

struct DampingSpec {
  double coefficient_per_s = 0;  // 0: no damping effect
};

struct InitialSpec {
  bool velocity_profile = false;  // start the interior with the grips' linear profile
};

// [stop]: end delay_ms after the main crack's tip reaches x (or y).
struct StopSpec {
  std::optional<double> tip_reaches_x_cm;
  std::optional<double> tip_reaches_y_cm;
  double delay_ms = 1.0;
};

// [crack]: the main crack's direction and mouth (default: the first notch's, else +x from the
// body's lower-left corner) and the rule that joins broken bonds into cracks.
struct CrackSpec {
  std::optional<std::array<double, 2>> direction;
  std::optional<std::array<double, 2>> mouth_cm;
  CrackJoin join = CrackJoin::LooseChain;
  double speed_window_ms = 0.1;
};

struct OutputSpec {
  double sample_interval_ms = 0.01;
  // Frames are off unless this is given here or the command line asks for frames.
  std::optional<double> frames_every_ms;
  std::optional<std::array<int, 2>> frame_size_px;  // width, height; default 1920 x 1080
  // snapshots.h5 at this interval of simulated time (0: none; at most time.end_ms) and
  // checkpoint.h5 at this one (0: only when the run is stopped by a signal).
  double snapshots_every_ms = 0.5;
  // load_displacement.csv's load_filtered_N: the mean of the load over the samples of this
  // trailing window (docs/outputs.md); 0: the raw load.
  double load_filter_ms = 0.3;
  double checkpoint_every_ms = 1.0;
  bool breaks = false;  // breaks.csv: every broken bond, when and where
};

struct RenderSpec {
  FrameLayout layout = FrameLayout::Auto;
  FrameView view = FrameView::Auto;
  std::optional<std::array<double, 2>> window_x_cm, window_y_cm;  // view = "window"
  double closeup_width_cm = 0;      // follow_tip: 0 lets the body's height decide
  std::optional<double> margin_cm;  // around the fitted body; default automatic
  bool bonds = false;               // intact bonds as lines
  MaterialOutlines material_outlines = MaterialOutlines::Auto;
  bool closeup_frames = false;      // also closeup_NNNNNN.png, the close-up alone
};

struct Scene {
  std::string name;
  std::string description;
  std::string source_path;
  std::string source_text;  // the file as read, copied into the run directory

  LatticeSpec lattice;
  std::vector<MaterialSpec> materials;
  std::vector<RegionSpec> regions;
  std::vector<HoleFieldSpec> hole_fields;
  std::vector<NotchSpec> notches;
  std::vector<GripSpec> grips;
  std::vector<TractionSpec> tractions;
  std::vector<SupportSpec> supports;
  std::optional<LoadSpec> load;
  std::optional<IndenterSpec> indenter;
  InterfaceSpec interface;
  ContactSpec contact;
  TimeSpec time;
  DampingSpec damping;
  InitialSpec initial;
  StopSpec stop;
  CrackSpec crack;
  OutputSpec output;
  RenderSpec render;
};

}  // namespace hlpm
