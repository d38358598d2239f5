#pragma once
// Comparison of a run directory with a reference run: summary.json metrics, the crack tip's
// history, the load-displacement curve and the frames, each against a tolerance.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hlpm::io {

// Missing files, unreadable or mismatched runs, a bad tolerance file: exit 2, not 1.
class CompareInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A value passes when |run - reference| <= abs + rel * |reference|.
struct Tolerance {
  double abs = 0;
  double rel = 0;
};

struct CompareTolerances {
  std::map<std::string, Tolerance> metrics;  // summary.json keys (nested objects as "a.b")
  Tolerance metric_default{1e-9, 1e-6};      // any numeric metric without an entry
  double tip_position_r0 = 0.25;             // largest tip deviation, in lattice spacings
  double initiation_time_ms = 0.02;          // first row of crack_tip.csv with a tip
  Tolerance load{0.0, 0.01};                 // per column of load_displacement.csv; rel: of the column's largest |value|
  double frame_mean_abs_diff = 0.5;          // per channel, 0..255
  int frame_pixel_threshold = 16;            // a pixel differs when a channel differs by more
  double frame_pixel_share = 0.0005;         // share of differing pixels allowed
};

// The defaults, then the overrides of a TOML file (empty path: none). Throws CompareInputError.
CompareTolerances load_tolerances(const std::filesystem::path& file);

// Metrics that legitimately differ between runs of the same scene.
bool metric_is_ignored(const std::string& key);

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

struct PngCodec {
  std::function<RgbImage(const std::filesystem::path&)> read;
  std::function<void(const std::filesystem::path&, const RgbImage&)> write;
};

struct CompareResult {
  bool within_tolerance = true;
  std::vector<std::string> failures;  // one line each: what moved, by how much, against what
  nlohmann::json report;              // report.json
  std::string markdown;               // report.md
};

// Compares and writes report.md, report.json and diff_<frame>.png for each frame out of
// tolerance into report_dir. Throws CompareInputError on bad or mismatched input.
CompareResult compare_runs(const std::filesystem::path& run, const std::filesystem::path& reference,
                           const CompareTolerances& tol, const std::filesystem::path& report_dir,
                           const PngCodec& png);

}  // namespace hlpm::io
