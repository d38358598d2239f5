#pragma once
// A parameter sweep of a scene: the scene over the product (or the zip) of values of its
// numeric keys, each point a run directory that `hlpm run` writes from the point's own scene
// file; a table and plots of the runs' summaries. The points are set by editing the parsed
// TOML table, so the scene.toml a run keeps is the scene it ran.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hlpm::sweep {

// One axis of the sweep: one or more keys that take their i-th values together.
struct Axis {
  std::vector<std::string> keys;
  std::vector<std::vector<double>> values;  // values[k][i]: key k at step i; all of one length
};

struct Setting {
  std::string key;
  double value = 0;
};

struct Point {
  std::string id;  // names DIR/scenes/ID.toml and DIR/runs/ID
  std::vector<Setting> settings;
  std::optional<int> seed;  // every material's disorder.seed, with --seeds
};

// "KEY=V1,V2,...": the key and its values. Throws std::invalid_argument naming what is wrong.
std::pair<std::string, std::vector<double>> parse_set(const std::string& text);

// The points: the product of the axes (the first axis slowest), or with zip the axes stepped
// together (all of one length); each point once per seed 1..seeds (seeds 0: no seed).
std::vector<Point> plan_points(const std::vector<Axis>& axes, bool zip, int seeds);

// The point's scene: the base scene's TOML with the point's keys set. A key is a table path,
// e.g. material.brittle.p, grip.top.velocity_cm_s[1], time.end_ms: an array of tables
// ([[material]], [[grip]], ...) is entered by an element's name, edge or index. Throws
// std::invalid_argument for a path that leads nowhere or to a value that is not a number;
// the scene loader then checks every key and range of the result.
std::string point_scene_text(const std::string& base_text, const std::string& base_path, const Point& point);

// The metrics of sweep.csv, in order: keys of summary.json, and the mean crack speed as a
// fraction of the Rayleigh speed.
const std::vector<std::string>& metric_names();

// What one run directory holds: its status ("missing" without summary.json) and metrics.
struct RunRecord {
  std::string status;
  std::vector<std::optional<double>> metrics;  // in metric_names() order
  double wall_time_s = 0;
};
RunRecord read_run(const std::filesystem::path& run_dir);

// A point whose run is still to do: no summary.json, an interrupted run, or a run directory
// whose scene.toml is not the point's scene.
bool needs_run(const std::filesystem::path& sweep_dir, const Point& point);

// DIR/sweep.json: the plan (base scene, axes, zip, seeds, points), the record a sweep
// continues from and --collect rebuilds the table from.
nlohmann::ordered_json plan_json(const std::string& scene_path, const std::vector<Axis>& axes, bool zip, int seeds,
                                 const std::vector<Point>& points);
struct Plan {
  std::string scene_path;
  std::vector<Axis> axes;
  bool zip = false;
  int seeds = 0;
  std::vector<Point> points;
};
Plan plan_from_json(const nlohmann::json& j);

// sweep.csv, sweep.md, plots/*.dat, sweep.gp and the PNGs (through gnuplot) from the run
// directories. Returns "" or why the plots are missing (the table is written either way).
std::string collect(const std::filesystem::path& dir, const Plan& plan);

// The command line that runs a point: `HLPM run DIR/scenes/ID.toml --out DIR/runs/ID --force
// --quiet --threads T` (shell-quoted), one line of DIR/jobs.txt.
std::vector<std::string> run_argv(const std::string& hlpm, const std::filesystem::path& dir, const Point& point,
                                  int threads);
std::string shell_line(const std::vector<std::string>& argv);

// DIR/sweep.slurm: a Slurm job array whose task i runs line i of DIR/jobs.txt.
std::string slurm_script(const std::filesystem::path& dir, const std::string& name, std::size_t lines, int threads);

}  // namespace hlpm::sweep
