#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "core/units.hpp"
#include "io/run_directory.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"
#include "cli/stop_signal.hpp"
#include "study/study.hpp"

namespace hlpm::cli {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// How far a run has come, for the study's own progress line when runs go side by side.
class ShareDone final : public RunObserver {
 public:
  ShareDone(std::atomic<double>& share, double end_time_s) : share_(share), end_(end_time_s) {}
  void on_sample(const Sample& s, const Simulation&) override { share_.store(std::min(1.0, s.time / end_)); }

 private:
  std::atomic<double>& share_;
  double end_;
};

// The study's runs, `jobs` at a time, the largest (in particle-steps) first, each on `threads`
// threads; the results in the plan's order, the same whatever the order they ran in (a run's
// outputs do not depend on its thread count or on other runs). With one job a run shows its
// own progress; with more, the study prints a line every 10 s.
class StudyRuns {
 public:
  StudyRuns(const std::vector<study::Case>& cases, const std::vector<double>& predicted,
            const std::vector<std::size_t>& particles, const fs::path& dir, bool quiet)
      : cases_(cases), predicted_(predicted), particles_(particles), dir_(dir), quiet_(quiet),
        share_(cases.size()), results_(cases.size()) {
    for (std::size_t i = 0; i < cases.size(); ++i) order_.push_back(i);
    std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return predicted[a] > predicted[b]; });
    for (double p : predicted) total_ += p;
  }

  // Runs every case unless stopped; false with the message when a run threw (an output that
  // could not be written).
  bool run(int jobs, int threads, std::string& error) {
    start_ = Clock::now();
    if (jobs == 1) {
      work(threads, true);
    } else {
      std::vector<std::thread> lanes;
      for (int j = 0; j < jobs; ++j) lanes.emplace_back([this, threads] { work(threads, false); });
      std::unique_lock lock(mutex_);
      while (!changed_.wait_for(lock, std::chrono::seconds(10), [&] { return lanes_done_ == jobs; }))
        if (!quiet_) print_share();
      lock.unlock();
      for (std::thread& t : lanes) t.join();
    }
    error = error_;
    return error_.empty();
  }

  std::vector<study::CaseResult> results() const {
    std::vector<study::CaseResult> out;
    for (const auto& r : results_)
      if (r) out.push_back(*r);
    return out;
  }
  bool complete() const { return std::all_of(results_.begin(), results_.end(), [](const auto& r) { return r.has_value(); }); }
  double runs_seconds() const { return runs_seconds_; }

 private:
  void work(int threads, bool own_progress) {
    omp_set_num_threads(threads);
    for (;;) {
      std::size_t i = 0;
      {
        std::lock_guard lock(mutex_);
        if (next_ == order_.size() || !error_.empty() || stop_requested().load()) break;
        i = order_[next_++];
        if (!quiet_) print_start(i);
      }
      const study::Case& c = cases_[i];
      const double end = c.scene.time.end_ms * units::s_per_ms;
      Progress progress(end, particles_[i], quiet_ || !own_progress);
      ShareDone share(share_[i], end);
      RunObserver* watcher = own_progress ? static_cast<RunObserver*>(&progress) : &share;
      std::optional<study::CaseResult> r;
      std::string failed;
      try {
        r = study::run_case(c, dir_ / "runs" / c.id, watcher, &stop_requested());
      } catch (const std::exception& e) {
        failed = c.id + ": " + e.what();
      }
      progress.finish();
      std::lock_guard lock(mutex_);
      if (!failed.empty()) {
        if (error_.empty()) error_ = failed;
        break;
      }
      if (stop_requested().load()) break;  // an interrupted run is not a result
      done_ += predicted_[i];
      runs_seconds_ += r->wall_s;
      if (!quiet_) print_end(i, *r);
      if (!r->failure.empty()) std::fprintf(stderr, "hlpm: %s: simulation failed: %s\n", c.id.c_str(), r->failure.c_str());
      results_[i] = std::move(r);
    }
    std::lock_guard lock(mutex_);
    ++lanes_done_;
    changed_.notify_all();
  }

  void print_start(std::size_t i) const {
    const study::Case& c = cases_[i];
    std::fprintf(stderr, "hlpm: [%zu/%zu] %s: %s axis, step fraction %g, %s precision, r0 = %g cm, %zu particles, %.3g particle-steps%s\n",
                 i + 1, cases_.size(), c.id.c_str(), c.axis.c_str(), c.step_fraction, precision_name(c.precision),
                 c.spacing_cm, particles_[i], predicted_[i], c.reference ? " (reference)" : "");
    const double wall = seconds_since(start_);
    if (wall > 0 && done_ > 0)
      std::fprintf(stderr, "hlpm: study ETA %.0f s at the %.3g particle-steps/s so far\n", (total_ - done_) / (done_ / wall),
                   done_ / wall);
  }

  void print_end(std::size_t i, const study::CaseResult& r) const {
    std::fprintf(stderr, "hlpm: [%zu/%zu] %s %s in %.2f s, %lld steps, %zu broken bonds\n", i + 1, cases_.size(),
                 cases_[i].id.c_str(), r.status.c_str(), r.wall_s, static_cast<long long>(r.steps), r.broken_bonds);
  }

  // Under mutex_: the share of the particle-steps done (finished runs and the running ones'
  // share), and the ETA at the rate so far.
  void print_share() const {
    double done = done_;
    int running = 0;
    for (std::size_t k = 0; k < next_; ++k) {
      const std::size_t i = order_[k];
      if (results_[i]) continue;
      done += share_[i].load() * predicted_[i];
      ++running;
    }
    const double wall = seconds_since(start_);
    std::fprintf(stderr, "hlpm: study %.0f%% done after %.0f s, %d run(s) going, ETA %.0f s\n", 100 * done / total_, wall,
                 running, done > 0 ? wall * (total_ - done) / done : 0.0);
  }

  const std::vector<study::Case>& cases_;
  const std::vector<double>& predicted_;
  const std::vector<std::size_t>& particles_;
  fs::path dir_;
  bool quiet_;
  std::vector<std::size_t> order_;  // largest first
  double total_ = 0;
  Clock::time_point start_;
  std::vector<std::atomic<double>> share_;  // of each run, while it runs

  std::mutex mutex_;
  std::condition_variable changed_;
  std::size_t next_ = 0;  // into order_
  int lanes_done_ = 0;
  double done_ = 0, runs_seconds_ = 0;
  std::string error_;
  std::vector<std::optional<study::CaseResult>> results_;
};

}  // namespace

