#include <omp.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "cli/commands.hpp"
#include "cli/frame_options.hpp"
#include "cli/progress.hpp"
#include "cli/stop_signal.hpp"
#include "core/parallel.hpp"
#include "io/checkpoint_file.hpp"
#include "io/run_directory.hpp"
#include "render/video.hpp"
#include "run/run_service.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"

namespace hlpm::cli {

namespace fs = std::filesystem;

namespace {

// Frames written, their share of the run's time, and the video when asked for.
void report_frames(const RunOutcome& run, const RunOptions& options) {
  const double wall_time_s = run.facts.wall_time_s;
  if (!options.quiet)
    std::fprintf(stderr, "hlpm: %zu frames in %.2f s (%.1f%% of the run's wall time) -> %s\n", run.frames.count,
                 run.frames.seconds, wall_time_s > 0 ? 100.0 * run.frames.seconds / wall_time_s : 0.0,
                 run.frames_dir.string().c_str());
  if (!options.video) return;
  const render::VideoResult video = render::assemble_video(run.frames_dir.parent_path());
  if (!options.quiet || !video.made) std::cerr << "hlpm: " << video.note << "\n";
}

// The command-line options that shape a run's outputs, kept in its checkpoint so that a
// resumed run writes what the stopped one would have.
std::string options_json(const RunOptions& o) {
  nlohmann::ordered_json j;
  j["frames_every_ms"] = o.frames_every_ms ? nlohmann::ordered_json(*o.frames_every_ms) : nullptr;
  j["frame_size"] = o.frame_size ? nlohmann::ordered_json(*o.frame_size) : nullptr;
  j["video"] = o.video;
  j["closeup_frames"] = o.closeup_frames;
  j["snapshots_every_ms"] = o.snapshots_every_ms ? nlohmann::ordered_json(*o.snapshots_every_ms) : nullptr;
  j["checkpoint_every_ms"] = o.checkpoint_every_ms ? nlohmann::ordered_json(*o.checkpoint_every_ms) : nullptr;
  j["precision"] = o.precision ? nlohmann::ordered_json(precision_name(*o.precision)) : nullptr;
  return j.dump();
}

void apply_options_json(const std::string& text, RunOptions& o) {
  const auto j = nlohmann::json::parse(text);
  auto number = [&](const char* key) -> std::optional<double> {
    if (!j.contains(key) || j[key].is_null()) return std::nullopt;
    return j[key].get<double>();
  };
  o.frames_every_ms = number("frames_every_ms");
  if (j.contains("frame_size") && !j["frame_size"].is_null()) o.frame_size = j["frame_size"].get<std::array<int, 2>>();
  o.video = j.value("video", false);
  o.closeup_frames = j.value("closeup_frames", false);
  o.snapshots_every_ms = number("snapshots_every_ms");
  o.checkpoint_every_ms = number("checkpoint_every_ms");
  o.precision.reset();
  if (j.contains("precision") && !j["precision"].is_null())
    for (const auto& n : kPrecisionNames)
      if (j["precision"].get<std::string>() == n.name) o.precision = n.value;
}

// --resume DIR: the checkpoint says which scene and options the run had; options gains them.
int open_resume(RunOptions& options, std::optional<Archive>& resume, CheckpointHeader& resumed) {
  const fs::path checkpoint = fs::path(options.resume) / "checkpoint.h5";
  if (!fs::exists(checkpoint)) {
    std::cerr << "hlpm: " << checkpoint.string() << ": no checkpoint to resume from\n";
    return kExitBadInput;
  }
  try {
    resume = read_checkpoint(checkpoint, resumed);
    apply_options_json(resumed.options_json, options);
  } catch (const std::exception& e) {
    std::cerr << "hlpm: " << checkpoint.string() << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  if (options.scene.empty())
    options.scene = fs::exists(resumed.scene_path) ? resumed.scene_path : (fs::path(options.resume) / "scene.toml").string();
  options.out = options.resume;
  return kExitOk;
}

// The run's end as the user sees it: the exit code (docs/outputs.md#when-a-run-stops-early),
// the frames, checkpoints and snapshots it wrote and their share of its time.
int report_outcome(const RunOutcome& run, const RunOptions& options, const fs::path& dir, bool with_frames,
                   double snapshots_ms, Progress& progress) {
  int rc = kExitOk;
  if (run.output_failed) {
    std::cerr << "\nhlpm: " << run.facts.failure << "\n";
    rc = kExitSimulationFailed;
  } else if (run.facts.status == "failed") {
    std::cerr << "\nhlpm: simulation failed: " << run.facts.failure << "\n";
    rc = kExitSimulationFailed;
  } else if (run.facts.status == "interrupted") {
    rc = stop_exit_code();
    if (!options.quiet) std::cerr << "\nhlpm: stopped; continue with: hlpm run --resume " << dir.string() << "\n";
  }
  if (!run.output_failed) progress.finish();
  const double wall = run.facts.wall_time_s;
  if (with_frames) report_frames(run, options);
  if (run.checkpoints.count > 0 && !options.quiet)
    std::fprintf(stderr, "hlpm: %zu checkpoints in %.3f s (%.2f%% of the run's wall time) -> %s\n",
                 run.checkpoints.count, run.checkpoints.seconds, wall > 0 ? 100.0 * run.checkpoints.seconds / wall : 0.0,
                 (dir / "checkpoint.h5").string().c_str());
  if (snapshots_ms > 0 && !options.quiet)
    std::fprintf(stderr, "hlpm: %zu snapshots in %.3f s (%.2f%% of the run's wall time), %.1f MB -> %s\n",
                 run.snapshots.count, run.snapshots.seconds, wall > 0 ? 100.0 * run.snapshots.seconds / wall : 0.0,
                 static_cast<double>(run.snapshots.bytes) / 1e6, (dir / "snapshots.h5").string().c_str());
  if (!run.summary_error.empty()) {
    std::cerr << "hlpm: " << run.summary_error << "\n";
    return kExitSimulationFailed;
  }
  if (!options.quiet) std::cerr << "hlpm: " << run.facts.status << ": " << dir.string() << "\n";
  return rc;
}

}  // namespace

int run_command(const RunOptions& given) {
  // Past a file-size limit a write fails with EFBIG and is reported, instead of killing the
  // run; from the first file on (scene.toml).
  std::signal(SIGXFSZ, SIG_IGN);
  RunOptions options = given;
  std::optional<Archive> resume;
  CheckpointHeader resumed;
  if (!options.resume.empty())
    if (const int rc = open_resume(options, resume, resumed)) return rc;

  Scene scene;
  Assembly assembly;
  if (const int rc = load_scenes(options.scene, [&] {
        scene = load_scene(resolve_scene(options.scene));
        if (options.precision) scene.time.precision = *options.precision;
        assembly = assemble(scene);
      }))
    return rc;
  const std::string hash = scene_hash(scene.source_text);
  if (resume && hash != resumed.scene_hash) {
    std::cerr << "hlpm: " << options.scene << ": the scene changed since the run in " << options.resume
              << " started (scene hash " << hash << ", the checkpoint's " << resumed.scene_hash
              << "); a resumed run must continue the same scene: start a new run instead\n";
    return kExitBadInput;
  }
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const int threads = omp_get_max_threads();
  const int threads_run = threads_used(assembly.simulation->state().size());

  const fs::path dir = options.out.empty() ? fs::path("out") / scene.name : fs::path(options.out);
  std::optional<render::FrameOptions> frames;
  try {
    frames = frame_options(scene, options, dir, assembly);
  } catch (const std::exception& e) {
    std::cerr << "hlpm: " << e.what() << "\n";
    return kExitBadInput;
  }
  const double snapshots_ms = options.snapshots_every_ms.value_or(scene.output.snapshots_every_ms);
  const double checkpoint_ms = options.checkpoint_every_ms.value_or(scene.output.checkpoint_every_ms);
  if (!resume) {
    try {
      prepare_run_directory(dir, options.force);
      write_file_atomically(dir / "scene.toml", scene.source_text);
    } catch (const std::exception& e) {
      std::cerr << "hlpm: " << e.what() << "\n";
      // A directory this run made and could not write into is not left behind, empty.
      std::error_code ec;
      if (fs::is_directory(dir, ec) && fs::is_empty(dir, ec)) fs::remove(dir, ec);
      return kExitBadInput;
    }
  }

  const Simulation& sim = *assembly.simulation;
  if (!options.quiet) {
    std::cerr << "hlpm: " << scene.name << ": " << sim.body().particle_count << " particles, " << sim.body().bond_count
              << " bonds, dt = " << sim.time_step() << " s, " << threads_run << " thread(s) -> " << dir.string() << "\n";
    if (resume)
      std::cerr << "hlpm: resuming at step " << resumed.step << " (t = " << resumed.time * 1e3 << " ms)\n";
  }

  RunRequest request;
  request.dir = dir;
  request.snapshots_every_ms = snapshots_ms;
  request.checkpoints = true;
  request.checkpoint_every_ms = checkpoint_ms;
  request.checkpoint_header.scene_hash = hash;
  request.checkpoint_header.scene_path = resume ? resumed.scene_path : fs::absolute(scene.source_path).string();
  request.checkpoint_header.options_json = options_json(options);
  request.frames = frames;
  request.resume = resume ? &*resume : nullptr;
  request.stop_requested = &stop_requested();
  request.threads = threads;
  Progress progress(assembly.control.end_time, sim.body().particle_count, options.quiet);
  request.observers.push_back(&progress);

  install_stop_handlers();
  const RunOutcome run = run_scene(scene, assembly, request);
  if (!run.resume_mismatch.empty()) {
    std::cerr << "\nhlpm: " << options.resume << ": " << run.resume_mismatch << "\n";
    return kExitBadInput;
  }
  return report_outcome(run, options, dir, frames.has_value(), snapshots_ms, progress);
}

}  // namespace hlpm::cli
