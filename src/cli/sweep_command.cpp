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
#include <sstream>
#include <thread>

#include "cli/commands.hpp"
#include "cli/stop_signal.hpp"
#include "io/run_directory.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"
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

struct Child {
  pid_t pid = 0;
  std::size_t point = 0;
  std::chrono::steady_clock::time_point start;
};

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

}  // namespace

int sweep_command(const SweepOptions& options) {
  if (!options.collect.empty()) return collect_into(options.collect, options.quiet);
  if (options.scene.empty()) {
    std::cerr << "hlpm sweep: a scene is required (or --collect DIR)\n";
    return kExitBadInput;
  }

  // The axes: each --set starts one, each --with joins the one before it.
  std::vector<sweep::Axis> axes;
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

  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (sweep::needs_run(dir, points[i])) todo.push_back(i);
  const int jobs = std::max(1, options.jobs);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = options.threads > 0 ? options.threads : std::max(1, cores / jobs);
  const std::string hlpm = self_path();
  // The job list and the Slurm array over it: the same command lines the pool runs, by
  // absolute paths, so that GNU parallel, on this host or others sharing the file system, and
  // Slurm run each point as the pool would.
  try {
    const fs::path abs = fs::absolute(dir);
    const std::string runner = options.hlpm.empty() ? hlpm : options.hlpm;
    const int job_threads = options.threads > 0 ? options.threads : 1;
    std::string lines;
    for (std::size_t i : todo) lines += sweep::shell_line(sweep::run_argv(runner, abs, points[i], job_threads)) + "\n";
    write_file_atomically(dir / "jobs.txt", lines);
    write_file_atomically(dir / "sweep.slurm", sweep::slurm_script(abs, base.name, todo.size(), job_threads));
  } catch (const std::exception& e) {
    std::cerr << "hlpm sweep: " << e.what() << "\n";
    return kExitBadInput;
  }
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

  // The pool: each point is `hlpm run` in its own process, as a job list line would run it.
  install_stop_handlers();
  const auto start = std::chrono::steady_clock::now();
  std::vector<Child> running;
  std::size_t next = 0, done = 0;
  bool forwarded = false, spawn_failed = false;
  int worst = kExitOk;
  while (next < todo.size() || !running.empty()) {
    const bool stopping = stop_requested().load();
    if (stopping && !forwarded) {
      // A SIGTERM sent to the sweep alone reaches its runs too: each checkpoints and stops.
      for (const Child& c : running) ::kill(c.pid, SIGTERM);
      forwarded = true;
    }
    while (!stopping && !spawn_failed && next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const sweep::Point& p = points[todo[next]];
      const pid_t pid = spawn(sweep::run_argv(hlpm, dir, p, threads), dir / "logs" / (p.id + ".log"));
      if (pid < 0) {
        std::cerr << "hlpm sweep: cannot start " << hlpm << "\n";
        spawn_failed = true;
        break;
      }
      running.push_back({pid, todo[next], std::chrono::steady_clock::now()});
      ++next;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    const auto it = std::find_if(running.begin(), running.end(), [pid](const Child& c) { return c.pid == pid; });
    if (it == running.end()) continue;
    const sweep::Point& p = points[it->point];
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->start).count();
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    running.erase(it);
    ++done;
    const std::string state = sweep::read_run(dir / "runs" / p.id).status;
    if (!options.quiet)
      std::fprintf(stderr, "hlpm sweep: [%zu/%zu] %s: %s (exit %d) in %.1f s\n", done, todo.size(), p.id.c_str(),
                   state.c_str(), code, secs);
    if (code == kExitBadInput) {
      std::cerr << "hlpm sweep: " << p.id << ": see " << (dir / "logs" / (p.id + ".log")).string() << "\n";
      worst = kExitBadInput;
    } else if (code != kExitOk && worst == kExitOk && code != kExitInterrupted && code != kExitTerminated) {
      worst = kExitSimulationFailed;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double sum = 0;
  for (std::size_t i : todo) sum += sweep::read_run(dir / "runs" / points[i].id).wall_time_s;
  if (!options.quiet && !todo.empty())
    std::fprintf(stderr, "hlpm sweep: %zu runs in %.2f s of wall time on %d job(s); their own wall times sum to %.2f s\n",
                 done, wall, jobs, sum);
  if (const int c = collect_into(dir, options.quiet)) return c;
  if (stop_requested().load()) {
    std::cerr << "hlpm sweep: stopped; the same command continues with the runs still to do\n";
    return stop_exit_code();
  }
  if (spawn_failed) return kExitSimulationFailed;
  return worst;
}

}  // namespace hlpm::cli
