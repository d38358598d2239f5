#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "cli/commands.hpp"
#include "cli/stop_signal.hpp"
#include "io/run_directory.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"
#include "sweep/pool.hpp"
#include "sweep/sweep.hpp"

extern char** environ;

namespace hlpm::cli {

namespace fs = std::filesystem;

namespace {

// The hlpm that runs the points: this executable, by its absolute path.
std::string self_path() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("hlpm") : p.string();
}

int collect_into(const fs::path& dir, bool quiet) {
  const std::string text = read_text_file(dir / "sweep.json");
  if (text.empty()) {
    std::cerr << "hlpm sweep: " << (dir / "sweep.json").string() << ": no sweep here (unreadable or missing)\n";
    return kExitBadInput;
  }
  sweep::Plan plan;
  try {
    plan = sweep::plan_from_json(nlohmann::json::parse(text));
  } catch (const std::exception& e) {
    std::cerr << "hlpm sweep: " << (dir / "sweep.json").string() << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  std::string note;
  try {
    note = sweep::collect(dir, plan);
  } catch (const std::exception& e) {
    std::cerr << "hlpm sweep: " << e.what() << "\n";
    return kExitSimulationFailed;
  }
  if (!note.empty()) std::cerr << "hlpm sweep: " << note << "\n";
  std::map<std::string, int> counts;
  for (const auto& p : plan.points) ++counts[sweep::read_run(dir / "runs" / p.id).status];
  if (!quiet) {
    std::cerr << "hlpm sweep: " << plan.points.size() << " runs:";
    for (const auto& [s, n] : counts) std::cerr << ' ' << s << ' ' << n;
    std::cerr << " -> " << (dir / "sweep.csv").string() << ", " << (dir / "sweep.md").string() << "\n";
  }
  return kExitOk;
}

pid_t spawn(const std::vector<std::string>& argv, const fs::path& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0].c_str(), &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

// The axes from the command line: each --set starts one, each --with joins the one before it.
// Returns the exit code of a bad one (after saying why), else 0.
int parse_axes(const SweepOptions& options, std::vector<sweep::Axis>& axes) {
  std::vector<std::string> seen;
  for (const auto& [with, text] : options.sets) {
    std::pair<std::string, std::vector<double>> kv;
    try {
      kv = sweep::parse_set(text);
    } catch (const std::exception& e) {
      std::cerr << "hlpm sweep: " << (with ? "--with " : "--set ") << e.what() << "\n";
      return kExitBadInput;
    }
    if (std::find(seen.begin(), seen.end(), kv.first) != seen.end()) {
      std::cerr << "hlpm sweep: " << kv.first << ": swept twice\n";
      return kExitBadInput;
    }
    seen.push_back(kv.first);
    if (!with) {
      axes.push_back({{kv.first}, {kv.second}});
      continue;
    }
    if (axes.empty()) {
      std::cerr << "hlpm sweep: --with " << kv.first << ": joins the --set before it, and there is none\n";
      return kExitBadInput;
    }
    if (kv.second.size() != axes.back().values[0].size()) {
      std::cerr << "hlpm sweep: --with " << kv.first << ": " << kv.second.size() << " values, but "
                << axes.back().keys[0] << " has " << axes.back().values[0].size() << "\n";
      return kExitBadInput;
    }
    axes.back().keys.push_back(kv.first);
    axes.back().values.push_back(kv.second);
  }
  if (axes.empty() && options.seeds <= 0) {
    std::cerr << "hlpm sweep: nothing to sweep: give --set KEY=V1,V2,... or --seeds N\n";
    return kExitBadInput;
  }
  return 0;
}

// The sweep's directory: base.toml, each point's scene, sweep.json. A directory that holds the
// same plan is continued; another is replaced only with --force.
int write_sweep_dir(const SweepOptions& options, const fs::path& dir, const Scene& base, const std::string& plan,
                    const std::vector<sweep::Point>& points, const std::vector<std::string>& texts) {
  try {
    std::error_code ec;
    const bool same = read_text_file(dir / "sweep.json") == plan && read_text_file(dir / "base.toml") == base.source_text;
    if (fs::exists(dir, ec) && !same) {
      if (!options.force && !fs::is_empty(dir, ec)) {
        std::cerr << "hlpm sweep: " << dir.string()
                  << ": holds another sweep (or another base scene); --force replaces it\n";
        return kExitBadInput;
      }
      fs::remove_all(dir, ec);
    }
    fs::create_directories(dir / "scenes");
    fs::create_directories(dir / "runs");
    fs::create_directories(dir / "logs");
    write_file_atomically(dir / "base.toml", base.source_text);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const fs::path file = dir / "scenes" / (points[i].id + ".toml");
      if (read_text_file(file) != texts[i]) write_file_atomically(file, texts[i]);
    }
    write_file_atomically(dir / "sweep.json", plan);
  } catch (const std::exception& e) {
    std::cerr << "hlpm sweep: " << e.what() << "\n";
    return kExitBadInput;
  }
  return 0;
}

// The points still to run, each an `hlpm run` process in a lane of the pool, as a job list line
// would run it. Returns the worst exit: a run's bad input, a failed run or a failed start.
class PointRuns {
 public:
  PointRuns(const fs::path& dir, const std::vector<sweep::Point>& points, const std::vector<std::size_t>& todo,
            std::string hlpm, int threads, bool quiet)
      : dir_(dir), points_(points), todo_(todo), hlpm_(std::move(hlpm)), threads_(threads), quiet_(quiet) {}

