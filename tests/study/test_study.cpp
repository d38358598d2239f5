// hlpm study end to end on a tiny plate: every file, the grid, honest missing events, and the
// dt errors falling with the step.
#include <catch2/catch.hpp>

#include <map>
#include <sstream>

#include "../csv_rows.hpp"
#include "../support.hpp"
#include "scene/scene_loader.hpp"
#include "study/study.hpp"

using namespace hlpm::test;
namespace fs = std::filesystem;

namespace {

const std::string kScene = source_dir() + "/tests/data/tiny_plate.toml";

int hlpm_cmd(const std::string& args) { return run_shell(hlpm_binary() + " " + args + " >/dev/null 2>&1"); }

}  // namespace

TEST_CASE("study writes every file, and its dt errors fall as the step falls", "[study]") {
  TempDir tmp("study");
  const fs::path dir = tmp.path / "study";
  REQUIRE(hlpm_cmd("study " + kScene + " --out " + dir.string() + " --dt-fractions 0.8,0.4,0.2,0.1 --refine 1,2 --quiet") ==
          0);
  for (const char* f : {"scene.toml", "study.csv", "study.md", "study.gp", "error_initiation_time.png",
                        "error_tip_1.png", "error_tip_4.png", "error_mean_crack_speed.png", "error_broken_bonds.png",
                        "error_peak_force.png", "error_energy_balance.png", "plots/initiation_time_dt.dat",
                        "plots/initiation_time_pareto.dat"})
    CHECK(fs::exists(dir / f));
  for (const char* run : {"dt0.8_r0x1", "dt0.1_r0x1", "dt0.9_r0x1", "dt0.9_r0x2", "dt0.8_r0x1_single", "dt0.9_r0x1_single"})
    for (const char* f : {"crack_tip.csv", "energy.csv", "summary.json"}) CHECK(fs::exists(dir / "runs" / run / f));
  // A PNG, not an empty file.
  CHECK(read_file(dir / "error_initiation_time.png").rfind("\x89PNG", 0) == 0);

  const auto rows = read_csv_rows(dir / "study.csv");
  // 4 on the dt axis, 2 on the r0 axis, single precision at the dt axis's 4 steps and the scene's 0.9.
  REQUIRE(rows.size() == 11);
  CHECK(rows.back().rbegin()->first != "");  // wall_s is a column of its own
  std::vector<std::map<std::string, std::string>> dt, single;
  for (const auto& r : rows) {
    CHECK(r.at("status") == "completed");
    if (r.at("axis") == "dt") dt.push_back(r);
    if (r.at("axis") == "precision") single.push_back(r);
    CHECK(r.at("precision") == (r.at("axis") == "precision" ? "single" : "double"));
  }
  REQUIRE(dt.size() == 4);
  REQUIRE(single.size() == 5);
  // Single precision's own error is below the time step's: at each coarse step, the single run's
  // initiation time lies within the double run's error against the reference from the double
  // run's, and its error against the reference is no larger than the double run's plus that.
  for (const auto& s : single) {
    for (std::size_t i = 0; i + 1 < dt.size(); ++i) {
      if (dt[i].at("step_fraction") != s.at("step_fraction")) continue;
      INFO(s.at("case"));
      const double err = std::stod(dt[i].at("initiation_error_ms"));
      REQUIRE(err > 0);
      CHECK(std::abs(std::stod(s.at("initiation_time_ms")) - std::stod(dt[i].at("initiation_time_ms"))) < err);
      CHECK(std::stod(s.at("initiation_error_ms")) <= 2 * err);
    }
  }
  CHECK(dt.back().at("reference") == "1");
  CHECK(dt.back().at("initiation_error_ms").empty());  // the reference has no error against itself
  // Coarse to fine: the initiation time's error against the finest step falls with every halving.
  for (std::size_t i = 0; i + 2 < dt.size(); ++i) {
    INFO(dt[i].at("case") << " -> " << dt[i + 1].at("case"));
    CHECK(std::stod(dt[i].at("initiation_error_ms")) > std::stod(dt[i + 1].at("initiation_error_ms")));
  }
  // The runs' own energy balance errors fall with every halving: after fracture (O(dt) per break)
  // and, on the intact lattice before the first break, with the leapfrog's order 2.
  for (std::size_t i = 0; i + 1 < dt.size(); ++i) {
    INFO(dt[i].at("case") << " -> " << dt[i + 1].at("case"));
    CHECK(std::abs(std::stod(dt[i].at("energy_balance_error"))) >
          std::abs(std::stod(dt[i + 1].at("energy_balance_error"))));
    const double before = std::stod(dt[i].at("energy_balance_error_before_break"));
    const double after = std::stod(dt[i + 1].at("energy_balance_error_before_break"));
    CHECK(std::log2(before / after) > 1.5);
  }
  // The lattice refinement halves r0 over the same geometry in cm: the region x = 0 to 4.1 cm
  // holds 21 particles a row at r0 = 0.2 cm, and at 0.1 cm 42 on even rows and 41 on odd rows
  // (regions hold the particles whose position lies in them).
  std::size_t coarse = 0, fine = 0;
  for (const auto& r : rows)
    if (r.at("axis") == "r0") (r.at("refinement") == "1" ? coarse : fine) = std::stoul(r.at("particles"));
  CHECK(coarse == 21 * 11);
  CHECK(fine == 11 * 42 + 10 * 41);

  const std::string md = read_file(dir / "study.md");
  CHECK(md.find("Observed orders") != std::string::npos);
  CHECK(md.find("## Precision") != std::string::npos);
  // Double precision is every axis's reference: a study without it is refused.
  CHECK(hlpm_cmd("study " + kScene + " --out " + (tmp.path / "single").string() + " --precision single --quiet") == 2);
  CHECK_FALSE(fs::exists(tmp.path / "single"));
  // Never over an existing study without --force.
  CHECK(hlpm_cmd("study " + kScene + " --out " + dir.string() + " --quiet") == 2);

  // Three runs at a time, the largest first: the same table, each run's wall time aside. The
  // cores are divided among the runs going, so the last runs take more threads midway; with the
  // parallel threshold this low their loops then split between threads.
  const fs::path three = tmp.path / "three";
  REQUIRE(run_shell("HLPM_MIN_PARALLEL_POINTS=64 " + hlpm_binary() + " study " + kScene + " --out " + three.string() +
                    " --dt-fractions 0.8,0.4,0.2,0.1 --refine 1,2 --quiet --jobs 3 >/dev/null 2>&1") == 0);
  const auto without_wall = [](const fs::path& csv) {
    std::istringstream in(read_file(csv));
    std::string out;
    for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
    return out;
  };
  const std::string one = without_wall(dir / "study.csv");
  CHECK(one.size() > 1000);
  CHECK(without_wall(three / "study.csv") == one);
  for (const char* run : {"dt0.1_r0x1", "dt0.9_r0x2", "dt0.8_r0x1_single"})
    CHECK(read_file(three / "runs" / run / "crack_tip.csv") == read_file(dir / "runs" / run / "crack_tip.csv"));
}

