// make bench: micro benchmarks (Google Benchmark) of the bond forces of each kind, the integrator,
// the crack tracker, the renderer and PNG writing, and whole runs timed by wall clock (the best
// of three), all into one CSV: case, particles, threads, steps, wall_s, particle_steps_per_s.
// Wall-clock timings on a shared machine are noisy: compare ratios measured in one run.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <ctime>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <string>
#include <tuple>
#include <vector>
#include <unistd.h>

#include "core/angular_springs.hpp"
#include "core/axial_bonds.hpp"
#include "core/crack_tracker.hpp"
#include "core/run_loop.hpp"
#include "io/checkpoint_file.hpp"
#include "io/run_recorder.hpp"
#include "io/snapshot_writer.hpp"
#include "render/atomic_file.hpp"
#include "render/frame_renderer.hpp"
#include "render/frame_png.hpp"
#include "render/png_io.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"

using namespace hlpm;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

struct Result {
  std::string name;
  std::size_t particles;
  int threads;
  std::int64_t steps;
  double wall_s;
  std::size_t broken = 0;  // bonds broken by the end of a whole run
  double cpu_s = 0;        // the process's CPU time over the same span (whole runs)
  std::size_t bytes = 0;   // the file a case writes (frames)
};

std::string experiment_text(const std::string& name) {
  std::ifstream in(std::string(HLPM_SOURCE_DIR) + "/experiments/" + name + ".toml");
  if (!in) throw std::runtime_error("bench: no experiment " + name);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string plate_text() { return experiment_text("notched_plate_brittle"); }

Scene experiment(const std::string& name) { return parse_scene(experiment_text(name), name + ".toml"); }

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("bench: scene lacks '" + from + "'");
  return text.replace(at, from.size(), to);
}

// The brittle plate scaled to about n particles (x and rows grown), intact for the bench's steps.
Scene lattice_scene(double particles) {
  const double rows = std::round(std::sqrt(particles / 3.0));
  const double length = std::round(particles / rows) * 0.2;
  std::string t = plate_text();
  // Half a spacing past the last column, as the plate's own region: odd rows keep their last particle.
  t = replace(t, "x_cm = [0.0, 64.1]", "x_cm = [0.0, " + std::to_string(length + 0.1) + "]");
  t = replace(t, "rows = [0, 20]", "rows = [0, " + std::to_string(static_cast<long>(rows) - 1) + "]");
  t = replace(t, "tip_reaches_x_cm = 63.0", "tip_reaches_x_cm = " + std::to_string(length - 1));
  return parse_scene(t, "lattice.toml");
}

