#include "run/run_service.hpp"

#include <chrono>
#include <exception>
#include <memory>

#include "core/parallel.hpp"
#include "io/break_recorder.hpp"
#include "io/crack_list.hpp"
#include "io/hole_list.hpp"
#include "io/indenter_recorder.hpp"
#include "io/load_recorder.hpp"
#include "io/run_directory.hpp"
#include "io/snapshot_writer.hpp"

namespace hlpm {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// DIR/checkpoint.h5, replaced whole at each checkpoint; the state at a failure goes to
// DIR/checkpoint_failed.h5 instead, for inspection, and leaves the last good one in place.
class FileCheckpoints final : public CheckpointSink {
 public:
  FileCheckpoints(fs::path dir, CheckpointHeader header) : dir_(std::move(dir)), header_(std::move(header)) {}
  void write(const Archive& a) override {
    const auto start = Clock::now();
    CheckpointHeader h = header_;
    h.time = a.get_double("state/time");
    h.step = a.get_int("state/step");
    write_checkpoint(dir_ / (a.has("failed") ? "checkpoint_failed.h5" : "checkpoint.h5"), a, h);
    ++cost_.count;
    cost_.seconds += seconds_since(start);
  }
  const OutputCost& cost() const { return cost_; }

 private:
  fs::path dir_;
  CheckpointHeader header_;
  OutputCost cost_;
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

// The scene's hole fields as placed, for holes.csv.
std::vector<PlacedField> placed_fields(const Scene& scene) {
  std::vector<PlacedField> out;
  for (const HoleFieldSpec& f : scene.hole_fields) out.push_back({f.material, f.placed});
  return out;
}

// summary.json's hole_fields: each field's circles and their area over its box's.
nlohmann::ordered_json hole_fields_json(const Scene& scene) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < scene.hole_fields.size(); ++i) {
    const HoleFieldSpec& f = scene.hole_fields[i];
    double area = 0;
    for (const Circle& c : f.placed) area += 3.14159265358979323846 * c.radius * c.radius;
    const double box = (f.box_cm[1] - f.box_cm[0]) * (f.box_cm[3] - f.box_cm[2]);
    j[std::to_string(i)] = {{"circles", f.placed.size()}, {"area_fraction", area / box}};
  }
  return j;
}

RunFacts facts_of(const Scene& scene, const Assembly& assembly, int threads) {
  const Simulation& sim = *assembly.simulation;
  RunFacts f;
  f.scene_name = scene.name;
  f.particles = sim.body().particle_count;
  f.bonds = sim.body().bond_count;
  f.dt = sim.time_step();
  f.stable_dt = assembly.stable_time_step;
  f.step_fraction = scene.time.step_fraction;
  f.precision = precision_name(scene.time.precision);
  // What the loops ran on, not what was asked for: a small lattice runs on one thread.
  f.threads = runs_in_parallel(sim.state().size()) ? threads : 1;
  f.effects = assembly.effect_names;
  f.crack_join = crack_join_name(scene.crack.join);
  f.wave_speeds = body_wave_speeds(sim.body());
  return f;
}

// The scene's striker, if it has one.
const RigidIndenter* find_indenter(const Simulation& sim) {
  for (const auto& e : sim.effects())
    if (const auto* indenter = dynamic_cast<const RigidIndenter*>(e.get())) return indenter;
  return nullptr;
}

// The recorders of features only some scenes have: load_displacement.csv for a
// displacement-controlled load (docs/model.md 4), indenter.csv for a striker (4.1).
struct FeatureRecorders {
  std::unique_ptr<LoadRecorder> load;
  std::unique_ptr<IndenterRecorder> indenter;
  std::unique_ptr<BreakRecorder> breaks;

  void open(const fs::path& dir, const Scene& scene, const Assembly& assembly, const Archive* from,
            ObserverList& observers) {
    const Simulation& sim = *assembly.simulation;
    if (assembly.load) {
      load = std::make_unique<LoadRecorder>(dir, sim, *assembly.load, assembly.material_names, from);
      observers.add(*load);
    }
    if (const RigidIndenter* striker = find_indenter(sim)) {
      indenter = std::make_unique<IndenterRecorder>(dir, *striker, from);
      observers.add(*indenter);
    }
    if (scene.output.breaks) {
      breaks = std::make_unique<BreakRecorder>(dir, from);
      observers.add(*breaks);
    }
  }
  // Each closed even when one before it fails; the first failure goes on to the caller.
  void close() {
    std::exception_ptr failed;
    auto attempt = [&failed](auto&& close_one) {
      try {
        close_one();
      } catch (const std::exception&) {
        if (!failed) failed = std::current_exception();
      }
    };
    attempt([&] { if (load) load->close(); });
    attempt([&] { if (indenter) indenter->close(); });
    attempt([&] { if (breaks) breaks->close(); });
    if (failed) std::rethrow_exception(failed);
  }
  void add_to_summary(nlohmann::ordered_json& json) const {
    if (load) load->add_to_summary(json);
    if (indenter) indenter->add_to_summary(json);
  }
};

}  // namespace

