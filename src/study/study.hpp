#pragma once
// The accuracy/cost study of a scene: the same scene over a grid of time-step fractions and
// lattice spacings, each run's results against the finest run of its axis, and what each run
// cost; and, as a third axis, the dt axis's steps (and the scene's own) with single-precision
// bond forces, against the same double-precision reference. Each axis is a one-key sweep
// (sweep::plan_points); the runs go in-process through the sweep's pool, and the tables and plots
// through its reporting (sweep/report.hpp).
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/run_loop.hpp"
#include "scene/scene.hpp"

namespace hlpm::study {

struct StudyOptions {
  // Fractions of the stable limit at the scene's r0; the smallest is the dt axis's reference.
  std::vector<double> dt_fractions{0.8, 0.4, 0.2, 0.1, 0.05};
  // r0 divisors at the scene's own step fraction; the largest is the r0 axis's reference.
  std::vector<int> refinements{1, 2, 4};
  std::optional<double> end_ms;        // the simulated window; default the scene's time.end_ms
  std::vector<double> tip_times_ms;    // where tips are compared; empty: from the dt reference
  std::optional<CrackJoin> crack_join;  // crack.join override; empty: the scene's
  bool single_precision = true;          // the precision axis
};

// The scene on a lattice n times finer with the same geometry in cm: spacing r0/n; regions,
// notches, supports and loads keep their cm (rows were turned into cm by the loader); the keys
// that depend on r0 change by refinement_rules(), every other key keeps its value. Each notch
// moved is described in notes.
Scene refine_scene(const Scene& scene, int n, std::vector<std::string>* notes);

// One row of the table of how the keys that depend on r0 change on a lattice n times finer.
struct RefinementRule {
  const char* key;   // as a scene names it
  const char* rule;  // what it becomes
  const char* why;
  void (*apply)(Scene& refined, const Scene& scene, int n, std::vector<std::string>* notes);
};
const std::vector<RefinementRule>& refinement_rules();

struct Case {
  std::string id;       // names its run directory: dt0.8_r0x1, dt0.8_r0x1_single
  std::string axis;     // "dt", "r0" or "precision" (single precision at r0x1, against the dt reference)
  Precision precision = Precision::Double;
  double step_fraction = 0;
  int refinement = 1;
  double spacing_cm = 0;
  bool reference = false;
  Scene scene;          // ready to assemble: window set, [stop] and frames off
};

// The runs of the grid, dt axis first (coarse to fine), then the r0 axis (coarse to fine), then
// the precision axis (coarse to fine). The run at (scene fraction, r0) is in the r0 axis only. Throws std::invalid_argument on a bad grid.
std::vector<Case> plan(const Scene& scene, const StudyOptions& options, std::vector<std::string>* notes);

struct TipPoint {
  double time_ms = 0;
  bool main_crack = false;
  double x_cm = 0, y_cm = 0;
};

struct CaseResult {
  std::string status;  // "completed", "failed", "interrupted"
  std::string failure;
  std::size_t particles = 0, bonds = 0;
  std::int64_t steps = 0;
  double dt_s = 0, stable_dt_s = 0, final_dt_s = 0;
  int step_changes = 0;
  double end_time_ms = 0;
  double wall_s = 0;   // the run loop with its recorders, not the assembly
  std::optional<double> initiation_ms;
  std::optional<double> mean_speed_m_per_s;
  std::size_t broken_bonds = 0;
  bool has_load = false;   // a [load]: peak_force is the load's; else the grips' mean force
  double peak_force_N = 0;
  double balance_error = 0, max_balance_error = 0;
  // The largest |balance error| at the samples before the first bond broke anywhere: the
  // leapfrog's own error on the intact lattice, before breaks add O(dt) each.
  double pre_fracture_balance_error = 0;
  std::vector<TipPoint> tips;
};

// Runs one case, writing its crack_tip.csv, energy.csv, load_displacement.csv (with a load) and
// summary.json into run_dir (which must exist). extra (progress) sees every sample.
CaseResult run_case(const Case& c, const std::filesystem::path& run_dir, RunObserver* extra,
                    const std::atomic<bool>* stop_requested);

// study.csv, study.md, plots/*.dat, study.gp into dir, then the PNGs through gnuplot. Returns
// the note about the plots (made, or why not).
std::string write_study(const std::filesystem::path& dir, const Scene& scene, const StudyOptions& options,
                        const std::vector<Case>& cases, const std::vector<CaseResult>& results,
                        const std::vector<std::string>& notes);

}  // namespace hlpm::study
