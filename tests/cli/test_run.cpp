// The hlpm command end to end: run directories, outputs, determinism across thread counts.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <algorithm>
#include <sstream>
#include <vector>

#include "core/version.hpp"
#include "support.hpp"

using namespace hlpm::test;
namespace fs = std::filesystem;

namespace {
const std::string kScene = source_dir() + "/tests/data/small_plate.toml";

int hlpm_cmd(const std::string& args) { return run_shell(hlpm_binary() + " " + args + " >/dev/null 2>&1"); }
}  // namespace

TEST_CASE("run writes the scene, summary and CSVs with their documented columns", "[cli]") {
  TempDir tmp("run");
  const fs::path dir = tmp.path / "plate";
  REQUIRE(hlpm_cmd("run " + kScene + " --out " + dir.string() + " --quiet") == 0);
  CHECK(read_file(dir / "scene.toml") == read_file(kScene));
  const std::string crack = read_file(dir / "crack_tip.csv");
  CHECK(crack.rfind("time_ms,tip_x_cm,tip_y_cm,length_projected_cm,length_path_cm,speed_m_per_s,broken_bonds,"
                    "microcracks_ahead,roughness_cm,max_fracture_density\n",
                    0) == 0);
  const std::string energy = read_file(dir / "energy.csv");
  CHECK(energy.rfind("time_ms,kinetic_J,bond_potential_J,external_work_J,released_J,dissipated_J,balance_error", 0) ==
        0);
  const auto s = nlohmann::json::parse(read_file(dir / "summary.json"));
  for (const char* key : {"crack_initiation_time_ms", "cut_through_time_ms", "mean_crack_speed_m_per_s",
                          "max_crack_speed_m_per_s", "roughness_cm", "microcracks_max", "broken_bonds",
                          "energy_balance_error", "particles", "bonds", "steps", "dt_s", "threads", "effects",
                          "wall_time_s", "particle_steps_per_s", "peak_rss_mb"})
    CHECK(s.contains(key));
  CHECK(s["status"] == "completed");
  CHECK(s["hlpm_version"] == hlpm::hlpm_version());
  CHECK(s["particles"] == 61 * 21);
  // The crack starts and runs through the 12 cm strip within the 2.5 ms.
  REQUIRE(s["crack_initiation_time_ms"].is_number());
  CHECK(s["crack_initiation_time_ms"].get<double>() > 0.5);
  CHECK(s["broken_bonds"].get<int>() > 20);
  // Each break removes the bond's force within a step, an O(dt) energy error per event: a
  // few percent here after fracture (0.1% on the full plate), falling as the step falls.
  CHECK(std::abs(s["energy_balance_error"].get<double>()) < 0.05);
  // The crack speeds as docs/outputs.md defines them, from crack_tip.csv: the largest windowed
  // speed, and the projected length gained from the first sample at or after initiation to the
  // cut-through sample over the time between them.
  {
    std::istringstream rows(crack);
    std::string line;
    std::getline(rows, line);
    const double t_init = s["crack_initiation_time_ms"].get<double>();
    REQUIRE(s["cut_through_time_ms"].is_number());
    const double t_cut = s["cut_through_time_ms"].get<double>();
    double max_speed = 0, ti = -1, li = 0, tc = -1, lc = 0;
    while (std::getline(rows, line)) {
      std::vector<double> v;
      std::istringstream cells(line);
      for (std::string c; std::getline(cells, c, ',');) v.push_back(c.empty() ? 0.0 : std::stod(c));
      max_speed = std::max(max_speed, v[5]);
      if (ti < 0 && v[0] >= t_init) ti = v[0], li = v[3];
      if (tc < 0 && v[0] >= t_cut) tc = v[0], lc = v[3];
    }
    REQUIRE(tc > ti);
    CHECK(s["max_crack_speed_m_per_s"].get<double>() == Approx(max_speed).epsilon(1e-8));
    // length cm over time ms: x 10 to m/s
    CHECK(s["mean_crack_speed_m_per_s"].get<double>() == Approx((lc - li) / (tc - ti) * 10).epsilon(1e-8));
  }
  // Only the effects the plate needs.
  CHECK(s["effects"] == nlohmann::json({"lennard_jones_bonds(brittle)", "prescribed_motion(grip_top)",
                                        "prescribed_motion(grip_bottom)"}));
}

TEST_CASE("the energy balance error after fracture falls with the time step", "[cli][energy]") {
  TempDir tmp("balance");
  std::string text = read_file(kScene);
  const std::string from = "step_fraction = 0.9";
  double errors[2];
  const char* fractions[2] = {"0.9", "0.45"};
  for (int i = 0; i < 2; ++i) {
    std::string t = text;
    t.replace(t.find(from), from.size(), std::string("step_fraction = ") + fractions[i]);
    const fs::path scene = tmp.path / "plate.toml", dir = tmp.path / fractions[i];
    write_file(scene, t);
    REQUIRE(hlpm_cmd("run " + scene.string() + " --out " + dir.string() + " --quiet") == 0);
    const auto s = nlohmann::json::parse(read_file(dir / "summary.json"));
    REQUIRE(s["broken_bonds"].get<int>() > 20);
    errors[i] = std::abs(s["energy_balance_error"].get<double>());
  }
  INFO("balance error at 0.9 and 0.45 of the stable step: " << errors[0] << ", " << errors[1]);
  CHECK(errors[0] < 0.05);
  CHECK(errors[1] < 0.8 * errors[0]);
}

