// Faults during a run: a full disk (a file-size limit) and SIGINT/SIGTERM. Whatever was written
// before stays complete and readable, and summary.json says how the run ended.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <thread>
#include <vector>

#include "support.hpp"

using namespace hlpm::test;
namespace fs = std::filesystem;

extern char** environ;

namespace {

const std::string kScene = source_dir() + "/tests/data/small_plate.toml";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos) {
      out.push_back(text.substr(at));
      break;
    }
    out.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

std::size_t fields(const std::string& line) { return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1; }

// A CSV that ends with a complete row: a newline at the end, every row as wide as the header,
// every time a number. Returns the number of rows.
std::size_t check_complete_rows(const fs::path& file) {
  const std::string text = read_file(file);
  INFO(file.string());
  REQUIRE(!text.empty());
  CHECK(text.back() == '\n');
  const std::vector<std::string> rows = lines(text);
  REQUIRE(rows.size() >= 2);
  const std::size_t width = fields(rows.front());
  for (std::size_t i = 1; i < rows.size(); ++i) {
    INFO("row " << i << ": " << rows[i]);
    CHECK(fields(rows[i]) == width);
    char* end = nullptr;
    const std::string time = rows[i].substr(0, rows[i].find(','));
    std::strtod(time.c_str(), &end);
    CHECK((!time.empty() && *end == '\0'));
  }
  return rows.size() - 1;
}