  int run(int jobs) {
    std::vector<std::size_t> order(todo_.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    sweep::PoolTasks tasks;
    tasks.run = [this](std::size_t k) { return run_point(todo_[k]); };
    tasks.stopping = [] { return stop_requested().load(); };
    sweep::run_pool(order, jobs, tasks);
    return spawn_failed_ ? kExitSimulationFailed : worst_;
  }
  std::size_t done() const { return done_; }

 private:
  bool run_point(std::size_t i) {
    const sweep::Point& p = points_[i];
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = spawn(sweep::run_argv(hlpm_, dir_, p, threads_), dir_ / "logs" / (p.id + ".log"));
    if (pid < 0) {
      std::lock_guard lock(mutex_);
      std::cerr << "hlpm sweep: cannot start " << hlpm_ << "\n";
      spawn_failed_ = true;
      return false;
    }
    int status = 0;
    bool forwarded = false;
    while (::waitpid(pid, &status, WNOHANG) != pid) {
      // A SIGTERM sent to the sweep alone reaches its runs too: each checkpoints and stops.
      if (stop_requested().load() && !forwarded) {
        ::kill(pid, SIGTERM);
        forwarded = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    const std::string state = sweep::read_run(dir_ / "runs" / p.id).status;
    std::lock_guard lock(mutex_);
    ++done_;
    if (!quiet_)
      std::fprintf(stderr, "hlpm sweep: [%zu/%zu] %s: %s (exit %d) in %.1f s\n", done_, todo_.size(), p.id.c_str(),
                   state.c_str(), code, secs);
    if (code == kExitBadInput) {
      std::cerr << "hlpm sweep: " << p.id << ": see " << (dir_ / "logs" / (p.id + ".log")).string() << "\n";
      worst_ = kExitBadInput;
    } else if (code != kExitOk && worst_ == kExitOk && code != kExitInterrupted && code != kExitTerminated) {
      worst_ = kExitSimulationFailed;
    }
    return true;
  }

  const fs::path& dir_;
  const std::vector<sweep::Point>& points_;
  const std::vector<std::size_t>& todo_;
  std::string hlpm_;
  int threads_;
  bool quiet_;
  std::mutex mutex_;
  std::size_t done_ = 0;
  bool spawn_failed_ = false;
  int worst_ = kExitOk;
};

// DIR/jobs.txt and DIR/sweep.slurm: the same command lines the pool runs, by absolute paths, so
// that GNU parallel, on this host or others sharing the file system, and Slurm run each point as
// the pool would.
int write_job_lists(const SweepOptions& options, const fs::path& dir, const std::string& name,
                    const std::vector<sweep::Point>& points, const std::vector<std::size_t>& todo,
                    const std::string& hlpm) {
  try {
    const fs::path abs = fs::absolute(dir);
    const std::string runner = options.hlpm.empty() ? hlpm : options.hlpm;
    const int job_threads = options.threads > 0 ? options.threads : 1;
    std::string lines;
    for (std::size_t i : todo) lines += sweep::shell_line(sweep::run_argv(runner, abs, points[i], job_threads)) + "\n";
    write_file_atomically(dir / "jobs.txt", lines);
    write_file_atomically(dir / "sweep.slurm", sweep::slurm_script(abs, name, todo.size(), job_threads));
  } catch (const std::exception& e) {
    std::cerr << "hlpm sweep: " << e.what() << "\n";
    return kExitBadInput;
  }
  return 0;
}

}  // namespace

int sweep_command(const SweepOptions& options) {
  if (!options.collect.empty()) return collect_into(options.collect, options.quiet);
  if (options.scene.empty()) {
    std::cerr << "hlpm sweep: a scene is required (or --collect DIR)\n";
    return kExitBadInput;
  }
  std::vector<sweep::Axis> axes;
  if (const int rc = parse_axes(options, axes)) return rc;

  // Every point's scene is made, read and assembled before anything is written.
  const std::string scene_path = resolve_scene(options.scene);
  Scene base;
  std::vector<sweep::Point> points;
  std::vector<std::string> texts;
  fs::path dir;
  const int rc = load_scenes(options.scene, [&] {
    base = load_scene(scene_path);
    dir = options.out.empty() ? fs::path("out") / "sweep" / base.name : fs::path(options.out);
    points = sweep::plan_points(axes, options.zip, options.seeds);
    for (const sweep::Point& p : points) {
      const fs::path file = dir / "scenes" / (p.id + ".toml");
      try {
        texts.push_back(sweep::point_scene_text(base.source_text, scene_path, p));
        const Scene s = parse_scene(texts.back(), file.string());
        (void)assemble(s);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("sweep: ") + e.what());
      } catch (const SceneError& e) {
        throw std::invalid_argument("sweep: run " + p.id + ": " + e.what());
      }
    }
  });
  if (rc) return rc;

  const std::string plan = sweep::plan_json(scene_path, axes, options.zip, options.seeds, points).dump(2) + "\n";
  if (const int c = write_sweep_dir(options, dir, base, plan, points, texts)) return c;

  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (sweep::needs_run(dir, points[i])) todo.push_back(i);
  const int jobs = std::max(1, options.jobs);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = options.threads > 0 ? options.threads : std::max(1, cores / jobs);
  const std::string hlpm = self_path();
  if (const int c = write_job_lists(options, dir, base.name, points, todo, hlpm)) return c;
  if (!options.quiet)
    std::fprintf(stderr, "hlpm sweep: %s: %zu runs, %zu to do, %d at a time with %d thread(s) each -> %s\n",
                 base.name.c_str(), points.size(), todo.size(), jobs, threads, dir.string().c_str());
  if (options.plan_only) {
    if (!options.quiet)
      std::fprintf(stderr,
                   "hlpm sweep: planned: run %s/jobs.txt with GNU parallel or sbatch %s/sweep.slurm, then "
                   "hlpm sweep --collect %s\n",
                   dir.string().c_str(), dir.string().c_str(), dir.string().c_str());
    return kExitOk;
  }

  install_stop_handlers();
  const auto start = std::chrono::steady_clock::now();
  PointRuns runs(dir, points, todo, hlpm, threads, options.quiet);
  const int worst = runs.run(jobs);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double sum = 0;
  for (std::size_t i : todo) sum += sweep::read_run(dir / "runs" / points[i].id).wall_time_s;
  if (!options.quiet && !todo.empty())
    std::fprintf(stderr, "hlpm sweep: %zu runs in %.2f s of wall time on %d job(s); their own wall times sum to %.2f s\n",
                 runs.done(), wall, jobs, sum);
  if (const int c = collect_into(dir, options.quiet)) return c;
  if (stop_requested().load()) {
    std::cerr << "hlpm sweep: stopped; the same command continues with the runs still to do\n";
    return stop_exit_code();
  }
  return worst;
}

}  // namespace hlpm::cli
