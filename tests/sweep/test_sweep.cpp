// hlpm sweep: keys set in the parsed scene, points validated before anything is written, the
// table from the run directories, a stopped sweep continued, --collect.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <mutex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../csv_rows.hpp"
#include "../support.hpp"
#include "scene/scene_loader.hpp"
#include "sweep/pool.hpp"
#include "sweep/report.hpp"
#include "sweep/sweep.hpp"

using namespace hlpm;
using namespace hlpm::test;
namespace fs = std::filesystem;

namespace {

const std::string kScene = source_dir() + "/tests/data/tiny_plate.toml";

// Exit status; stderr into err.
int hlpm_cmd(const std::string& args, const fs::path& err) {
  return run_shell(hlpm_binary() + " " + args + " >/dev/null 2>" + err.string());
}

}  // namespace

TEST_CASE("sweep: a point's scene is the base scene with its keys set", "[sweep]") {
  sweep::Point p;
  p.settings = {{"material.brittle.p", 6}, {"material.brittle.q", 12.5}, {"grip.bottom.velocity_cm_s[1]", -80},
                {"time.step_fraction", 0.5}, {"damping.coefficient_per_s", 3}};
  const std::string text = sweep::point_scene_text(read_file(kScene), kScene, p);
  const Scene s = parse_scene(text, "point.toml");
  const auto& lj = std::get<LennardJonesSpec>(s.materials[0].law);
  CHECK(lj.p == 6);
  CHECK(lj.q == 12.5);
  REQUIRE(s.grips.size() == 2);
  CHECK(s.grips[0].velocity_cm_s[1] == 40.0);  // the top grip keeps its own
  CHECK(s.grips[1].velocity_cm_s[0] == 0.0);
  CHECK(s.grips[1].velocity_cm_s[1] == -80.0);
  CHECK(s.time.step_fraction == 0.5);
  CHECK(s.time.end_ms == 1.5);  // a table's other keys are kept
  CHECK(s.damping.coefficient_per_s == 3.0);  // an absent table is made
  // A grip by index reaches the same element as by its edge.
  p.settings = {{"grip.1.velocity_cm_s[1]", -70}};
  CHECK(parse_scene(sweep::point_scene_text(read_file(kScene), kScene, p), "p.toml").grips[1].velocity_cm_s[1] == -70.0);
  // Paths that lead nowhere, and values that are not numbers, are refused here.
  for (const char* bad : {"material.britle.p", "grip.left.velocity_cm_s[1]", "grip.top.velocity_cm_s", "material.p",
                          "name", "grip.top.velocity_cm_s[2]", "lattice.spacing_cm.x", "material.3.p"}) {
    p.settings = {{bad, 1}};
    CHECK_THROWS_AS(sweep::point_scene_text(read_file(kScene), kScene, p), std::invalid_argument);
  }
}

TEST_CASE("sweep: product and zip of the axes, and their names", "[sweep]") {
  const std::vector<sweep::Axis> axes{{{"a.x", "a.y"}, {{1, 2}, {10, 20}}}, {{"b"}, {{0.5, 0.25, -3}}}};
  const auto product = sweep::plan_points(axes, false, 0);
  REQUIRE(product.size() == 6);
  CHECK(product[0].id == "a.x=1_a.y=10_b=0.5");
  CHECK(product[2].id == "a.x=1_a.y=10_b=-3");
  CHECK(product[5].id == "a.x=2_a.y=20_b=-3");
  const auto seeded = sweep::plan_points(axes, false, 3);
  REQUIRE(seeded.size() == 18);
  CHECK(seeded[4].id == "a.x=1_a.y=10_b=0.25_seed=2");
  CHECK_THROWS_AS(sweep::plan_points(axes, true, 0), std::invalid_argument);  // 2 and 3 values
  const auto zipped = sweep::plan_points({axes[0], {{"b"}, {{5, 6}}}}, true, 0);
  REQUIRE(zipped.size() == 2);
  CHECK(zipped[1].id == "a.x=2_a.y=20_b=6");
  CHECK_THROWS_AS(sweep::parse_set("p=3,x"), std::invalid_argument);
  CHECK_THROWS_AS(sweep::parse_set("p=3,3"), std::invalid_argument);
  CHECK_THROWS_AS(sweep::parse_set("p"), std::invalid_argument);
}