// A whole run with tracking and the CSV outputs on, as `hlpm run` does it.
// With snapshots_ms > 0, snapshots.h5 is written too at that interval, as `hlpm run` does.
Result whole_run(const std::string& name, Scene scene, int threads, double end_ms, double snapshots_ms = 0) {
  scene.time.end_ms = end_ms;
  omp_set_num_threads(threads);
  Assembly a = assemble(scene);
  const fs::path dir = fs::temp_directory_path() / ("hlpm-bench-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunRecorder recorder(dir);
  std::unique_ptr<SnapshotWriter> snapshots;
  struct Both final : RunObserver {
    RunObserver* a = nullptr;
    RunObserver* b = nullptr;
    void on_sample(const Sample& s, const Simulation& sim) override {
      a->on_sample(s, sim);
      if (b) b->on_sample(s, sim);
    }
    void on_breaks(const std::vector<BreakEvent>& e, const Simulation& sim) override {
      a->on_breaks(e, sim);
      if (b) b->on_breaks(e, sim);
    }
  } observers;
  observers.a = &recorder;
  if (snapshots_ms > 0) {
    snapshots = std::make_unique<SnapshotWriter>(dir, *a.simulation, snapshots_ms * 1e-3, name);
    observers.b = snapshots.get();
  }
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  const RunSummary s = run(*a.simulation, *a.tracker, a.control, observers);
  if (snapshots) snapshots->close();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  recorder.close();
  fs::remove_all(dir);
  if (!s.failure.empty()) throw std::runtime_error(name + ": " + s.failure);
  return {name, a.simulation->body().particle_count, threads, s.steps, wall, a.simulation->broken_bonds(), cpu};
}

// The bond kernel alone: force evaluation of the axial bonds, nothing else.
Result bond_kernel(const std::string& name, const Scene& scene, int threads, int steps) {
  omp_set_num_threads(threads);
  Assembly a = assemble(scene);
  Simulation& sim = *a.simulation;
  std::vector<BreakEvent> breaks;
  ForceContext ctx{sim.state(), breaks};
  Effect& bonds = *sim.effects().front();
  bonds.add_forces(ctx);
  const auto t0 = Clock::now();
  for (int k = 0; k < steps; ++k) bonds.add_forces(ctx);
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  return {name, sim.body().particle_count, threads, steps, wall};
}


// The bare streamed kernel of the same bonds: the plate's LJ (7,14) force of every bond, each
// row's three directions at their fixed partner offsets, added to both ends' forces; no
// intact mask, no break or compression test, no fixed summation order, no integrator. What
// the machine gives for the arithmetic and the memory traffic of the bond forces alone: the
// yardstick the plate's kernel, step and run are quoted against.
// With T = float, the same arithmetic in single precision on the same double positions: the
// yardstick of the single-precision runs.
template <class T = double>
Result bare_kernel(const std::string& name, const Scene& scene, int steps) {
  Assembly a = assemble(scene);
  const Simulation& sim = *a.simulation;
  const TriangularLattice& lat = sim.body().lattice;
  const auto& lj = sim.body().materials.front().law.get<LennardJonesLaw>();
  const T G = static_cast<T>(lj.G), H = static_cast<T>(lj.H);
  std::vector<double> x = sim.state().x, y = sim.state().y;
  std::vector<T> fx(x.size()), fy(x.size());
  auto sweep = [&] {
    std::fill(fx.begin(), fx.end(), T(0));
    std::fill(fy.begin(), fy.end(), T(0));
    for (int j = 0; j < lat.ny; ++j)
      for (int d = 0; d < kDirections; ++d) {
        const auto dir = static_cast<BondDirection>(d);
        const auto [first, last] = lat.valid_columns(dir, j);
        const std::size_t k0 = lat.index(first, j);
        const std::ptrdiff_t off = lat.partner_offset(dir, j);
        const double* __restrict px = x.data() + k0;
        const double* __restrict py = y.data() + k0;
        T* __restrict gx = fx.data() + k0;
        T* __restrict gy = fy.data() + k0;
        for (int i = 0; i < last - first; ++i) {
          const T dx = static_cast<T>(px[i + off] - px[i]), dy = static_cast<T>(py[i + off] - py[i]);
          const T inv = T(1) / std::sqrt(dx * dx + dy * dy);
          const T i2 = inv * inv, i7 = i2 * i2 * i2 * inv;
          const T f = (-G * i7 + H * i7 * i7) * inv;
          gx[i] -= f * dx;
          gy[i] -= f * dy;
          gx[i + off] += f * dx;
          gy[i + off] += f * dy;
        }
      }
  };
  sweep();
  const auto t0 = Clock::now();
  for (int k = 0; k < steps; ++k) {
    sweep();
    benchmark::DoNotOptimize(fx.data());
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  return {name, sim.body().particle_count, 1, steps, wall};
}

// ---- Micro benchmarks (Google Benchmark): one iteration is one evaluation of what is named.

// The effect of an assembled scene whose name starts with prefix.
Effect& effect_named(Simulation& sim, const std::string& prefix) {
  for (const auto& e : sim.effects())
    if (e->name().rfind(prefix, 0) == 0) return *e;
  throw std::runtime_error("bench: no effect " + prefix);
}

// One effect's forces on the scene's reference state: the bond kernels of each kind.
void effect_forces(benchmark::State& state, const std::string& scene_name, const std::string& prefix) {
  omp_set_num_threads(1);
  Assembly a = assemble(experiment(scene_name));
  Simulation& sim = *a.simulation;
  std::vector<BreakEvent> breaks;
  ForceContext ctx{sim.state(), breaks, sim.time_step()};
  Effect& e = effect_named(sim, prefix);
  for (auto _ : state) {
    e.add_forces(ctx);
    benchmark::ClobberMemory();
  }
  state.counters["particles"] = static_cast<double>(sim.body().particle_count);
  // Per evaluation: bonds for a bond effect, springs for the angular springs (items_per_second).
  std::int64_t items = 0;
  if (const auto* b = dynamic_cast<const AxialBonds*>(&e)) items = static_cast<std::int64_t>(b->intact_count());
  if (const auto* springs = dynamic_cast<const AngularSprings*>(&e)) items = static_cast<std::int64_t>(springs->intact_count());
  if (items > 0) state.SetItemsProcessed(items * static_cast<std::int64_t>(state.iterations()));
}

// The leapfrog alone: the plate's body with no effects (kick, drift, prescribed motions).
void integrator(benchmark::State& state) {
  omp_set_num_threads(1);
  Assembly a = assemble(experiment("notched_plate_brittle"));
  SimulationOptions o;
  o.time_step = a.simulation->time_step();
  Simulation sim(a.simulation->body(), std::vector<PlacedEffect>{}, a.simulation->motions(), o);
  for (auto _ : state) sim.step(false);
  state.counters["particles"] = static_cast<double>(sim.body().particle_count);
}

// A whole step of the plate (forces, leapfrog, break bookkeeping), without samples.
void plate_step(benchmark::State& state) {
  omp_set_num_threads(1);
  Assembly a = assemble(experiment("notched_plate_brittle"));
  for (auto _ : state) a.simulation->step(false);
  state.counters["particles"] = static_cast<double>(a.simulation->body().particle_count);
}

// The breaks of the brittle plate's crack (the scene to 1.9 ms), recorded once.
const std::vector<BreakEvent>& plate_breaks() {
  static const std::vector<BreakEvent> events = [] {
    struct Collect final : RunObserver {
      void on_sample(const Sample&, const Simulation&) override {}
      void on_breaks(const std::vector<BreakEvent>& b, const Simulation&) override {
        all.insert(all.end(), b.begin(), b.end());
      }
      std::vector<BreakEvent> all;
    } collect;
    omp_set_num_threads(1);
    Scene s = experiment("notched_plate_brittle");
    s.time.end_ms = 1.9;
    Assembly a = assemble(s);
    run(*a.simulation, *a.tracker, a.control, collect);
    return collect.all;
  }();
  return events;
}

// The tracker over the plate's whole crack: every break added, a reading every 10 breaks (as
// samples would ask). One iteration is the whole crack.
void tracker(benchmark::State& state) {
  Assembly a = assemble(experiment("notched_plate_brittle"));
  const std::vector<BreakEvent>& events = plate_breaks();
  const Body& body = a.simulation->body();
  for (auto _ : state) {
    CrackTracker t(body, 0.0, body.lattice.origin_y + 10.5 * body.lattice.row_pitch(), 1.0, 0.0);
    for (std::size_t i = 0; i < events.size(); ++i) {
      t.add(events[i]);
      if (i % 10 == 9) benchmark::DoNotOptimize(t.read());
    }
    benchmark::DoNotOptimize(t.read());
  }
  state.counters["particles"] = static_cast<double>(body.particle_count);
  state.counters["breaks"] = static_cast<double>(events.size());
}

// The plate's particles as a frame shows them, cracked by its recorded breaks.
render::FrameInput plate_frame(std::vector<double>& x, std::vector<double>& y, std::vector<double>& f,
                               std::vector<std::int16_t>& m) {
  Assembly a = assemble(experiment("notched_plate_brittle"));
  Simulation& sim = *a.simulation;
  const std::size_t n = sim.state().size();
  x.assign(sim.state().x.begin(), sim.state().x.end());
  y.assign(sim.state().y.begin(), sim.state().y.end());
  f.assign(n, 0.0);
  m.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    m[k] = static_cast<std::int16_t>(sim.body().material[k]);
    f[k] = sim.body().material[k] < 0 ? 0.0 : sim.fracture_density(k);
  }
  for (const BreakEvent& e : plate_breaks()) f[e.slot % n] = std::min(1.0, f[e.slot % n] + 1.0 / 6.0);
  render::FrameInput in;
  in.count = n;
  in.x = x.data();
  in.y = y.data();
  in.fracture_density = f.data();
  in.material = m.data();
  in.particle_radius = sim.body().lattice.spacing / 2;
  in.title = "bench";
  in.tip = std::array<double, 2>{20.0, 1.82};
  return in;
}

// One frame of the plate at WxH, by stage, on the calling thread (the renderer uses no other):
// drawing it (discs, text, colour bar: palette indices in memory), encoding it as an indexed PNG,
// writing the file (beside its name, then renamed), or all three. There is no read-back: the
// frame is drawn where the encoder reads it.
enum class FrameStage { Draw, Encode, Write, All };

void frame_stage(benchmark::State& state, int width, int height, FrameStage stage) {
  std::vector<double> x, y, f;
  std::vector<std::int16_t> m;
  render::FrameInput in = plate_frame(x, y, f, m);
  render::RenderSettings s;
  s.width = width;
  s.height = height;
  auto renderer = render::create_frame_renderer(s);
  std::vector<std::uint8_t> png;
  renderer->encode_frame(in, png);  // plans the layout
  const render::IndexedImage& image = renderer->render(in);
  const fs::path file = fs::temp_directory_path() / ("hlpm-bench-frame-" + std::to_string(::getpid()) + ".png");
  for (auto _ : state) {
    switch (stage) {
      case FrameStage::Draw: benchmark::DoNotOptimize(renderer->render(in)); break;
      case FrameStage::Encode: render::encode_png(image, s.png_compression, png); break;
      case FrameStage::Write: render::write_file_atomically(file, png.data(), png.size()); break;
      case FrameStage::All:
        renderer->encode_frame(in, png);
        render::write_file_atomically(file, png.data(), png.size());
        break;
    }
  }
  fs::remove(file);
  state.counters["particles"] = static_cast<double>(in.count);
  state.counters["bytes"] = static_cast<double>(png.size());
}

// One snapshot of the cracked plate per iteration into snapshots.h5 (positions, velocities,
// fracture density, material, the intact bonds' rows: a bond breaks before each, as while a
// crack runs), flushed as the run loop does it.
void snapshot_write(benchmark::State& state) {
  Assembly a = assemble(experiment("notched_plate_brittle"));
  const Simulation& sim = *a.simulation;
  const fs::path dir = fs::temp_directory_path() / ("hlpm-bench-snap-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::vector<BreakEvent>& breaks = plate_breaks();
  {
    SnapshotWriter writer(dir, sim, 1e-9, "bench");
    Sample s;
    std::size_t next = 0;
    for (auto _ : state) {
      writer.on_breaks({breaks[next++ % breaks.size()]}, sim);
      s.time += 1e-6;
      writer.on_sample(s, sim);
    }
    writer.close();
  }
  fs::remove_all(dir);
  state.counters["particles"] = static_cast<double>(sim.body().particle_count);
}

// The plate's whole state into checkpoint.h5 (temporary file, flushed to the disk, renamed).
void checkpoint_write(benchmark::State& state) {
  Assembly a = assemble(experiment("notched_plate_brittle"));
  Archive archive;
  a.simulation->save(archive);
  a.tracker->save(archive);
  const fs::path dir = fs::temp_directory_path() / ("hlpm-bench-ckpt-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const CheckpointHeader header{"0", "bench", "{}", 0.0, 0};
  for (auto _ : state) write_checkpoint(dir / "checkpoint.h5", archive, header);
  fs::remove_all(dir);
  state.counters["particles"] = static_cast<double>(a.simulation->body().particle_count);
}

void register_micro_benchmarks() {
  auto unit = benchmark::kMicrosecond;
  benchmark::RegisterBenchmark("bonds_lennard_jones", effect_forces, "notched_plate_brittle", "lennard_jones_bonds")->Unit(unit);
  benchmark::RegisterBenchmark("bonds_linear_brittle", effect_forces, "beam_bare", "linear_bonds")->Unit(unit);
  benchmark::RegisterBenchmark("bonds_interface", effect_forces, "beam_retrofit_top", "interface_bonds")->Unit(unit);
  benchmark::RegisterBenchmark("angular_springs", effect_forces, "beam_bare_nu020", "angular_springs")->Unit(unit);
  benchmark::RegisterBenchmark("contact", effect_forces, "beam_bare", "contact")->Unit(unit);
  benchmark::RegisterBenchmark("integrator_leapfrog", integrator)->Unit(unit);
  benchmark::RegisterBenchmark("plate_step", plate_step)->Unit(unit);
  benchmark::RegisterBenchmark("tracker_plate_crack", tracker)->Unit(unit);
  for (const auto& [size, w, h] : {std::tuple{"720p", 1280, 720}, std::tuple{"1080p", 1920, 1080}}) {
    const std::string at = std::string("_") + size;
    benchmark::RegisterBenchmark(("frame_draw" + at).c_str(), frame_stage, w, h, FrameStage::Draw)->Unit(unit);
    benchmark::RegisterBenchmark(("frame_encode" + at).c_str(), frame_stage, w, h, FrameStage::Encode)->Unit(unit);
    benchmark::RegisterBenchmark(("frame_write" + at).c_str(), frame_stage, w, h, FrameStage::Write)->Unit(unit);
    benchmark::RegisterBenchmark(("frame" + at).c_str(), frame_stage, w, h, FrameStage::All)->Unit(unit);
  }
  benchmark::RegisterBenchmark("snapshot_write_plate", snapshot_write)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("checkpoint_write_plate", checkpoint_write)->Unit(benchmark::kMillisecond);
}

// Prints as Google Benchmark does and keeps each case for bench.csv.
class CsvCollector final : public benchmark::ConsoleReporter {
 public:
  CsvCollector() : ConsoleReporter(OO_Tabular) {}  // no colour codes in logs
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred || r.run_type != Run::RT_Iteration) continue;
      const auto counter = [&](const char* name) {
        const auto c = r.counters.find(name);
        return c == r.counters.end() ? std::size_t{0} : static_cast<std::size_t>(c->second.value);
      };
      results.push_back({r.benchmark_name(), counter("particles"), 1, static_cast<std::int64_t>(r.iterations),
                         r.real_accumulated_time, 0, r.cpu_accumulated_time, counter("bytes")});
    }
  }
  std::vector<Result> results;
};

}  // namespace