TEST_CASE("an existing run directory is never overwritten without --force", "[cli]") {
  TempDir tmp("force");
  const fs::path dir = tmp.path / "plate";
  fs::create_directories(dir);
  write_file(dir / "precious.txt", "keep me");
  CHECK(hlpm_cmd("run " + kScene + " --out " + dir.string() + " --quiet") == 2);
  CHECK(read_file(dir / "precious.txt") == "keep me");
  CHECK_FALSE(fs::exists(dir / "summary.json"));
  CHECK(hlpm_cmd("run " + kScene + " --out " + dir.string() + " --quiet --force") == 0);
  CHECK_FALSE(fs::exists(dir / "precious.txt"));
  CHECK(fs::exists(dir / "summary.json"));
}

TEST_CASE("1 and 2 threads write byte-identical CSVs", "[cli][determinism]") {
  // The small plate is far below the size at which loops split between threads: the forced
  // split makes its second run really share the rows between two threads.
  // In either precision of the bond forces.
  const std::string precision = GENERATE(as<std::string>{}, "double", "single");
  INFO("--precision " << precision);
  TempDir tmp("threads");
  const fs::path one = tmp.path / "one", two = tmp.path / "two";
  REQUIRE(hlpm_cmd("run " + kScene + " --out " + one.string() + " --threads 1 --quiet --precision " + precision) == 0);
  REQUIRE(run_shell(split_threads() + hlpm_binary() + " run " + kScene + " --out " + two.string() +
                    " --threads 2 --quiet --precision " + precision + " >/dev/null 2>&1") == 0);
  for (const char* f : {"crack_tip.csv", "energy.csv"}) {
    INFO(f);
    const std::string a = read_file(one / f), b = read_file(two / f);
    CHECK(a.size() > 1000);
    CHECK(a == b);
  }
  const auto s1 = nlohmann::json::parse(read_file(one / "summary.json"));
  const auto s2 = nlohmann::json::parse(read_file(two / "summary.json"));
  CHECK(s1["threads"] == 1);
  CHECK(s2["threads"] == 2);
  CHECK(s1["broken_bonds"].get<int>() > 20);
  CHECK(s1["broken_bonds"] == s2["broken_bonds"]);
  CHECK(s1["crack_initiation_time_ms"] == s2["crack_initiation_time_ms"]);
  CHECK(s1["precision"] == precision);
}

TEST_CASE("summary.json reports the threads the loops ran on, not the threads asked for", "[cli]") {
  TempDir tmp("threads-used");
  const fs::path scene = tmp.path / "tiny.toml";
  std::string text = read_file(source_dir() + "/tests/data/tiny_plate.toml");
  const std::string end = "end_ms = 1.5";
  text.replace(text.find(end), end.size(), "end_ms = 0.05");
  write_file(scene, text);
  auto threads = [&](const std::string& env, int asked) {
    const fs::path dir = tmp.path / ("run" + std::to_string(asked) + (env.empty() ? "" : "split"));
    REQUIRE(run_shell(env + hlpm_binary() + " run " + scene.string() + " --out " + dir.string() + " --threads " +
                      std::to_string(asked) + " --quiet >/dev/null 2>&1") == 0);
    return nlohmann::json::parse(read_file(dir / "summary.json"))["threads"].get<int>();
  };
  // 231 grid points: one thread whatever --threads asks, unless the split is forced.
  CHECK(threads("", 2) == 1);
  CHECK(threads("", 1) == 1);
  CHECK(threads(split_threads(), 2) == 2);
  CHECK(threads(split_threads(), 1) == 1);
}

TEST_CASE("list, calibrate and predefined names", "[cli]") {
  TempDir tmp("list");
  const fs::path out = tmp.path / "list.txt";
  REQUIRE(run_shell(hlpm_binary() + " list > " + out.string()) == 0);
  const std::string list = read_file(out);
  for (const char* name : {"notched_plate_ductile", "notched_plate_intermediate", "notched_plate_brittle"})
    CHECK(list.find(name) != std::string::npos);

  const fs::path json = tmp.path / "cal.json";
  REQUIRE(run_shell(hlpm_binary() + " calibrate --json > " + json.string()) == 0);
  const auto cal = nlohmann::json::parse(read_file(json));
  REQUIRE(cal["materials"].size() == 3);
  for (const auto& m : cal["materials"])
    for (const char* key : {"name", "p", "q", "r0_cm", "G", "H", "E_GPa", "necking_ratio", "sigma_TS_MPa",
                            "sigma_TS_paper_MPa", "dt_stable_s"})
      CHECK(m.contains(key));
  CHECK(cal["materials"][2]["G"].get<double>() == Approx(1.102e5).epsilon(5e-4));
  CHECK(hlpm_cmd("calibrate " + kScene) == 0);
  CHECK(hlpm_cmd("calibrate no_such_scene") == 2);
  CHECK(hlpm_cmd("frobnicate") == 2);

  // --version names the version summary.json and the snapshots carry.
  const fs::path version = tmp.path / "version.txt";
  REQUIRE(run_shell(hlpm_binary() + " --version > " + version.string()) == 0);
  CHECK(read_file(version) == std::string("hlpm ") + hlpm::hlpm_version() + "\n");
}

TEST_CASE("crack_tip.csv leaves the tip cells empty before a main crack exists", "[cli]") {
  // The beam has no notch: its main crack starts with its first broken bond.
  TempDir tmp("empty-tip");
  const fs::path dir = tmp.path / "beam";
  REQUIRE(hlpm_cmd("run " + source_dir() + "/experiments/ci/ci_beam_bare.toml --out " + dir.string() +
                   " --quiet --snapshots-every 0") == 0);
  std::istringstream csv(read_file(dir / "crack_tip.csv"));
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  CHECK(first.rfind("0,,,", 0) == 0);
  CHECK(read_file(dir / "crack_tip.csv").find("nan") == std::string::npos);
}