TEST_CASE("sweep: a misspelt key or a value out of range stops it before anything is written", "[sweep]") {
  TempDir tmp("sweep-bad");
  const fs::path out = tmp.path / "sw", err = tmp.path / "err.txt";
  CHECK(hlpm_cmd("sweep " + kScene + " --set material.brittle.pp=3,4 --out " + out.string(), err) == 2);
  CHECK(read_file(err).find("material[0].pp: 3: unknown key (did you mean \"p\"?)") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  // The second value is the bad one: still nothing runs.
  CHECK(hlpm_cmd("sweep " + kScene + " --set material.brittle.p=7,0.5 --out " + out.string(), err) == 2);
  CHECK(read_file(err).find("material.brittle.p=0.5") != std::string::npos);
  CHECK(read_file(err).find("material[0].p: 0.5: allowed range [1, 64]") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  CHECK(hlpm_cmd("sweep " + kScene + " --set material.soft.p=3 --out " + out.string(), err) == 2);
  CHECK(read_file(err).find("no [[material]] named \"soft\"") != std::string::npos);
  CHECK(hlpm_cmd("sweep " + kScene + " --set material.brittle.p=6,7 --with material.brittle.q=12 --out " + out.string(),
                 err) == 2);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("sweep: runs, table, continuation and --collect", "[sweep]") {
  TempDir tmp("sweep-run");
  const fs::path out = tmp.path / "sw", err = tmp.path / "err.txt";
  const std::string args = "sweep " + kScene +
                           " --set material.brittle.p=6,7 --with material.brittle.q=12,14 --set "
                           "'grip.top.velocity_cm_s[1]=40,80' --set time.end_ms=1.2 --jobs 2 --out " + out.string();
  REQUIRE(hlpm_cmd(args, err) == 0);
  const auto rows = read_csv_rows(out / "sweep.csv");
  REQUIRE(rows.size() == 4);
  std::map<std::string, int> combos;
  for (const auto& r : rows) {
    CHECK(r.at("status") == "completed");
    ++combos[r.at("material.brittle.p") + "/" + r.at("material.brittle.q") + "/" + r.at("grip.top.velocity_cm_s[1]")];
    // Each run directory is a normal one: its scene.toml is the point's scene, its summary the row's.
    const fs::path run = out / "runs" / r.at("run");
    const Scene s = load_scene((run / "scene.toml").string());
    CHECK(std::get<LennardJonesSpec>(s.materials[0].law).p == std::stod(r.at("material.brittle.p")));
    CHECK(s.grips[0].velocity_cm_s[1] == std::stod(r.at("grip.top.velocity_cm_s[1]")));
    CHECK(s.time.end_ms == 1.2);
    const auto summary = nlohmann::json::parse(read_file(run / "summary.json"));
    CHECK(std::stod(r.at("broken_bonds")) == summary["broken_bonds"].get<double>());
    CHECK(std::stod(r.at("end_time_ms")) == summary["end_time_ms"].get<double>());
    if (!summary["crack_initiation_time_ms"].is_null())
      CHECK(std::stod(r.at("crack_initiation_time_ms")) == summary["crack_initiation_time_ms"].get<double>());
  }
  CHECK(combos == std::map<std::string, int>{{"6/12/40", 1}, {"6/12/80", 1}, {"7/14/40", 1}, {"7/14/80", 1}});
  CHECK(fs::exists(out / "sweep.md"));
  CHECK(fs::exists(out / "plots" / "crack_initiation_time_ms__grip.top.velocity_cm_s.1.png"));
  CHECK(fs::exists(out / "plots" / "broken_bonds__material.brittle.q.png"));
  CHECK_FALSE(fs::exists(out / "plots" / "broken_bonds__time.end_ms.png"));  // one value: no plot
  const std::string table = read_file(out / "sweep.csv");

  // Stopped with one run missing: the same command runs that one only.
  const fs::path gone = out / "runs" / rows[1].at("run");
  const fs::path kept = out / "runs" / rows[0].at("run") / "summary.json";
  const auto kept_time = fs::last_write_time(kept);
  fs::remove_all(gone);
  REQUIRE(hlpm_cmd(args, err) == 0);
  CHECK(read_file(err).find("4 runs, 1 to do") != std::string::npos);
  CHECK(fs::last_write_time(kept) == kept_time);
  CHECK(read_file(out / "sweep.csv") == table);

  // The table from the run directories alone.
  fs::remove(out / "sweep.csv");
  REQUIRE(hlpm_cmd("sweep --collect " + out.string(), err) == 0);
  CHECK(read_file(out / "sweep.csv") == table);
  // Another sweep into the same directory is refused.
  CHECK(hlpm_cmd("sweep " + kScene + " --set material.brittle.p=5 --out " + out.string(), err) == 2);
}

TEST_CASE("sweep: GNU parallel over jobs.txt and the Slurm array give the pool's sweep.csv", "[sweep]") {
  REQUIRE(run_shell("command -v parallel >/dev/null") == 0);  // scripts/install-deps.sh installs it
  TempDir tmp("sweep-jobs");
  const fs::path err = tmp.path / "err.txt";
  const std::string sweep = "sweep " + kScene +
                            " --set material.brittle.p=6,7 --with material.brittle.q=12,14 --set "
                            "'grip.top.velocity_cm_s[1]=40,80' --set time.end_ms=1.2 --out ";
  const fs::path pool = tmp.path / "pool", par = tmp.path / "parallel", slurm = tmp.path / "slurm";
  REQUIRE(hlpm_cmd(sweep + pool.string() + " --jobs 2", err) == 0);
  const std::string table = read_file(pool / "sweep.csv");
  CHECK(table.find(",completed,") != std::string::npos);

  // GNU parallel, through an sshlogin file as on a cluster (":" is this host, 2 jobs at a time).
  REQUIRE(hlpm_cmd(sweep + par.string() + " --plan-only", err) == 0);
  CHECK_FALSE(fs::exists(par / "runs" / "material.brittle.p=6_material.brittle.q=12_grip.top.velocity_cm_s.1=40"));
  const std::string jobs = read_file(par / "jobs.txt");
  CHECK(std::count(jobs.begin(), jobs.end(), '\n') == 4);
  CHECK(jobs.find(" run ") != std::string::npos);
  write_file(tmp.path / "hosts", "2/:\n");
  REQUIRE(run_shell("parallel --will-cite --halt now,fail=1 --sshloginfile " + (tmp.path / "hosts").string() + " < " +
                    (par / "jobs.txt").string() + " >/dev/null 2>" + err.string()) == 0);
  REQUIRE(hlpm_cmd("sweep --collect " + par.string(), err) == 0);
  CHECK(read_file(par / "sweep.csv") == table);

  // The Slurm script's array body, once per task id, as sbatch would run it.
  REQUIRE(hlpm_cmd(sweep + slurm.string() + " --plan-only", err) == 0);
  const std::string script = read_file(slurm / "sweep.slurm");
  CHECK(script.find("#SBATCH --array=1-4\n") != std::string::npos);
  for (int id = 1; id <= 4; ++id)
    REQUIRE(run_shell("SLURM_ARRAY_TASK_ID=" + std::to_string(id) + " bash " + (slurm / "sweep.slurm").string() +
                      " >/dev/null 2>" + err.string()) == 0);
  CHECK(run_shell("SLURM_ARRAY_TASK_ID=5 bash " + (slurm / "sweep.slurm").string() + " >/dev/null 2>&1") == 2);
  REQUIRE(hlpm_cmd("sweep --collect " + slurm.string(), err) == 0);
  CHECK(read_file(slurm / "sweep.csv") == table);
  // Planned again once everything ran, the job list is empty: nothing is run twice.
  REQUIRE(hlpm_cmd(sweep + slurm.string() + " --plan-only", err) == 0);
  CHECK(read_file(slurm / "jobs.txt").empty());
  CHECK(read_file(slurm / "sweep.slurm").find("--array") == std::string::npos);
}

TEST_CASE("sweep: --seeds runs each point with every material's disorder seed 1..N", "[sweep][scatter]") {
  TempDir tmp("sweep-seeds");
  const fs::path err = tmp.path / "err.txt", out = tmp.path / "sw";
  // Without a [material.disorder] every seed would run the same scene: refused.
  CHECK(hlpm_cmd("sweep " + kScene + " --seeds 2 --out " + out.string(), err) == 2);
  CHECK(read_file(err).find("no material has a [material.disorder]") != std::string::npos);
  std::string text = read_file(kScene);
  const std::string at = "density_g_cm3 = 2.0\n";
  text.replace(text.find(at), at.size(), at + "\n[material.disorder]\ndistribution = \"weibull\"\nmodulus = 5\n");
  write_file(tmp.path / "disordered.toml", text);
  REQUIRE(hlpm_cmd("sweep " + (tmp.path / "disordered.toml").string() +
                       " --set material.brittle.disorder.modulus=5,10 --seeds 2 --jobs 2 --out " +
                       out.string(),
                   err) == 0);
  const auto rows = read_csv_rows(out / "sweep.csv");
  REQUIRE(rows.size() == 4);
  std::map<std::string, std::string> by_seed;
  for (const auto& r : rows) {
    CHECK(r.at("status") == "completed");
    const Scene s = load_scene((out / "runs" / r.at("run") / "scene.toml").string());
    REQUIRE(s.materials[0].disorder);
    CHECK(s.materials[0].disorder->seed == std::stod(r.at("seed")));
    CHECK(s.materials[0].disorder->weibull_modulus == std::stod(r.at("material.brittle.disorder.modulus")));
    by_seed[r.at("material.brittle.disorder.modulus") + "/" + r.at("seed")] = r.at("first_break_time_ms");
  }
  // Another seed is another body: its first bond breaks at another time.
  CHECK(by_seed.at("5/1") != by_seed.at("5/2"));
  CHECK(read_file(out / "sweep.md").find("Means over seeds") != std::string::npos);
  CHECK(read_file(out / "plots" / "broken_bonds__material.brittle.disorder.modulus.dat").find(" 2\n") !=
        std::string::npos);  // n = 2 seeds per point
}

TEST_CASE("sweep reporting: tables as CSV and markdown, gnuplot data blocks", "[sweep]") {
  report::Table t{{"run", "a"}, {{"x", "1"}, {"y", "", "extra"}}};
  CHECK(t.csv() == "run,a\nx,1\ny,,extra\n");
  // The rule is as wide as the widest line.
  CHECK(t.markdown() == "| run | a |\n|---|---|---|\n| x | 1 |\n| y |  | extra |\n");
  report::DataFile d{"x y", {{"1 2", "3 4"}, {"5 6"}}};
  CHECK(d.text() == "# x y\n1 2\n3 4\n\n\n5 6\n");
  CHECK(report::plot_command({"a", "b"}) == "plot a, \\\n     b");
}

TEST_CASE("sweep pool: each task once, the dearest first, no new task after a failure", "[sweep]") {
  CHECK(sweep::dearest_first({1, 5, 3, 5}) == std::vector<std::size_t>{1, 3, 2, 0});
  for (int jobs : {1, 3}) {
    INFO("jobs " << jobs);
    std::mutex m;
    std::vector<std::size_t> ran;
    sweep::PoolTasks tasks;
    tasks.run = [&](std::size_t i) {
      std::lock_guard lock(m);
      ran.push_back(i);
      return true;
    };
    sweep::run_pool({4, 2, 0, 1, 3}, jobs, tasks);
    std::sort(ran.begin(), ran.end());
    CHECK(ran == std::vector<std::size_t>{0, 1, 2, 3, 4});
    // One lane that fails stops it: with one job nothing runs after the failed task.
    ran.clear();
    tasks.run = [&](std::size_t i) {
      std::lock_guard lock(m);
      ran.push_back(i);
      return i != 2;
    };
    sweep::run_pool({4, 2, 0, 1, 3}, 1, tasks);
    CHECK(ran == std::vector<std::size_t>{4, 2});
    // A stop request: nothing starts.
    ran.clear();
    tasks.stopping = [] { return true; };
    sweep::run_pool({0, 1}, jobs, tasks);
    CHECK(ran.empty());
  }
}
