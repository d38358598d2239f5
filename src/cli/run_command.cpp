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
#include "io/run_directory.hpp"
#include "io/load_recorder.hpp"
#include "io/run_recorder.hpp"
#include "render/frame_recorder.hpp"
#include "render/video.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"

namespace hlpm::cli {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int sig) {
  g_signal = sig;
  g_stop.store(true);
}

// Fans samples out to the recorder and the progress display.
class Observers final : public RunObserver {
 public:
  Observers(RunObserver& a, RunObserver& b) : a_(a), b_(b) {}
  void on_sample(const Sample& s, const Simulation& sim) override {
    a_.on_sample(s, sim);
    b_.on_sample(s, sim);
  }
  void on_breaks(const std::vector<BreakEvent>& breaks, const Simulation& sim) override {
    a_.on_breaks(breaks, sim);
    b_.on_breaks(breaks, sim);
  }

 private:
  RunObserver& a_;
  RunObserver& b_;
};

// Frames written, their share of the run's time, and the video when asked for.
void report_frames(const render::FrameRecorder& frames, double wall_time_s, const RunOptions& options) {
  if (!options.quiet)
    std::fprintf(stderr, "hlpm: %zu frames in %.2f s (%.1f%% of the run's wall time) -> %s\n", frames.frames(),
                 frames.seconds(), wall_time_s > 0 ? 100.0 * frames.seconds() / wall_time_s : 0.0,
                 frames.directory().string().c_str());
  if (!options.video) return;
  const render::VideoResult video = render::assemble_video(frames.directory().parent_path());
  if (!options.quiet || !video.made) std::cerr << "hlpm: " << video.note << "\n";
}

}  // namespace

int run_command(const RunOptions& options) {
  Scene scene;
  Assembly assembly;
  try {
    scene = load_scene(resolve_scene(options.scene));
    assembly = assemble(scene);
  } catch (const SceneError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "hlpm: " << options.scene << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const int threads = omp_get_max_threads();

  const fs::path dir = options.out.empty() ? fs::path("out") / scene.name : fs::path(options.out);
  std::optional<render::FrameOptions> frames;
  try {
    frames = frame_options(scene, options, dir, assembly);
  } catch (const std::exception& e) {
    std::cerr << "hlpm: " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    prepare_run_directory(dir, options.force);
    write_file_atomically(dir / "scene.toml", scene.source_text);
  } catch (const std::exception& e) {
    std::cerr << "hlpm: " << e.what() << "\n";
    return kExitBadInput;
  }

  Simulation& sim = *assembly.simulation;
  RunFacts facts;
  facts.scene_name = scene.name;
  facts.particles = sim.body().particle_count;
  facts.bonds = sim.body().bond_count;
  facts.dt = sim.time_step();
  facts.stable_dt = assembly.stable_time_step;
  facts.step_fraction = scene.step_fraction;
  facts.threads = threads;
  facts.effects = assembly.effect_names;

  if (!options.quiet)
    std::cerr << "hlpm: " << scene.name << ": " << facts.particles << " particles, " << facts.bonds
              << " bonds, dt = " << facts.dt << " s, " << threads << " thread(s) -> " << dir.string() << "\n";

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  // Past a file-size limit a write fails with EFBIG and is reported, instead of killing the run.
  std::signal(SIGXFSZ, SIG_IGN);
  int rc = kExitOk;
  RunSummary summary;
  std::unique_ptr<RunRecorder> recorder;
  std::unique_ptr<LoadRecorder> load_recorder;
  std::unique_ptr<render::FrameRecorder> frame_recorder;
  const auto start = std::chrono::steady_clock::now();
  try {
    recorder = std::make_unique<RunRecorder>(dir);
    Progress progress(assembly.control.end_time, facts.particles, options.quiet);
    Observers observers(*recorder, progress);
    // load_displacement.csv only for a scene with a displacement-controlled load (SPEC 4).
    std::optional<Observers> with_load;
    if (assembly.load) {
      load_recorder = std::make_unique<LoadRecorder>(dir, sim, *assembly.load, assembly.material_names,
                                                     assembly.material_brittle);
      with_load.emplace(observers, *load_recorder);
    }
    RunObserver& base = with_load ? static_cast<RunObserver&>(*with_load) : observers;
    // The renderer module and its GL context exist only when frames are asked for.
    std::optional<Observers> with_frames;
    if (frames) {
      frame_recorder = std::make_unique<render::FrameRecorder>(*frames, sim);
      with_frames.emplace(base, *frame_recorder);
    }
    summary = run(sim, *assembly.tracker, assembly.control, with_frames ? static_cast<RunObserver&>(*with_frames) : base, &g_stop);
    if (frame_recorder) frame_recorder->finish(sim);
    if (!summary.failure.empty()) {
      facts.status = "failed";
      facts.failure = summary.failure;
      std::cerr << "\nhlpm: simulation failed: " << summary.failure << "\n";
      rc = kExitSimulationFailed;
    } else if (g_stop.load()) {
      facts.status = "interrupted";
      rc = g_signal == SIGTERM ? kExitTerminated : kExitInterrupted;
    } else {
      facts.status = "completed";
    }
    progress.finish();
    recorder->close();
    if (load_recorder) load_recorder->close();
  } catch (const std::exception& e) {
    // An output that cannot be written (a full disk, a file-size limit): the run stops there.
    std::cerr << "\nhlpm: " << e.what() << "\n";
    facts.status = "failed";
    facts.failure = e.what();
    rc = kExitSimulationFailed;
    summary.steps = sim.state().step;
    summary.end_time = recorder && recorder->has_sample() ? recorder->last().time : 0.0;
    summary.step_changes = sim.step_changes();
    summary.final_dt = sim.time_step();
  }
  facts.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (frame_recorder) report_frames(*frame_recorder, facts.wall_time_s, options);
  facts.peak_rss_mb = peak_rss_mb();
  try {
    const Sample* last = recorder && recorder->has_sample() ? &recorder->last() : nullptr;
    nlohmann::ordered_json json = summary_json(summary, facts, last);
    if (load_recorder) load_recorder->add_to_summary(json);
    write_file_atomically(dir / "summary.json", json.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::cerr << "hlpm: " << e.what() << "\n";
    return kExitSimulationFailed;
  }
  if (!options.quiet) std::cerr << "hlpm: " << facts.status << ": " << dir.string() << "\n";
  return rc;
}

}  // namespace hlpm::cli