// hlpm_bench [CSV] [Google Benchmark flags, e.g. --benchmark_filter=bonds]
int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const fs::path out = argc > 1 ? fs::path(argv[1]) : fs::path("out/bench/bench.csv");
  fs::create_directories(out.parent_path());
  register_micro_benchmarks();
  CsvCollector micro;
  benchmark::RunSpecifiedBenchmarks(&micro);
  std::vector<Result> micro_results = micro.results;
  const Scene plate = parse_scene(plate_text(), "notched_plate_brittle.toml");
  // The same plate with a Weibull scatter of bond strength: the bond loop then tests each bond
  // against its own break length (docs/model.md 3.6).
  const Scene plate_scatter = parse_scene(
      replace(plate_text(), "[[region]]",
              "[material.disorder]\ndistribution = \"weibull\"\nmodulus = 10\nseed = 1\n\n[[region]]"),
      "notched_plate_brittle_scatter.toml");
  std::vector<Result> results = micro_results;
  // Whole runs: the best of three repetitions: on a shared machine the fastest run is the one least
  // disturbed by other work; ratios are taken between bests of the same session.
  auto best_of_3 = [](auto measure) {
    Result best = measure();
    for (int i = 0; i < 2; ++i) {
      const Result r = measure();
      if (r.wall_s < best.wall_s) best = r;
    }
    return best;
  };
  auto report = [&](const Result& r) {
    results.push_back(r);
    std::printf("%-28s %9zu particles  %d thread(s)  %8lld steps  %8.3f s  %8.1f M particle-steps/s", r.name.c_str(),
                r.particles, r.threads, static_cast<long long>(r.steps), r.wall_s,
                static_cast<double>(r.particles) * static_cast<double>(r.steps) / r.wall_s / 1e6);
    // On a loaded machine the CPU time of a one-thread run is the steadier measure.
    if (r.cpu_s > 0)
      std::printf("  (CPU %.3f s: %.1f M/s)", r.cpu_s,
                  static_cast<double>(r.particles) * static_cast<double>(r.steps) / r.cpu_s / 1e6);
    std::printf("\n");
    std::fflush(stdout);
  };
  // HLPM_BENCH_RUNS=prefix,prefix,... runs only the whole-run cases whose names start so (name$: that
  // name alone).
  const std::string only = std::getenv("HLPM_BENCH_RUNS") ? std::getenv("HLPM_BENCH_RUNS") : "";
  auto wanted = [&](const std::string& name) {
    if (only.empty()) return true;
    std::istringstream list(only);
    std::string prefix;
    while (std::getline(list, prefix, ','))
      if (!prefix.empty() && prefix.back() == '$' ? name == prefix.substr(0, prefix.size() - 1) : name.rfind(prefix, 0) == 0)
        return true;
    return false;
  };
  auto maybe = [&](const std::string& name, auto measure) {
    if (wanted(name)) report(best_of_3(measure));
  };
  maybe("plate_brittle_bare_kernel", [&] { return bare_kernel("plate_brittle_bare_kernel", plate, 20000); });
  maybe("plate_brittle_bare_kernel_single",
        [&] { return bare_kernel<float>("plate_brittle_bare_kernel_single", plate, 20000); });
  // The plate with single-precision bond forces (docs/model.md 2.1).
  Scene plate_single = plate;
  plate_single.time.precision = Precision::Single;
  // HLPM_BENCH_THREADS=1 (or 2) runs the whole-run cases on that many threads only.
  const char* only_threads = std::getenv("HLPM_BENCH_THREADS");
  for (int threads : {1, 2}) {
    if (only_threads && std::atoi(only_threads) != threads) continue;
    // The plate through initiation and propagation (3 ms), tracking and CSVs on.
    maybe("plate_brittle_run", [&] { return whole_run("plate_brittle_run", plate, threads, 3.0); });
    // The same with snapshots at the scenes' default interval: their share of a run.
    maybe("plate_brittle_run_snapshots", [&] {
      return whole_run("plate_brittle_run_snapshots", plate, threads, 3.0, plate.output.snapshots_every_ms);
    });
    maybe("plate_brittle_run_single", [&] { return whole_run("plate_brittle_run_single", plate_single, threads, 3.0); });
    maybe("plate_brittle_bond_kernel", [&] { return bond_kernel("plate_brittle_bond_kernel", plate, threads, 20000); });
    maybe("plate_brittle_bond_kernel_single",
          [&] { return bond_kernel("plate_brittle_bond_kernel_single", plate_single, threads, 20000); });
    maybe("plate_brittle_bond_kernel_scatter",
          [&] { return bond_kernel("plate_brittle_bond_kernel_scatter", plate_scatter, threads, 20000); });
    // The bare beam with its contact on, to 1.0 ms: loaded, before its first break (checked).
    maybe("beam_bare_run_intact", [&] {
      Result r = whole_run("beam_bare_run_intact", experiment("beam_bare"), threads, 1.0);
      if (r.broken != 0) throw std::runtime_error("bench: beam_bare broke bonds before 1.0 ms");
      return r;
    });
    // Each beam to 3 ms, loaded, before its first break (checked): the bare beam, the two
    // retrofitted ones (three bond groups: the beam's, the layer's, the interface's) and the
    // nu = 0.2 beam (angular springs), against the plate's rate.
    for (const char* beam : {"beam_bare", "beam_retrofit_top", "beam_retrofit_bottom", "beam_bare_nu020"}) {
      const std::string name = std::string(beam) + "_run_3ms";
      maybe(name, [&] {
        Result r = whole_run(name, experiment(beam), threads, 3.0);
        if (r.broken != 0) throw std::runtime_error("bench: " + std::string(beam) + " broke bonds before 3 ms");
        return r;
      });
    }
    maybe("lattice_1e5_run", [&] { return whole_run("lattice_1e5_run", lattice_scene(1e5), threads, 0.05); });
    maybe("lattice_1e6_run", [&] { return whole_run("lattice_1e6_run", lattice_scene(1e6), threads, 0.01); });
    maybe("lattice_1e6_run_single", [&] {
      Scene s = lattice_scene(1e6);
      s.time.precision = Precision::Single;
      return whole_run("lattice_1e6_run_single", s, threads, 0.01);
    });
  }
  std::FILE* f = std::fopen(out.c_str(), "w");
  if (!f) {
    std::cerr << out << ": cannot write\n";
    return 1;
  }
  std::fprintf(f, "case,particles,threads,steps,wall_s,particle_steps_per_s,cpu_s,bytes\n");
  for (const Result& r : results)
    std::fprintf(f, "%s,%zu,%d,%lld,%.6f,%.6g,%.6f,%zu\n", r.name.c_str(), r.particles, r.threads,
                 static_cast<long long>(r.steps), r.wall_s,
                 static_cast<double>(r.particles) * static_cast<double>(r.steps) / r.wall_s, r.cpu_s, r.bytes);
  std::fclose(f);
  std::cout << "wrote " << out.string() << "\n";
  return 0;
}
