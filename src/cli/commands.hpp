#pragma once
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/precision.hpp"

namespace hlpm::cli {

// Exit codes of every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitSimulationFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInterrupted = 130;  // SIGINT
inline constexpr int kExitTerminated = 143;   // SIGTERM

struct RunOptions {
  std::string scene;
  std::string out;
  int threads = 0;  // 0: the OpenMP default
  bool force = false;
  bool quiet = false;
  // Frames (render/): any of these turns them on; the scene's [output] and [render] give the rest.
  std::optional<double> frames_every_ms;
  std::optional<std::array<int, 2>> frame_size;  // --frame-size WxH
  bool video = false;
  bool closeup_frames = false;
  std::optional<int> frame_threads;  // --frame-threads N; unset: as many as the cores allow
  // HDF5 outputs; unset: the scene's [output] settings.
  std::optional<double> snapshots_every_ms;   // 0: none
  std::optional<double> checkpoint_every_ms;  // 0: only on a signal
  std::string resume;  // --resume DIR: continue the run in DIR from its checkpoint
  std::optional<Precision> precision;  // --precision: instead of the scene's time.precision
};

struct RenderOptions {
  std::string run;  // run directory with snapshots.h5
  double time_ms = 0;
  std::string out;  // the PNG; default RUN/render_<time>ms.png
  std::optional<std::array<int, 2>> frame_size;
  bool force = false;
};

struct CalibrateOptions {
  std::string scene;  // empty: the paper's three LJ materials at r0 = 0.2 cm
  bool json = false;
  std::string test;         // --test SCENE: the virtual tension test (docs/model.md 3.3)
  std::string material;     // --material NAME, with --test
  std::string calibration;  // --calibration paper|lattice-exact; empty: the scene's setting
};

struct CompareOptions {
  std::string run, reference;
  std::string tolerances;  // TOML overrides of the default tolerances; empty: none
  std::string report;      // empty: RUN/compare
};

// hlpm study: the scene over a grid of time-step fractions and lattice spacings (src/study).
struct StudyOptions {
  std::string scene;
  std::string out;  // default out/study/<scene name>
  int jobs = 1;     // runs at a time, the largest first
  int threads = 0;  // of each run; 0: the cores shared among the jobs
  bool force = false;
  bool quiet = false;
  std::vector<double> dt_fractions;  // empty: the study's default grid
  std::vector<int> refinements;
  std::optional<double> end_ms;
  std::vector<double> tip_times_ms;
  std::string crack_join;  // empty: the scene's
  std::vector<std::string> precisions;  // empty: double and single
};

// hlpm sweep: the scene over values of its keys, each point a run directory (src/sweep).
struct SweepOptions {
  std::string scene;
  std::string out;  // default out/sweep/<scene name>
  // In command-line order: (false, KEY=V,...) for --set, a new axis; (true, ...) for --with,
  // a key that steps with the axis before it.
  std::vector<std::pair<bool, std::string>> sets;
  bool zip = false;
  int seeds = 0;
  int jobs = 1;
  int threads = 0;  // of each run; 0: the cores shared among the jobs
  bool force = false;
  bool quiet = false;
  bool plan_only = false;
  std::string collect;  // --collect DIR
  std::string hlpm;     // the command jobs.txt runs; empty: this executable's absolute path
};

int run_command(const RunOptions& options);
int sweep_command(const SweepOptions& options);
int render_command(const RenderOptions& options);
int study_command(const StudyOptions& options);
int compare_command(const CompareOptions& options);  // 0 within tolerance, 1 out, 2 bad input
int calibrate_command(const CalibrateOptions& options);
int virtual_test_command(const CalibrateOptions& options);
int list_command();

// Calls load, which reads and builds scenes; a scene that does not load or build is bad input:
// its message on stderr and kExitBadInput. kExitOk when load returned.
int load_scenes(const std::string& scene_arg, const std::function<void()>& load);

// A scene argument: a path, or the name of a predefined experiment.
std::string resolve_scene(const std::string& arg);
std::string experiments_dir();

int main(int argc, char** argv);

}  // namespace hlpm::cli
