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
#include "io/checkpoint_file.hpp"
#include "io/run_directory.hpp"
#include "io/snapshot_writer.hpp"
#include "io/load_recorder.hpp"
#include "io/run_recorder.hpp"
#include "render/frame_recorder.hpp"
#include "render/video.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"

namespace hlpm::cli {

namespace fs = std::filesystem;

namespace {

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
}

// DIR/checkpoint.h5, replaced whole at each checkpoint; the state at a failure goes to
// DIR/checkpoint_failed.h5 instead, for inspection, and leaves the last good one in place.
class FileCheckpoints final : public CheckpointSink {
 public:
  FileCheckpoints(fs::path dir, CheckpointHeader header) : dir_(std::move(dir)), header_(std::move(header)) {}
  void write(const Archive& a) override {
    const auto start = std::chrono::steady_clock::now();
    CheckpointHeader h = header_;
    h.time = a.get_double("state/time");
    h.step = a.get_int("state/step");
    write_checkpoint(dir_ / (a.has("failed") ? "checkpoint_failed.h5" : "checkpoint.h5"), a, h);
    ++written_;
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  std::size_t written() const { return written_; }
  double seconds() const { return seconds_; }

 private:
  fs::path dir_;
  CheckpointHeader header_;
  std::size_t written_ = 0;
  double seconds_ = 0;
};

// Fans samples out to several observers, in order, and gathers their checkpoint state.
class ObserverList final : public RunObserver {
 public:
  void add(RunObserver& o) { list_.push_back(&o); }
  void on_sample(const Sample& s, const Simulation& sim) override {
    for (RunObserver* o : list_) o->on_sample(s, sim);
  }
  void on_breaks(const std::vector<BreakEvent>& breaks, const Simulation& sim) override {
    for (RunObserver* o : list_) o->on_breaks(breaks, sim);
  }
  void save(Archive& a) const override {
    for (const RunObserver* o : list_) o->save(a);
  }

