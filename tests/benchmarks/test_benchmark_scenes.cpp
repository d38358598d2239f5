// The benchmarks' CI variants (experiments/ci/, docs/validation.md): properties of what they
// do, measured from their breaks.csv by scripts/benchmark_measures.py, the script make validate
// measures the full benchmarks with.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support.hpp"

using namespace hlpm::test;

namespace {

// Runs experiments/ci/VARIANT.toml and measures it (kind: "branching" or "angle").
nlohmann::json measured(const std::string& variant, const std::string& kind, const TempDir& tmp) {
  const auto run = tmp.path / "run";
  REQUIRE(run_shell(hlpm_binary() + " run " + source_dir() + "/experiments/ci/" + variant + ".toml --quiet --out " +
                    run.string()) == 0);
  const auto json = tmp.path / "measures.json";
  REQUIRE(run_shell("python3 " + source_dir() + "/scripts/benchmark_measures.py " + kind + " " + run.string() + " > " +
                    json.string()) == 0);
  return nlohmann::json::parse(read_file(json));
}

}  // namespace

TEST_CASE("ci_branching_glass: the crack runs from the notch, below the Rayleigh speed, and branches", "[benchmarks]") {
  TempDir tmp("branching");
  const nlohmann::json m = measured("ci_branching_glass", "branching", tmp);
  INFO(m.dump(1));
  REQUIRE(m.contains("branch_x_cm"));
  CHECK(m["branchings"].get<int>() >= 1);
  // Ahead of the notch's tip at x = 5 cm, and well inside the plate.
  CHECK(m["branch_x_cm"].get<double>() > 5.5);
  CHECK(m["branch_x_cm"].get<double>() < 9.5);
  CHECK(m["branch_time_ms"].get<double>() > m["initiation_time_ms"].get<double>());
  const double before = m["speed_before_over_c_R"].get<double>();
  CHECK(before > 0.2);
  CHECK(before < 1.0);
}

TEST_CASE("ci_kalthoff_winkler: a crack leaves each notch tip at 60 to 95 degrees, the two mirror images", "[benchmarks]") {
  TempDir tmp("kalthoff");
  const nlohmann::json m = measured("ci_kalthoff_winkler", "angle", tmp);
  INFO(m.dump(1));
  REQUIRE(m["tips"].size() == 2);
  for (const auto& tip : m["tips"]) {
    REQUIRE(tip.contains("angle_deg"));
    // Published: about 70 degrees. The lattice gives 84.7 degrees at this r0 (0.2 cm), 79.9
    // at 0.1 cm and 69.8 at 0.05 cm (fits over 2 cm, docs/validation.md): the band holds the three.
    CHECK(tip["angle_deg"].get<double>() > 60.0);
    CHECK(tip["angle_deg"].get<double>() < 95.0);
  }
  // Away from the struck strip: the lower tip's crack downwards, the upper's upwards.
  CHECK(m["tips"][0]["toward"] == "-y");
  CHECK(m["tips"][1]["toward"] == "+y");
  CHECK(m["tips"][0]["angle_deg"].get<double>() == Approx(m["tips"][1]["angle_deg"].get<double>()).margin(1e-6));
}