TEST_CASE("study: a missing event shows as missing, not as an error of 0", "[study]") {
  TempDir tmp("study-missing");
  const hlpm::Scene scene = hlpm::load_scene(kScene);
  hlpm::study::StudyOptions o;
  o.dt_fractions = {0.8, 0.4};
  o.refinements = {1, 2};
  o.single_precision = false;
  const auto cases = hlpm::study::plan(scene, o, nullptr);
  REQUIRE(cases.size() == 4);
  // Results as the runs could give them: the coarse step never initiates, its reference does;
  // neither lattice initiates.
  std::vector<hlpm::study::CaseResult> results(4);
  for (auto& r : results) {
    r.status = "completed";
    r.particles = 231;
    r.steps = 1000;
    r.wall_s = 1;
    r.tips = {{0.0, true, 0.7, 0.9}, {1.0, true, 0.7, 0.9}};
  }
  results[1].initiation_ms = 0.5;
  results[1].wall_s = 2;
  hlpm::study::write_study(tmp.path, scene, o, cases, results, {});
  const auto rows = read_csv_rows(tmp.path / "study.csv");
  REQUIRE(rows.size() == 4);
  CHECK(rows[0].at("initiation_time_ms") == "none");
  CHECK(rows[0].at("initiation_error_ms") == "missing");
  CHECK(rows[1].at("initiation_error_ms").empty());  // the reference
  CHECK(rows[2].at("initiation_error_ms").empty());  // no initiation in the run or its reference
  CHECK(read_file(tmp.path / "study.md").find("**missing**") != std::string::npos);
}

TEST_CASE("study: refining keeps E, (p, q) and the geometry in cm", "[study]") {
  const hlpm::Scene s = hlpm::load_scene(kScene);
  std::vector<std::string> notes;
  const hlpm::Scene r = hlpm::study::refine_scene(s, 2, &notes);
  CHECK(r.lattice.spacing_cm == Approx(0.1));
  CHECK(*r.materials[0].youngs_modulus_GPa() == *s.materials[0].youngs_modulus_GPa());
  CHECK(r.regions[0].y_cm == s.regions[0].y_cm);
  // The notch between rows 5 and 6 lies on row 11 of the finer lattice: moved half a pitch.
  REQUIRE(notes.size() == 1);
  const double pitch = 0.1 * std::sqrt(3.0) / 2.0;
  CHECK(std::abs(r.notches[0].from_cm[1] - s.notches[0].from_cm[1]) == Approx(pitch / 2));
  CHECK(std::fmod(r.notches[0].from_cm[1] / pitch, 1.0) == Approx(0.5));

  // A material given by G is given by the E it has at the scene's r0.
  hlpm::Scene g = s;
  auto& lj = std::get<hlpm::LennardJonesSpec>(g.materials[0].law);
  lj.youngs_modulus_GPa.reset();
  lj.G = 1.102e5;
  const hlpm::Scene gr = hlpm::study::refine_scene(g, 4, nullptr);
  REQUIRE(gr.materials[0].youngs_modulus_GPa());
  const double E = hlpm::lennard_jones_from_G(7, 14, 0.2, 1.102e5).youngs_modulus();
  CHECK(hlpm::material_from_spec(gr.materials[0], gr.lattice.spacing_cm).law.get<hlpm::LennardJonesLaw>().youngs_modulus() == Approx(E));
}
