// The CI variants of the hole field and the indenter (experiments/ci/ci_plate_random_holes,
// ci_indenter): their references reproduced on one and two threads, byte for byte between the
// two, and what the references' own files show.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "compare_support.hpp"
#include "csv_rows.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace hlpm::test;

namespace {

double number(const std::map<std::string, std::string>& row, const std::string& column) {
  return std::stod(row.at(column));
}

}  // namespace

TEST_CASE("the hole-field and indenter variants reproduce their references, the same bytes on 1 and 2 threads",
          "[compare][holes][indenter]") {
  for (const std::string variant : {"ci_plate_random_holes", "ci_indenter"}) {
    INFO(variant);
    TempDir tmp("cmp-" + variant);
    const std::string scene = source_dir() + "/experiments/ci/" + variant + ".toml";
    const std::string run = hlpm_binary() + " run " + scene + " --quiet --out ";
    REQUIRE(run_shell(run + (tmp.path / "one").string() + " --threads 1") == 0);
    // Forced to split its few thousand points between the threads (support.hpp).
    REQUIRE(run_shell(split_threads() + run + (tmp.path / "two").string() + " --threads 2") == 0);
    CHECK(read_file(tmp.path / "two/summary.json").find("\"threads\": 2,") != std::string::npos);
    CHECK(compare(tmp.path / "one", reference(variant), tmp.path) == 0);
    INFO(read_file(tmp.path / "stdout"));
    for (const char* f : {"crack_tip.csv", "energy.csv", "cracks.csv", "frames/frame_000001.png"})
      CHECK(read_file(tmp.path / "one" / f) == read_file(tmp.path / "two" / f));
    const char* own = variant == "ci_indenter" ? "indenter.csv" : "holes.csv";
    CHECK(!read_file(tmp.path / "one" / own).empty());
    CHECK(read_file(tmp.path / "one" / own) == read_file(tmp.path / "two" / own));
  }
}

TEST_CASE("the hole-field reference: its circles keep their ligaments and its cracks start at holes",
          "[compare][reference][holes]") {
  // The scene: 5 holes of 0.2 cm, ligaments of 0.25 cm, in x [0, 3], y [0.5, 2.5].
  const fs::path ref = reference("ci_plate_random_holes");
  const auto holes = read_csv_rows(ref / "holes.csv");
  REQUIRE(holes.size() == 5);
  for (std::size_t i = 0; i < holes.size(); ++i) {
    const double x = number(holes[i], "x_cm"), y = number(holes[i], "y_cm"), r = number(holes[i], "radius_cm");
    CHECK(r == 0.2);
    CHECK(std::min({x - r, 3.0 - x - r, y - r - 0.5, 2.5 - y - r}) >= 0.25 - 1e-12);
    for (std::size_t j = 0; j < i; ++j) {
      const double d = std::hypot(x - number(holes[j], "x_cm"), y - number(holes[j], "y_cm"));
      CHECK(d - r - number(holes[j], "radius_cm") >= 0.25 - 1e-12);
    }
  }
  // The cracks of more than a few bonds that start within 0.05 ms of the first break all start
  // at a hole's edge (within two spacings): the holes concentrate the stress. (Later, once the
  // plate is cut, a grip's corner breaks too: crack 13 of the reference, at 0.39 ms.)
  const auto all = read_csv_rows(ref / "cracks.csv");
  REQUIRE(!all.empty());
  double first = 1e30;
  for (const auto& c : all) first = std::min(first, number(c, "start_time_ms"));
  std::size_t at_holes = 0, cracks = 0;
  for (const auto& c : all) {
    if (number(c, "broken_bonds") < 5 || number(c, "start_time_ms") > first + 0.05) continue;
    ++cracks;
    const double x = number(c, "start_x_cm"), y = number(c, "start_y_cm");
    for (const auto& h : holes)
      if (std::hypot(x - number(h, "x_cm"), y - number(h, "y_cm")) <= number(h, "radius_cm") + 0.1) {
        ++at_holes;
        break;
      }
  }
  CHECK(cracks >= 3);
  CHECK(at_holes == cracks);
}

TEST_CASE("the indenter reference: the striker hits at its drop velocity and loses momentum to the slice",
          "[compare][reference][indenter]") {
  const fs::path ref = reference("ci_indenter");
  const auto rows = read_csv_rows(ref / "indenter.csv");
  REQUIRE(rows.size() > 10);
  const auto summary = nlohmann::json::parse(read_file(ref / "summary.json"));
  const auto& ind = summary.at("indenter");
  // Before contact it falls freely at the scene's 1.91 m/s (no gravity).
  CHECK(number(rows.front(), "velocity_y_m_per_s") == Approx(-1.91).epsilon(1e-12));
  CHECK(ind.at("impact_velocity_m_per_s").get<double>() == Approx(-1.91).epsilon(0.01));
  // The impulse of the contact force over the samples is the striker's loss of momentum,
  // M dv with M = 657.9 g/cm x r0 (docs/model.md 4.1), to the samples' resolution.
  double impulse = 0;  // N s
  for (std::size_t i = 1; i < rows.size(); ++i)
    impulse += 0.5 * (number(rows[i], "contact_force_y_N") + number(rows[i - 1], "contact_force_y_N")) *
               (number(rows[i], "time_ms") - number(rows[i - 1], "time_ms")) * 1e-3;
  const double M_kg = 657.9 * 0.1 * 1e-3;
  const double dv = number(rows.back(), "velocity_y_m_per_s") - number(rows.front(), "velocity_y_m_per_s");
  CHECK(impulse > 0);
  CHECK(impulse == Approx(M_kg * dv).epsilon(0.05));
  CHECK(ind.at("peak_contact_force_N").get<double>() > 0);
  CHECK(summary.at("max_energy_balance_error").get<double>() < 0.1);
}