 private:
  std::vector<RunObserver*> list_;
};

}  // namespace

int run_command(const RunOptions& given) {
  // Past a file-size limit a write fails with EFBIG and is reported, instead of killing the
  // run; from the first file on (scene.toml).
  std::signal(SIGXFSZ, SIG_IGN);
  RunOptions options = given;
  // --resume DIR: the checkpoint says which scene and options the run had.
  std::optional<Archive> resume;
  CheckpointHeader resumed;
  if (!options.resume.empty()) {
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
  }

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
  const std::string hash = scene_hash(scene.source_text);
  if (resume && hash != resumed.scene_hash) {
    std::cerr << "hlpm: " << options.scene << ": the scene changed since the run in " << options.resume
              << " started (scene hash " << hash << ", the checkpoint's " << resumed.scene_hash
              << "); a resumed run must continue the same scene: start a new run instead\n";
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
  const double snapshots_ms = options.snapshots_every_ms.value_or(scene.snapshots_every_ms);
  const double checkpoint_ms = options.checkpoint_every_ms.value_or(scene.checkpoint_every_ms);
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
  facts.crack_join = scene.crack_join;
  facts.wave_speeds = body_wave_speeds(sim.body());

  if (!options.quiet) {
    std::cerr << "hlpm: " << scene.name << ": " << facts.particles << " particles, " << facts.bonds
              << " bonds, dt = " << facts.dt << " s, " << threads << " thread(s) -> " << dir.string() << "\n";
    if (resume)
      std::cerr << "hlpm: resuming at step " << resumed.step << " (t = " << resumed.time * 1e3 << " ms)\n";
  }

  CheckpointHeader header;
  header.scene_hash = hash;
  header.scene_path = resume ? resumed.scene_path : fs::absolute(scene.source_path).string();
  header.options_json = options_json(options);
  FileCheckpoints checkpoints(dir, header);

  install_stop_handlers();
  int rc = kExitOk;
  RunSummary summary;
  std::unique_ptr<RunRecorder> recorder;
  std::unique_ptr<LoadRecorder> load_recorder;
  std::unique_ptr<SnapshotWriter> snapshots;
  std::unique_ptr<render::FrameRecorder> frame_recorder;
  const Archive* from = resume ? &*resume : nullptr;
  const auto start = std::chrono::steady_clock::now();
  try {
    recorder = std::make_unique<RunRecorder>(dir, from);
    Progress progress(assembly.control.end_time, facts.particles, options.quiet);
    ObserverList observers;
    observers.add(*recorder);
    observers.add(progress);
    // load_displacement.csv only for a scene with a displacement-controlled load (SPEC 4).
    if (assembly.load) {
      load_recorder = std::make_unique<LoadRecorder>(dir, sim, *assembly.load, assembly.material_names,
                                                     assembly.material_brittle, from);
      observers.add(*load_recorder);
    }
    if (snapshots_ms > 0) {
      snapshots = std::make_unique<SnapshotWriter>(dir, sim, snapshots_ms * 1e-3, scene.name, from);
      observers.add(*snapshots);
    }
    // The renderer module and its GL context exist only when frames are asked for.
    if (frames) {
      frame_recorder = std::make_unique<render::FrameRecorder>(*frames, sim, from);
      observers.add(*frame_recorder);
    }
    RunExtras extras;
    extras.stop_requested = &stop_requested();
    extras.checkpoints = &checkpoints;
    extras.checkpoint_interval = checkpoint_ms * 1e-3;
    extras.resume = from;
    summary = run(sim, *assembly.tracker, assembly.control, observers, extras);
    if (frame_recorder) frame_recorder->finish(sim);
    if (!summary.failure.empty()) {
      facts.status = "failed";
      facts.failure = summary.failure;
      std::cerr << "\nhlpm: simulation failed: " << summary.failure << "\n";
      rc = kExitSimulationFailed;
    } else if (stop_requested().load()) {
      facts.status = "interrupted";
      rc = stop_exit_code();
      if (!options.quiet)
        std::cerr << "\nhlpm: stopped; continue with: hlpm run --resume " << dir.string() << "\n";
    } else {
      facts.status = "completed";
    }
    progress.finish();
    recorder->close();
    if (load_recorder) load_recorder->close();
    if (snapshots) snapshots->close();
  } catch (const Archive::Mismatch& e) {
    std::cerr << "\nhlpm: " << options.resume << ": " << e.what() << "\n";
    return kExitBadInput;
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
    // Whatever can still be closed is closed (snapshots.xdmf for the snapshots written); an
    // output that failed is not reported twice.
    auto quietly = [](auto&& close) {
      try {
        close();
      } catch (const std::exception&) {
      }
    };
    if (recorder) quietly([&] { recorder->close(); });
    if (load_recorder) quietly([&] { load_recorder->close(); });
    if (snapshots) quietly([&] { snapshots->close(); });
  }
  facts.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (frame_recorder) report_frames(*frame_recorder, facts.wall_time_s, options);
  if (checkpoints.written() > 0 && !options.quiet)
    std::fprintf(stderr, "hlpm: %zu checkpoints in %.3f s (%.2f%% of the run's wall time) -> %s\n",
                 checkpoints.written(), checkpoints.seconds(),
                 facts.wall_time_s > 0 ? 100.0 * checkpoints.seconds() / facts.wall_time_s : 0.0,
                 (dir / "checkpoint.h5").string().c_str());
  if (snapshots && !options.quiet)
    std::fprintf(stderr, "hlpm: %zu snapshots in %.3f s (%.2f%% of the run's wall time), %.1f MB -> %s\n",
                 snapshots->snapshots(), snapshots->seconds(),
                 facts.wall_time_s > 0 ? 100.0 * snapshots->seconds() / facts.wall_time_s : 0.0,
                 static_cast<double>(snapshots->file_bytes()) / 1e6, (dir / "snapshots.h5").string().c_str());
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
