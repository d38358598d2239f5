// Checkpoints, resumption and snapshots: a checkpoint holds the whole state, a resumed run
// writes bitwise what an uninterrupted one writes, and snapshots.h5 / snapshots.xdmf pass
// readers that are not hlpm's (h5dump, h5py, an XML parser).
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "io/checkpoint_file.hpp"
#include "io/snapshot_reader.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"
#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;
namespace fs = std::filesystem;

namespace {

std::string ci_scene(const std::string& name) {
  return read_file(fs::path(source_dir()) / "experiments" / "ci" / (name + ".toml"));
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// The CI beam with angular springs (nu = 0.2) and contact, so that every effect with a state
// of its own is in the checkpoint.
std::string beam_with_springs() {
  return replace(ci_scene("ci_beam_bare"), "poisson_ratio = 0.3333333333333333", "poisson_ratio = 0.2");
}

bool same_bytes(const fs::path& a, const fs::path& b) { return read_file(a) == read_file(b); }

bool same_doubles(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

std::string hlpm_cmd() { return "'" + hlpm_binary() + "'"; }

const std::string kPython = "/usr/bin/python3";
std::string checker() { return "'" + source_dir() + "/tests/snapshots/check_snapshots.py'"; }

// Starts a run in the background, waits until its crack_tip.csv has `rows` rows, sends the
// signal and returns the run's exit status.
int run_and_signal(const fs::path& scene, const fs::path& out, int rows, const std::string& signal,
                   const std::string& extra = "") {
  const std::string csv = (out / "crack_tip.csv").string();
  const std::string cmd = "bash -c '" + hlpm_binary() + " run " + scene.string() + " --out " + out.string() +
                          " --quiet --threads 1 " + extra + " & pid=$!; " +
                          "while [ \"$(cat " + csv + " 2>/dev/null | wc -l)\" -lt " + std::to_string(rows + 1) +
                          " ]; do kill -0 $pid 2>/dev/null || break; sleep 0.01; done; kill -" + signal +
                          " $pid; wait $pid'";
  return run_shell(cmd + " 2>/dev/null");
}

void require_same_run(const fs::path& a, const fs::path& b, const std::vector<std::string>& files) {
  for (const std::string& f : files) {
    INFO(f);
    REQUIRE(fs::exists(a / f));
    REQUIRE(fs::exists(b / f));
    CHECK(same_bytes(a / f, b / f));
  }
  CHECK(run_shell(kPython + " " + checker() + " '" + a.string() + "' --same-as '" + b.string() + "'") == 0);
}

}  // namespace

TEST_CASE("A checkpoint written and read back holds every array bitwise", "[checkpoint]") {
  TempDir tmp("roundtrip");
  Scene scene = parse_scene(beam_with_springs(), "beam.toml");
  Assembly a = assemble(scene);
  REQUIRE(std::find(a.effect_names.begin(), a.effect_names.end(), "contact") != a.effect_names.end());
  for (int k = 0; k < 2000; ++k) {
    a.simulation->step(k % 100 == 0);
    for (const BreakEvent& e : a.simulation->last_breaks()) a.tracker->add(e);
  }
  Archive saved;
  a.simulation->save(saved);
  a.tracker->save(saved);
  REQUIRE(saved.arrays().size() > 40);

  CheckpointHeader header{"0123456789abcdef", "/some/scene.toml", "{}", a.simulation->state().time,
                          a.simulation->state().step};
  write_checkpoint(tmp.path / "checkpoint.h5", saved, header);
  CHECK_FALSE(fs::exists(tmp.path / "checkpoint.h5.tmp"));
  CheckpointHeader read_header;
  const Archive read = read_checkpoint(tmp.path / "checkpoint.h5", read_header);
  CHECK(read_header.scene_hash == header.scene_hash);
  CHECK(read_header.step == header.step);
  REQUIRE(read.arrays().size() == saved.arrays().size());
  for (const auto& [name, array] : saved.arrays()) {
    INFO(name);
    REQUIRE(read.has(name));
    CHECK(read.arrays().at(name) == array);
  }

  // Restored into a freshly assembled simulation, the state saves to the same archive, and
  // both go on bitwise alike.
  Assembly b = assemble(scene);
  b.simulation->restore(read);
  b.tracker->restore(read);
  Archive again;
  b.simulation->save(again);
  b.tracker->save(again);
  CHECK(again.arrays() == saved.arrays());
  for (int k = 0; k < 500; ++k) {
    a.simulation->step(false);
    b.simulation->step(false);
  }
  CHECK(std::memcmp(a.simulation->state().x.data(), b.simulation->state().x.data(),
                    a.simulation->state().x.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(a.simulation->state().vy.data(), b.simulation->state().vy.data(),
                    a.simulation->state().vy.size() * sizeof(double)) == 0);

  // An archive of another body does not restore.
  Assembly other = assemble(parse_scene(ci_scene("ci_plate_brittle"), "plate.toml"));
  CHECK_THROWS_AS(other.simulation->restore(read), Archive::Mismatch);
}

TEST_CASE("A run stopped by SIGINT and resumed writes what an uninterrupted run writes", "[checkpoint]") {
  TempDir tmp("sigint");
  const fs::path scene = tmp.path / "plate.toml";
  write_file(scene, ci_scene("ci_plate_brittle"));
  const std::string opts = "--snapshots-every 0.1";
  REQUIRE(run_shell(hlpm_cmd() + " run " + scene.string() + " --out " + (tmp.path / "full").string() +
                    " --quiet --threads 1 " + opts) == 0);
  // Stopped at whatever step the signal finds, at one of three depths into the run.
  for (int rows : {3, 60, 170}) {
    {
      INFO("stopped after " << rows << " samples");
      const fs::path part = tmp.path / ("part" + std::to_string(rows));
      REQUIRE(run_and_signal(scene, part, rows, "INT", opts) == 130);
      REQUIRE(fs::exists(part / "checkpoint.h5"));
      CHECK(read_file(part / "summary.json").find("\"interrupted\"") != std::string::npos);
      // The plate's 1,281 points split between the two threads only when forced to.
      REQUIRE(run_shell(split_threads() + hlpm_cmd() + " run --resume " + part.string() + " --quiet --threads 2") ==
              0);
      CHECK(read_file(part / "summary.json").find("\"threads\": 2,") != std::string::npos);
      require_same_run(tmp.path / "full", part,
                       {"crack_tip.csv", "cracks.csv", "energy.csv", "frames/frames.csv", "frames/frame_000001.png",
                        "frames/frame_000002.png", "frames/frame_000003.png"});
      CHECK_FALSE(fs::exists(part / "frames" / "frame_000004.png"));
    }
  }
}

TEST_CASE("A run with scattered bond strengths resumes bitwise: the factors are drawn again", "[checkpoint][scatter]") {
  TempDir tmp("sigint-scatter");
  const fs::path scene = tmp.path / "plate.toml";
  std::string text = ci_scene("ci_plate_brittle");
  const std::string at = "[[region]]";
  text.replace(text.find(at), at.size(), "[material.disorder]\ndistribution = \"weibull\"\nmodulus = 8\nseed = 3\n\n" + at);
  write_file(scene, text);
  const std::string opts = "--snapshots-every 0.1";
  REQUIRE(run_shell(hlpm_cmd() + " run " + scene.string() + " --out " + (tmp.path / "full").string() +
                    " --quiet --threads 1 " + opts) == 0);
  // Stopped once the crack runs (about 1.6 ms, 160 samples, in the plate without scatter).
  const fs::path part = tmp.path / "part";
  REQUIRE(run_and_signal(scene, part, 175, "INT", opts) == 130);
  // Resumed on two threads that really split the plate's rows, as the other resumes.
  REQUIRE(run_shell(split_threads() + hlpm_cmd() + " run --resume " + part.string() + " --quiet --threads 2") == 0);
  CHECK(read_file(part / "summary.json").find("\"threads\": 2,") != std::string::npos);
  require_same_run(tmp.path / "full", part, {"crack_tip.csv", "energy.csv"});
}

TEST_CASE("A run killed by SIGKILL resumes from its last periodic checkpoint, bitwise", "[checkpoint]") {
  TempDir tmp("sigkill");
  const fs::path scene = tmp.path / "beam.toml";
  write_file(scene, beam_with_springs());
  const std::string opts = "--checkpoint-every 0.2 --snapshots-every 0.1";
  REQUIRE(run_shell(hlpm_cmd() + " run " + scene.string() + " --out " + (tmp.path / "full").string() +
                    " --quiet --threads 1 " + opts) == 0);
  const fs::path part = tmp.path / "killed";
  REQUIRE(run_and_signal(scene, part, 150, "KILL", opts) == 137);
  REQUIRE(fs::exists(part / "checkpoint.h5"));
  // The file the kill cut short still opens and reads to its last complete snapshot.
  CHECK(run_shell("h5dump -H '" + (part / "snapshots.h5").string() + "' > /dev/null") == 0);
  {
    const SnapshotReader reader(part / "snapshots.h5");
    REQUIRE(reader.complete() > 0);
    CHECK(reader.read(reader.complete() - 1).position.size() == 2 * reader.read(0).grid_index.size());
  }
  // Resumed on another thread count than the run it continues, really split.
  REQUIRE(run_shell(split_threads() + hlpm_cmd() + " run --resume " + part.string() + " --quiet --threads 2") == 0);
  CHECK(read_file(part / "summary.json").find("\"threads\": 2,") != std::string::npos);
  require_same_run(tmp.path / "full", part, {"crack_tip.csv", "cracks.csv", "energy.csv", "load_displacement.csv"});
}

TEST_CASE("A run killed while it writes snapshots leaves every snapshot it counts readable", "[checkpoint]") {
  TempDir tmp("killed-writes");
  const fs::path scene = tmp.path / "beam.toml";
  write_file(scene, beam_with_springs());
  // A snapshot at every sample: the kill, sent as a row appears, lands in or near a write.
  const std::string opts = "--snapshots-every 0.01 --checkpoint-every 0";
  const fs::path full_dir = tmp.path / "full";
  REQUIRE(run_shell(hlpm_cmd() + " run " + scene.string() + " --out " + full_dir.string() + " --quiet --threads 1 " +
                    opts) == 0);
  const SnapshotReader full(full_dir / "snapshots.h5");
  for (int rows : {15, 40, 65, 90, 115, 140, 165, 190, 215, 240}) {
    INFO("killed after " << rows << " samples");
    const fs::path part = tmp.path / ("killed" + std::to_string(rows));
    REQUIRE(run_and_signal(scene, part, rows, "KILL", opts) == 137);
    CHECK(run_shell("h5dump -H '" + (part / "snapshots.h5").string() + "' > /dev/null") == 0);
    const SnapshotReader reader(part / "snapshots.h5");
    CHECK(reader.complete() >= 1);
    REQUIRE(reader.complete() <= full.complete());
    // Readable is not enough: a counted snapshot holds the bits the uninterrupted run wrote.
    for (std::size_t i = 0; i < reader.complete(); ++i) {
      INFO("snapshot " << i << " of " << reader.complete());
      Snapshot a, b = full.read(i);
      REQUIRE_NOTHROW(a = reader.read(i));
      CHECK(a.step == b.step);
      CHECK(std::memcmp(&a.time, &b.time, sizeof a.time) == 0);
      CHECK(a.grid_index == b.grid_index);
      CHECK(same_doubles(a.position, b.position));
      CHECK(same_doubles(a.velocity, b.velocity));
      CHECK(same_doubles(a.fracture_density, b.fracture_density));
      CHECK(a.material == b.material);
      CHECK(a.intact_pairs == b.intact_pairs);
    }
  }
}

TEST_CASE("Resuming with a changed scene or without a checkpoint is refused", "[checkpoint]") {
  TempDir tmp("refused");
  const fs::path scene = tmp.path / "plate.toml";
  write_file(scene, ci_scene("ci_plate_brittle"));
  const fs::path run = tmp.path / "run";
  REQUIRE(run_and_signal(scene, run, 20, "TERM") == 143);
  write_file(scene, replace(ci_scene("ci_plate_brittle"), "end_ms = 2.5", "end_ms = 2.4"));
  const fs::path err = tmp.path / "err.txt";
  CHECK(run_shell(hlpm_cmd() + " run --resume " + run.string() + " 2> " + err.string()) == 2);
  CHECK(read_file(err).find("the scene changed") != std::string::npos);
  // Another scene named on the command line is refused too; the original one is accepted.
  write_file(scene, ci_scene("ci_plate_brittle"));
  CHECK(run_shell(hlpm_cmd() + " run --resume " + run.string() + " '" + source_dir() +
                  "/experiments/ci/ci_plate_ductile.toml' 2>/dev/null") == 2);
  CHECK(run_shell(hlpm_cmd() + " run --resume " + run.string() + " --quiet") == 0);
  CHECK(run_shell(hlpm_cmd() + " run --resume " + (tmp.path / "nowhere").string() + " 2> " + err.string()) == 2);
  CHECK(read_file(err).find("no checkpoint") != std::string::npos);
}

TEST_CASE("snapshots.h5 and checkpoint.h5 are the same bytes run after run and on 1 or 2 threads", "[snapshots][checkpoint]") {
  TempDir tmp("h5-bytes");
  const fs::path scene = tmp.path / "plate.toml";
  write_file(scene, ci_scene("ci_plate_brittle"));
  // HDF5 stamps each object's creation time unless told not to: two runs a second apart differ.
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"a", "--threads 1"}, {"b", "--threads 1"}, {"c", "--threads 2"}};
  for (const auto& [name, threads] : runs) {
    if (name == "b") std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    REQUIRE(run_shell(split_threads() + hlpm_cmd() + " run " + scene.string() + " --out " + (tmp.path / name).string() +
                      " --quiet --snapshots-every 0.2 " + threads) == 0);
  }
  for (const char* file : {"snapshots.h5", "checkpoint.h5"}) {
    INFO(file);
    const std::string a = read_file(tmp.path / "a" / file);
    REQUIRE_FALSE(a.empty());
    CHECK(a == read_file(tmp.path / "b" / file));
    CHECK(a == read_file(tmp.path / "c" / file));
  }
}

TEST_CASE("snapshots.h5 passes h5dump and the H5MD checks, and the XDMF gives each snapshot its own values", "[snapshots]") {
  TempDir tmp("h5md");
  const fs::path run = tmp.path / "run";
  REQUIRE(run_shell(hlpm_cmd() + " run '" + source_dir() + "/experiments/ci/ci_plate_brittle.toml' --out " +
                    run.string() + " --quiet --snapshots-every 0.25") == 0);
  CHECK(run_shell("h5dump '" + (run / "snapshots.h5").string() + "' > /dev/null") == 0);
  CHECK(run_shell("h5dump -H '" + (run / "checkpoint.h5").string() + "' > /dev/null") == 0);
  CHECK(run_shell(kPython + " " + checker() + " '" + run.string() + "'") == 0);
  // The XDMF reference library reads every grid through its hyperslabs.
  CHECK(run_shell(std::string("'") + HLPM_XDMF_READ + "' '" + (run / "snapshots.xdmf").string() + "' > /dev/null") == 0);
  const SnapshotReader reader(run / "snapshots.h5");
  CHECK(reader.complete() == 11);  // 0, 0.25, ..., 2.5 ms
  const Snapshot last = reader.read(reader.complete() - 1);
  std::size_t broken = 0;
  for (double d : last.fracture_density) broken += d > 0 ? 1 : 0;
  CHECK(broken > 0);
  CHECK(last.intact_pairs.size() < reader.read(0).intact_pairs.size());

  // Both checkers fail an XDMF that names a dataset that is not there, and one that gives a
  // snapshot another snapshot's positions.
  const fs::path bad = tmp.path / "bad";
  fs::create_directories(bad);
  fs::copy_file(run / "snapshots.h5", bad / "snapshots.h5");
  const std::string xdmf = read_file(run / "snapshots.xdmf");
  write_file(bad / "snapshots.xdmf", replace(xdmf, "/xdmf/particles_3/fracture_density", "/xdmf/particles_3/fracture"));
  CHECK(run_shell(kPython + " " + checker() + " '" + bad.string() + "' > /dev/null") == 1);
  CHECK(run_shell(std::string("'") + HLPM_XDMF_READ + "' '" + (bad / "snapshots.xdmf").string() + "' 2> /dev/null") != 0);
  write_file(bad / "snapshots.xdmf", replace(xdmf, "particles_3/position<", "particles_2/position<"));
  CHECK(run_shell(kPython + " " + checker() + " '" + bad.string() + "' > /dev/null") == 1);
  CHECK(run_shell(std::string("'") + HLPM_XDMF_READ + "' '" + (bad / "snapshots.xdmf").string() + "' 2> /dev/null") == 1);
}

TEST_CASE("hlpm render --time draws a snapshot as the run drew its frame", "[snapshots]") {
  TempDir tmp("render");
  const fs::path run = tmp.path / "run";
  REQUIRE(run_shell(hlpm_cmd() + " run '" + source_dir() + "/experiments/ci/ci_plate_brittle.toml' --out " +
                    run.string() + " --quiet --snapshots-every 0.5") == 0);
  const fs::path png = tmp.path / "at1ms.png";
  REQUIRE(run_shell(hlpm_cmd() + " render " + run.string() + " --time 1.02 --out " + png.string() + " 2>/dev/null") ==
          0);
  CHECK(same_bytes(png, run / "frames" / "frame_000001.png"));
  CHECK(run_shell(hlpm_cmd() + " render " + run.string() + " --time 1 --out " + png.string() + " 2>/dev/null") == 2);
  CHECK(run_shell(hlpm_cmd() + " render " + tmp.path.string() + " --time 1 2>/dev/null") == 2);
}

TEST_CASE("A run that goes unstable stops within a step, names the cause and keeps its outputs", "[guard]") {
  TempDir tmp("guard");
  // Grips pulled at 5e6 cm/s carry their rows more than half a spacing per step from the
  // first step on: the guard must stop the run there, not at the next sample.
  const fs::path scene = tmp.path / "plate.toml";
  std::string text = ci_scene("ci_plate_brittle");
  text = replace(text, "velocity_cm_s = [0.0, 40.0]", "velocity_cm_s = [0.0, 5.0e6]");
  write_file(scene, text);
  const fs::path run = tmp.path / "run", err = tmp.path / "err.txt";
  REQUIRE(run_shell(hlpm_cmd() + " run " + scene.string() + " --out " + run.string() + " --quiet 2> " +
                    err.string()) == 1);
  const std::string message = read_file(err);
  INFO(message);
  CHECK(message.find("step 0 ") != std::string::npos);
  CHECK(message.find("particle ") != std::string::npos);
  CHECK(message.find("its bonds: ") != std::string::npos);
  CHECK(message.find("likely cause: its prescribed velocity is too fast") != std::string::npos);
  const std::string summary = read_file(run / "summary.json");
  CHECK(summary.find("\"status\": \"failed\"") != std::string::npos);
  CHECK(fs::exists(run / "checkpoint_failed.h5"));
  CHECK(run_shell("h5dump -H '" + (run / "checkpoint_failed.h5").string() + "' > /dev/null") == 0);
  // Every CSV ends with a whole row.
  for (const char* f : {"crack_tip.csv", "energy.csv"}) {
    const std::string csv = read_file(run / f);
    REQUIRE_FALSE(csv.empty());
    CHECK(csv.back() == '\n');
  }
}

TEST_CASE("A run with a striker stopped by SIGINT and resumed writes what an uninterrupted run writes",
          "[checkpoint][indenter]") {
  // The striker's position and velocity, and its recorder's peaks and contact, are checkpointed
  // (docs/model.md 4.1): stopped while the striker is in contact (it meets the slice at 0.07 ms,
  // which breaks at 0.75 ms; a row every 0.01 ms) and resumed on two split threads.
  TempDir tmp("sigint-indenter");
  const fs::path scene = tmp.path / "indenter.toml";
  write_file(scene, ci_scene("ci_indenter"));
  const std::string opts = "--snapshots-every 0.1";
  REQUIRE(run_shell(hlpm_cmd() + " run " + scene.string() + " --out " + (tmp.path / "full").string() +
                    " --quiet --threads 1 " + opts) == 0);
  const fs::path part = tmp.path / "part";
  REQUIRE(run_and_signal(scene, part, 40, "INT", opts) == 130);
  REQUIRE(fs::exists(part / "checkpoint.h5"));
  REQUIRE(run_shell(split_threads() + hlpm_cmd() + " run --resume " + part.string() + " --quiet --threads 2") == 0);
  require_same_run(tmp.path / "full", part, {"indenter.csv", "crack_tip.csv", "cracks.csv", "energy.csv"});
  const std::string a = read_file(tmp.path / "full/summary.json"), b = read_file(part / "summary.json");
  CHECK(a.substr(a.find("\"indenter\"")) == b.substr(b.find("\"indenter\"")));
}

TEST_CASE("A run that records its breaks, stopped by SIGINT and resumed, writes the same breaks.csv",
          "[checkpoint][breaks]") {
  // breaks.csv is appended as bonds break (docs/outputs.md); on resume it is cut back to the
  // checkpoint's breaks. The CI branching plate at a smaller step, so that the signal finds it
  // running with breaks behind it and ahead of it.
  TempDir tmp("sigint-breaks");
  const fs::path scene = tmp.path / "glass.toml";
  std::string text = ci_scene("ci_branching_glass");
  const std::string step = "step_fraction = 0.9";
  REQUIRE(text.find(step) != std::string::npos);
  text.replace(text.find(step), step.size(), "step_fraction = 0.02");
  write_file(scene, text);
  const std::string opts = "--snapshots-every 0.01";
  REQUIRE(run_shell(hlpm_cmd() + " run " + scene.string() + " --out " + (tmp.path / "full").string() +
                    " --quiet --threads 1 " + opts) == 0);
  const auto lines = [](const fs::path& f) {
    const std::string t = read_file(f);
    return std::count(t.begin(), t.end(), '\n');
  };
  const auto all = lines(tmp.path / "full" / "breaks.csv");
  const fs::path part = tmp.path / "part";
  REQUIRE(run_and_signal(scene, part, 40, "INT", opts) == 130);
  const auto before = lines(part / "breaks.csv");
  INFO(before << " of " << all << " lines of breaks.csv written when stopped");
  REQUIRE(before > 1);
  REQUIRE(before < all);
  REQUIRE(run_shell(split_threads() + hlpm_cmd() + " run --resume " + part.string() + " --quiet --threads 2") == 0);
  require_same_run(tmp.path / "full", part, {"breaks.csv", "crack_tip.csv", "cracks.csv", "energy.csv"});
}