int study_command(const StudyOptions& options) {
  Scene scene;
  study::StudyOptions so;
  if (!options.dt_fractions.empty()) so.dt_fractions = options.dt_fractions;
  if (!options.refinements.empty()) so.refinements = options.refinements;
  so.end_ms = options.end_ms;
  so.tip_times_ms = options.tip_times_ms;
  for (const auto& join : kCrackJoinNames)
    if (options.crack_join == join.name) so.crack_join = join.value;
  if (!options.precisions.empty()) {
    const auto has = [&](const char* p) {
      return std::find(options.precisions.begin(), options.precisions.end(), p) != options.precisions.end();
    };
    if (!has("double")) {
      std::cerr << "hlpm: --precision: double must be in the list: it is the reference of every axis\n";
      return kExitBadInput;
    }
    so.single_precision = has("single");
  }

  std::vector<study::Case> cases;
  std::vector<std::string> notes;
  std::vector<double> predicted;  // particle-steps of each run, from its first step
  std::vector<std::size_t> particles;
  if (const int rc = load_scenes(options.scene, [&] {
        scene = load_scene(resolve_scene(options.scene));
        cases = study::plan(scene, so, &notes);
        // Every run of the grid is assembled once before anything is written, so a scene that
        // cannot be refined stops here.
        for (const study::Case& c : cases) {
          const Assembly a = assemble(c.scene);
          particles.push_back(a.simulation->body().particle_count);
          predicted.push_back(static_cast<double>(particles.back()) * c.scene.time.end_ms * units::s_per_ms /
                              a.simulation->time_step());
        }
      }))
    return rc;
  const int jobs = std::max(1, options.jobs);
  const int threads = options.threads > 0 ? options.threads : std::max(1, omp_get_max_threads() / jobs);

  const fs::path dir = options.out.empty() ? fs::path("out") / "study" / scene.name : fs::path(options.out);
  try {
    prepare_run_directory(dir, options.force);
    write_file_atomically(dir / "scene.toml", scene.source_text);
    for (const study::Case& c : cases) fs::create_directories(dir / "runs" / c.id);
  } catch (const std::exception& e) {
    std::cerr << "hlpm: " << e.what() << "\n";
    return kExitBadInput;
  }

  double total = 0;
  for (double p : predicted) total += p;
  if (!options.quiet) {
    std::fprintf(stderr, "hlpm: study of %s: %zu runs, %.3g particle-steps in all (%d at a time, %d thread(s) each) -> %s\n",
                 scene.name.c_str(), cases.size(), total, jobs, threads, dir.string().c_str());
    for (const std::string& n : notes) std::fprintf(stderr, "hlpm: note: %s\n", n.c_str());
  }

  install_stop_handlers();
  const auto start = Clock::now();
  StudyRuns runs(cases, predicted, particles, dir, options.quiet);
  std::string error;
  if (!runs.run(jobs, threads, error)) {
    std::cerr << "\nhlpm: " << error << "\n";
    return kExitSimulationFailed;
  }
  if (stop_requested().load() || !runs.complete()) {
    std::cerr << "hlpm: study interrupted; the runs so far are in " << (dir / "runs").string() << "\n";
    return stop_exit_code();
  }
  const std::vector<study::CaseResult> results = runs.results();

  std::string plots;
  try {
    plots = study::write_study(dir, scene, so, cases, results, notes);
  } catch (const std::exception& e) {
    std::cerr << "hlpm: " << e.what() << "\n";
    return kExitSimulationFailed;
  }
  if (!options.quiet)
    std::fprintf(stderr, "hlpm: study written (%s; %.1f s of runs in %.1f s of wall time, %d at a time): %s\n", plots.c_str(),
                 runs.runs_seconds(), seconds_since(start), jobs, (dir / "study.md").string().c_str());
  for (const study::CaseResult& r : results)
    if (r.status != "completed") return kExitSimulationFailed;
  return kExitOk;
}

}  // namespace hlpm::cli