RunOutcome run_scene(const Scene& scene, Assembly& assembly, const RunRequest& request) {
  Simulation& sim = *assembly.simulation;
  const fs::path& dir = request.dir;
  RunOutcome out;
  out.facts = facts_of(scene, assembly, request.threads);
  RunFacts& facts = out.facts;
  FileCheckpoints checkpoints(dir, request.checkpoint_header);

  std::unique_ptr<RunRecorder> recorder;
  FeatureRecorders features;
  std::unique_ptr<SnapshotWriter> snapshots;
  std::unique_ptr<render::FrameRecorder> frame_recorder;
  const Archive* from = request.resume;
  RunSummary& summary = out.summary;
  const auto start = Clock::now();
  try {
    recorder = std::make_unique<RunRecorder>(dir, from);
    if (!scene.hole_fields.empty()) write_holes_csv(dir / "holes.csv", placed_fields(scene));
    ObserverList observers;
    observers.add(*recorder);
    for (RunObserver* o : request.observers) observers.add(*o);
    features.open(dir, scene, assembly, from, observers);
    if (request.snapshots_every_ms > 0) {
      snapshots = std::make_unique<SnapshotWriter>(dir, sim, request.snapshots_every_ms * 1e-3, scene.name, from);
      observers.add(*snapshots);
    }
    // The renderer module and its GL context exist only when frames are asked for.
    if (request.frames) {
      frame_recorder = std::make_unique<render::FrameRecorder>(*request.frames, sim, from);
      observers.add(*frame_recorder);
    }
    RunExtras extras;
    extras.stop_requested = request.stop_requested;
    extras.checkpoints = request.checkpoints ? &checkpoints : nullptr;
    extras.checkpoint_interval = request.checkpoint_every_ms * 1e-3;
    extras.resume = from;
    const auto loop_start = Clock::now();
    summary = run(sim, *assembly.tracker, assembly.control, observers, extras);
    out.loop_seconds = seconds_since(loop_start);
    if (frame_recorder) frame_recorder->finish(sim);
    if (!summary.failure.empty()) {
      facts.status = "failed";
      facts.failure = summary.failure;
    } else if (request.stop_requested && request.stop_requested->load()) {
      facts.status = "interrupted";
    } else {
      facts.status = "completed";
    }
    recorder->close();
    features.close();
    if (snapshots) snapshots->close();
    write_cracks_csv(dir / "cracks.csv", assembly.tracker->cracks(), assembly.material_names);
  } catch (const Archive::Mismatch& e) {
    out.resume_mismatch = e.what();
    return out;
  } catch (const std::exception& e) {
    // An output that cannot be written (a full disk, a file-size limit): the run stops there.
    out.output_failed = true;
    facts.status = "failed";
    facts.failure = e.what();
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
    quietly([&] { features.close(); });
    if (snapshots) quietly([&] { snapshots->close(); });
  }
  facts.wall_time_s = seconds_since(start);
  if (frame_recorder) {
    out.frames = {frame_recorder->frames(), frame_recorder->seconds(), 0};
    out.frames_dir = frame_recorder->directory();
  }
  out.checkpoints = checkpoints.cost();
  if (snapshots) out.snapshots = {snapshots->snapshots(), snapshots->seconds(), snapshots->file_bytes()};
  if (recorder && recorder->has_sample()) out.last = recorder->last();
  if (features.load) out.peak_load = features.load->peak_load();
  facts.peak_rss_mb = peak_rss_mb();
  try {
    const Sample* last = recorder && recorder->has_sample() ? &recorder->last() : nullptr;
    nlohmann::ordered_json json = summary_json(summary, facts, last);
    if (!scene.hole_fields.empty()) json["hole_fields"] = hole_fields_json(scene);
    if (request.amend_summary) request.amend_summary(json);
    features.add_to_summary(json);
    write_file_atomically(dir / "summary.json", json.dump(2) + "\n");
  } catch (const std::exception& e) {
    out.summary_error = e.what();
  }
  return out;
}

}  // namespace hlpm
