#pragma once
// One service that runs an assembled scene into a run directory: the recorders the scene needs
// (crack_tip.csv and energy.csv, load_displacement.csv with a load, snapshots, frames),
// checkpoints, the run loop and summary.json. Commands (run, study, sweep) say what to write
// and report what it did; none of them wires a run itself.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/run_loop.hpp"
#include "io/checkpoint_file.hpp"
#include "io/run_recorder.hpp"
#include "render/frame_recorder.hpp"
#include "scene/assemble.hpp"
#include "scene/scene.hpp"

namespace hlpm {

struct RunRequest {
  std::filesystem::path dir;      // exists; every output goes here
  double snapshots_every_ms = 0;  // snapshots.h5 at this interval of simulated time; 0: none
  // checkpoint.h5 (with checkpoint_failed.h5 for the state a failure left): periodic at
  // checkpoint_every_ms of simulated time (0: only when a stop is requested).
  bool checkpoints = false;
  double checkpoint_every_ms = 0;
  CheckpointHeader checkpoint_header;  // the scene's hash, path and output options
  std::optional<render::FrameOptions> frames;
  const Archive* resume = nullptr;      // continue the run that wrote this checkpoint
  std::vector<RunObserver*> observers;  // the caller's own (progress, a study's tips)
  const std::atomic<bool>* stop_requested = nullptr;
  int threads = 1;  // the most the loops may use; summary.json reports what they did use
  // Sees summary.json before the load record's keys are added to it.
  std::function<void(nlohmann::ordered_json&)> amend_summary;
};

// How many of an output were written and what they cost in wall time.
struct OutputCost {
  std::size_t count = 0;
  double seconds = 0;
  std::uintmax_t bytes = 0;
};

struct RunOutcome {
  RunSummary summary;
  RunFacts facts;              // facts.status: "completed", "failed" or "interrupted"
  bool output_failed = false;  // an output could not be written; facts.failure names it
  // The checkpoint does not fit the scene's body: nothing ran and no summary was written.
  std::string resume_mismatch;
  std::string summary_error;   // summary.json could not be written
  double loop_seconds = 0;     // the run loop with its recorders, not the set-up
  std::optional<Sample> last;  // the last sample recorded
  std::optional<double> peak_load;  // dyn, with a displacement-controlled load
  OutputCost frames, snapshots, checkpoints;
  std::filesystem::path frames_dir;
};

RunOutcome run_scene(const Scene& scene, Assembly& assembly, const RunRequest& request);

}  // namespace hlpm