// Every file of the run directory, by name.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Starts `hlpm run SCENE --out DIR --quiet`, stdout and stderr into LOG.
pid_t spawn_run(const std::string& scene, const fs::path& dir, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<std::string> args = {hlpm_binary(), "run", scene, "--out", dir.string(), "--quiet"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  REQUIRE(rc == 0);
  return pid;
}

// Waits up to the timeout; kills the child and returns -1 when it does not exit in time.
int wait_exit(pid_t pid, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

}  // namespace

TEST_CASE("a run that hits a file-size limit names the file, exits 1 and keeps complete rows", "[cli][faults]") {
  TempDir tmp("diskfull");
  const fs::path full = tmp.path / "full", cut = tmp.path / "cut", log = tmp.path / "log.txt";
  REQUIRE(run_shell(hlpm_binary() + " run " + kScene + " --out " + full.string() + " --quiet >/dev/null 2>&1") == 0);
  // 8 KiB a file: energy.csv, the widest, reaches it within the first 0.7 ms. hlpm ignores
  // SIGXFSZ itself, so the write that crosses the limit fails with EFBIG instead of killing it.
  const int limit_bytes = 8 * 1024;
  // Snapshots off: this case is the CSVs' (the next one fills snapshots.h5).
  const int rc = run_shell("bash -c 'ulimit -f 8; exec " + hlpm_binary() + " run " + kScene + " --out " +
                           cut.string() + " --quiet --snapshots-every 0' >" + log.string() + " 2>&1");
  const std::string message = read_file(log);
  INFO("hlpm said: " << message);
  CHECK(rc == 1);
  CHECK(message.find((cut / "energy.csv").string() + ": write failed: File too large") != std::string::npos);

  // The rows before the fault are those of the full run, whole: the partial row that crossed
  // the limit was cut off.
  for (const char* f : {"energy.csv", "crack_tip.csv"}) {
    INFO(f);
    const std::string part = read_file(cut / f), whole = read_file(full / f);
    check_complete_rows(cut / f);
    CHECK(part.size() < whole.size());
    CHECK(whole.compare(0, part.size(), part) == 0);
  }
  CHECK(fs::file_size(cut / "energy.csv") < static_cast<std::uintmax_t>(limit_bytes));
  CHECK(check_complete_rows(cut / "energy.csv") > 10);

  const auto s = nlohmann::json::parse(read_file(cut / "summary.json"));
  CHECK(s["status"] == "failed");
  CHECK(s["failure"].get<std::string>().find("energy.csv: write failed") != std::string::npos);
  CHECK(s["steps"].get<long>() > 0);
  CHECK(entries(cut) == std::vector<std::string>{"crack_tip.csv", "energy.csv", "scene.toml", "summary.json"});
}

TEST_CASE("a frame that cannot be written stops the run: the file named, exit 1, nothing half-written", "[cli][faults]") {
  TempDir tmp("framefull");
  const fs::path cut = tmp.path / "cut", log = tmp.path / "log.txt";
  // 200 KiB a file: the CSVs and checkpoint.h5 of the whole run fit, a 7680x4320 frame of the
  // plate (about 480 kB) does not. The frame is encoded on a frame thread; its failure must
  // still reach the run.
  const int rc = run_shell("bash -c 'ulimit -f 200; exec " + hlpm_binary() + " run " + kScene + " --out " +
                           cut.string() + " --quiet --snapshots-every 0 --frames-every 0.5 --frame-size 7680x4320' >" +
                           log.string() + " 2>&1");
  const std::string message = read_file(log);
  INFO("hlpm said: " << message);
  CHECK(rc == 1);
  CHECK(message.find((cut / "frames" / "frame_000000.png").string() + ": writing PNG failed") != std::string::npos);
  const auto s = nlohmann::json::parse(read_file(cut / "summary.json"));
  CHECK(s["status"] == "failed");
  CHECK(s["failure"].get<std::string>().find("frame_000000.png") != std::string::npos);
  // No frame, whole or partial, and no row for one.
  CHECK(entries(cut / "frames") == std::vector<std::string>{"frames.csv"});
  CHECK(lines(read_file(cut / "frames" / "frames.csv")).size() == 1);
}

TEST_CASE("a run whose snapshots.h5 hits a file-size limit names it, exits 1 and keeps its CSVs", "[cli][faults]") {
  TempDir tmp("h5full");
  const fs::path cut = tmp.path / "cut", log = tmp.path / "log.txt";
  // 2 MiB: snapshots.h5 (about 45 KB a snapshot) takes its first ones, then the next would
  // cross the limit, long before the CSVs would.
  const int rc = run_shell("bash -c 'ulimit -f 2048; exec " + hlpm_binary() + " run " + kScene + " --out " +
                           cut.string() + " --quiet --snapshots-every 0.05 --checkpoint-every 0' >" + log.string() +
                           " 2>&1");
  const std::string message = read_file(log);
  INFO("hlpm said: " << message);
  CHECK(rc == 1);
  CHECK(message.find((cut / "snapshots.h5").string() + ": the next snapshot would pass the file-size limit") !=
        std::string::npos);
  CHECK(message.find("File too large") != std::string::npos);
  // Stopped before the write, not in it: the file opens and counts its whole snapshots, and
  // the XDMF beside it names them.
  CHECK(run_shell("h5dump -H '" + (cut / "snapshots.h5").string() + "' > /dev/null") == 0);
  CHECK(run_shell("h5dump -a /parameters/complete_snapshots '" + (cut / "snapshots.h5").string() +
                  "' | grep -q '(0): [1-9]'") == 0);
  // The XDMF names exactly the snapshots the file counts, each with its own time and values:
  // an XML parser and h5py check every reference, the XDMF library reads every grid.
  REQUIRE(fs::exists(cut / "snapshots.xdmf"));
  const std::string xdmf = read_file(cut / "snapshots.xdmf");
  std::size_t grids = 0;
  for (auto at = xdmf.find("<Grid Name=\"particles_"); at != std::string::npos;
       at = xdmf.find("<Grid Name=\"particles_", at + 1))
    ++grids;
  CHECK(grids >= 1);
  CHECK(run_shell("h5dump -a /parameters/complete_snapshots '" + (cut / "snapshots.h5").string() +
                  "' | grep -q '(0): " + std::to_string(grids) + "$'") == 0);
  CHECK(run_shell("/usr/bin/python3 '" + source_dir() + "/tests/snapshots/check_snapshots.py' '" + cut.string() +
                  "'") == 0);
  CHECK(run_shell(std::string("'") + HLPM_XDMF_READ + "' '" + (cut / "snapshots.xdmf").string() + "' > /dev/null") ==
        0);
  CHECK(check_complete_rows(cut / "energy.csv") > 10);
  CHECK(check_complete_rows(cut / "crack_tip.csv") > 10);
  const auto s = nlohmann::json::parse(read_file(cut / "summary.json"));
  CHECK(s["status"] == "failed");
  CHECK(s["failure"].get<std::string>().find("snapshots.h5") != std::string::npos);
}

TEST_CASE("SIGINT and SIGTERM stop a run after the step, with complete rows and summary.json", "[cli][faults]") {
  // The 12 cm plate to the paper's 12 ms: several seconds, stopped within its first part.
  std::string text = read_file(kScene);
  const std::string from = "end_ms = 2.5";
  text.replace(text.find(from), from.size(), "end_ms = 12.0");
  for (const int sig : {SIGINT, SIGTERM}) {
    INFO("signal " << sig);
    TempDir tmp(sig == SIGINT ? "sigint" : "sigterm");
    const fs::path scene = tmp.path / "plate.toml", dir = tmp.path / "run", log = tmp.path / "log.txt";
    write_file(scene, text);
    const pid_t pid = spawn_run(scene.string(), dir, log);
    // Under way: a few rows written.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (std::chrono::steady_clock::now() < deadline) {
      if (fs::exists(dir / "crack_tip.csv") && lines(read_file(dir / "crack_tip.csv")).size() > 5) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    REQUIRE(kill(pid, sig) == 0);
    const int rc = wait_exit(pid, 120);
    INFO("hlpm said: " << read_file(log));
    CHECK(rc == (sig == SIGINT ? 130 : 143));

    const std::size_t crack_rows = check_complete_rows(dir / "crack_tip.csv");
    const std::size_t energy_rows = check_complete_rows(dir / "energy.csv");
    CHECK(crack_rows == energy_rows);
    const auto s = nlohmann::json::parse(read_file(dir / "summary.json"));
    CHECK(s["status"] == "interrupted");
    CHECK(s["end_time_ms"].get<double>() < 12.0);
    // The last row is the sample of the step the run stopped after.
    const std::vector<std::string> rows = lines(read_file(dir / "energy.csv"));
    CHECK(std::stod(rows.back().substr(0, rows.back().find(','))) == Approx(s["end_time_ms"].get<double>()));
    // A checkpoint to resume from, the snapshots so far, and nothing temporary.
    CHECK(entries(dir) == std::vector<std::string>{"checkpoint.h5", "crack_tip.csv", "cracks.csv", "energy.csv",
                                                   "scene.toml", "snapshots.h5", "snapshots.xdmf", "summary.json"});
  }
}
