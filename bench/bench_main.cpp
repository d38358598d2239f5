// Benchmarks of whole runs and of the bond kernel: particle-steps per second, 1 and 2 threads.
// Wall-clock timings on a shared machine are noisy: compare ratios measured in one run.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <string>
#include <vector>
#include <unistd.h>

#include "core/run_loop.hpp"
#include "io/run_recorder.hpp"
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
};

std::string plate_text() {
  std::ifstream in(std::string(HLPM_SOURCE_DIR) + "/experiments/notched_plate_brittle.toml");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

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
  t = replace(t, "x_cm = [0.0, 64.0]", "x_cm = [0.0, " + std::to_string(length) + "]");
  t = replace(t, "rows = [0, 20]", "rows = [0, " + std::to_string(static_cast<long>(rows) - 1) + "]");
  t = replace(t, "tip_reaches_x_cm = 63.0", "tip_reaches_x_cm = " + std::to_string(length - 1));
  return parse_scene(t, "lattice.toml");
}

// A whole run with tracking and the CSV outputs on, as `hlpm run` does it.
Result whole_run(const std::string& name, Scene scene, int threads, double end_ms) {
  scene.end_ms = end_ms;
  omp_set_num_threads(threads);
  Assembly a = assemble(scene);
  const fs::path dir = fs::temp_directory_path() / ("hlpm-bench-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunRecorder recorder(dir);
  const auto t0 = Clock::now();
  const RunSummary s = run(*a.simulation, *a.tracker, a.control, recorder);
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  recorder.close();
  fs::remove_all(dir);
  if (!s.failure.empty()) throw std::runtime_error(name + ": " + s.failure);
  return {name, a.simulation->body().particle_count, threads, s.steps, wall};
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

}  // namespace

int main(int argc, char** argv) {
  const fs::path out = argc > 1 ? fs::path(argv[1]) : fs::path("out/bench/bench.csv");
  fs::create_directories(out.parent_path());
  const Scene plate = parse_scene(plate_text(), "notched_plate_brittle.toml");
  std::vector<Result> results;
  // The best of three repetitions: on a shared machine the fastest run is the one least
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
    std::printf("%-28s %9zu particles  %d thread(s)  %8lld steps  %8.3f s  %8.1f M particle-steps/s\n",
                r.name.c_str(), r.particles, r.threads, static_cast<long long>(r.steps), r.wall_s,
                static_cast<double>(r.particles) * static_cast<double>(r.steps) / r.wall_s / 1e6);
    std::fflush(stdout);
  };
  for (int threads : {1, 2}) {
    // The plate through initiation and propagation (3 ms), tracking and CSVs on.
    report(best_of_3([&] { return whole_run("plate_brittle_run", plate, threads, 3.0); }));
    report(best_of_3([&] { return bond_kernel("plate_brittle_bond_kernel", plate, threads, 20000); }));
    report(best_of_3([&] { return whole_run("lattice_1e5_run", lattice_scene(1e5), threads, 0.05); }));
    report(best_of_3([&] { return whole_run("lattice_1e6_run", lattice_scene(1e6), threads, 0.01); }));
  }
  std::FILE* f = std::fopen(out.c_str(), "w");
  if (!f) {
    std::cerr << out << ": cannot write\n";
    return 1;
  }
  std::fprintf(f, "case,particles,threads,steps,wall_s,particle_steps_per_s\n");
  for (const Result& r : results)
    std::fprintf(f, "%s,%zu,%d,%lld,%.6f,%.6g\n", r.name.c_str(), r.particles, r.threads,
                 static_cast<long long>(r.steps), r.wall_s,
                 static_cast<double>(r.particles) * static_cast<double>(r.steps) / r.wall_s);
  std::fclose(f);
  std::cout << "wrote " << out.string() << "\n";
  return 0;
}
