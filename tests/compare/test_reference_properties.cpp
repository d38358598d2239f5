// What tests/reference/ records, checked against the geometry of the scenes it was run from,
// the grip force its energy.csv records and closed forms, not against another run of hlpm nor
// against hlpm's own summary: `hlpm compare` only asks whether a run matches its reference, so
// a reference that locked in a wrong answer (a tip stuck at the notch, a beam's main crack at a
// support) would pass every comparison. These checks read the references' own files.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "compare_support.hpp"
#include "support.hpp"

using namespace hlpm::test;
namespace fs = std::filesystem;

namespace {

// The named columns of a CSV with a header line; an empty cell reads as NaN.
std::vector<std::vector<double>> read_columns(const fs::path& csv, const std::vector<std::string>& names) {
  std::istringstream in(read_file(csv));
  std::string line;
  REQUIRE(std::getline(in, line));
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  }
  std::vector<int> index;
  for (const auto& n : names) {
    const auto it = std::find(header.begin(), header.end(), n);
    INFO(csv.string() << " has no column " << n);
    REQUIRE(it != header.end());
    index.push_back(static_cast<int>(it - header.begin()));
  }
  std::vector<std::vector<double>> cols(names.size());
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream r(line);
    for (std::string cell; std::getline(r, cell, ',');) cells.push_back(cell);
    cells.resize(header.size());
    for (std::size_t k = 0; k < index.size(); ++k) {
      const std::string& c = cells[index[k]];
      cols[k].push_back(c.empty() ? std::nan("") : std::stod(c));
    }
  }
  return cols;
}

double span_end(const toml::table& scene, const char* table, std::size_t which) {
  const auto* regions = scene[table].as_array();
  REQUIRE(regions);
  double x = 0;
  for (const auto& r : *regions) x = std::max(x, (*r.as_table())["x_cm"][which].value_or(0.0));
  return x;
}

// The first time after initiation at which the grips' force (energy.csv's grip_force_N) is
// below 10% of its peak over the whole run, the strip's physical sign of being cut through;
// none when it never is.
std::optional<double> grip_force_drop_ms(const fs::path& energy_csv, double initiation_ms) {
  const auto cols = read_columns(energy_csv, {"time_ms", "grip_force_N"});
  REQUIRE(cols[0].size() > 10);
  const double peak = *std::max_element(cols[1].begin(), cols[1].end());
  REQUIRE(peak > 0);
  for (std::size_t i = 0; i < cols[0].size(); ++i)
    if (cols[0][i] >= initiation_ms && cols[1][i] < 0.1 * peak) return cols[0][i];
  return std::nullopt;
}

// The Rayleigh speed of a plate's lattice from its scene alone, m/s: central springs S0 = E r0
// (the paper's calibration, no angular springs at nu = 1/3) on particles of mass
// rho sqrt(3)/2 r0^3 give c_L^2 = 9/(4 sqrt(3)) E/rho and c_S = c_L/sqrt(3) (lambda = mu), for
// which the Rayleigh equation's root is c_R = c_S sqrt(2 - 2/sqrt(3)).
double rayleigh_speed_m_per_s(const toml::table& scene) {
  const auto* materials = scene["material"].as_array();
  REQUIRE(materials);
  REQUIRE(materials->size() == 1);
  const toml::table& m = *(*materials)[0].as_table();
  REQUIRE(!m.contains("law"));
  REQUIRE(!m.contains("poisson_ratio"));
  REQUIRE(!m.contains("calibration"));
  const double E = m["youngs_modulus_GPa"].value_or(0.0) * 1e10;  // dyn/cm^2
  const double rho = m["density_g_cm3"].value_or(0.0);
  REQUIRE(E > 0);
  REQUIRE(rho > 0);
  const double c_S = std::sqrt(9.0 / (4.0 * std::sqrt(3.0)) * E / rho / 3.0);
  return c_S * std::sqrt(2.0 - 2.0 / std::sqrt(3.0)) / 100.0;
}

}  // namespace

TEST_CASE("each plate reference's crack tip crosses its plate when the strip lets go", "[compare][reference]") {
  for (const std::string variant : {"ci_plate_brittle", "ci_plate_ductile"}) {
    INFO(variant);
    const toml::table scene = toml::parse_file((reference(variant) / "scene.toml").string());
    const double r0 = scene["lattice"]["spacing_cm"].value_or(0.0);
    const double width = span_end(scene, "region", 1);
    const double notch_end = span_end(scene, "notch", 1);
    REQUIRE(r0 > 0);
    REQUIRE(width > 0);
    const auto cols = read_columns(reference(variant) / "crack_tip.csv", {"time_ms", "tip_x_cm", "broken_bonds"});
    // The tip only moves forward.
    double farthest = 0;
    for (std::size_t i = 0; i < cols[1].size(); ++i) {
      if (std::isnan(cols[1][i])) continue;
      CHECK(cols[1][i] >= farthest - 1e-12);
      farthest = std::max(farthest, cols[1][i]);
    }
    // Every reference cracks: bonds break and the tip leaves the notch.
    const auto first_break = std::find_if(cols[2].begin(), cols[2].end(), [](double b) { return b > 0; });
    REQUIRE(first_break != cols[2].end());
    const double initiation_ms = cols[0][static_cast<std::size_t>(first_break - cols[2].begin())];
    CHECK(farthest > notch_end + 2 * r0);
    const std::optional<double> drop_ms = grip_force_drop_ms(reference(variant) / "energy.csv", initiation_ms);
    const auto summary = nlohmann::json::parse(read_file(reference(variant) / "summary.json"));
    // hlpm's own record of the drop agrees with the grip force's (one sample is 0.01 ms).
    CHECK(summary["grip_force_drop_time_ms"].is_number() == drop_ms.has_value());
    if (drop_ms && summary["grip_force_drop_time_ms"].is_number())
      CHECK(std::abs(summary["grip_force_drop_time_ms"].get<double>() - *drop_ms) < 1e-9);
    if (drop_ms) {
      // The strip no longer carries the grips' load, so a crack runs through it: the tip is
      // within two spacings of the far edge (odd rows reach half a spacing past the region).
      CHECK(farthest > width - 2 * r0);
      CHECK(farthest < width + 2 * r0);
      CHECK(summary["cut_through_time_ms"].is_number());
      // ...at a speed between zero and the lattice's Rayleigh speed, both hlpm's mean and the
      // tip's from the notch to the far edge over the time from the first break to the drop.
      const double c_R = rayleigh_speed_m_per_s(scene);
      const double mean = summary["mean_crack_speed_m_per_s"].get<double>();
      INFO("Rayleigh speed " << c_R << " m/s, mean crack speed " << mean << " m/s");
      CHECK(mean > 0);
      CHECK(mean < c_R);
      const double tip_speed = (farthest - notch_end) / (*drop_ms - initiation_ms) * 10;  // cm/ms to m/s
      INFO("the tip's speed, notch to far edge: " << tip_speed << " m/s");
      CHECK(tip_speed > 0);
      CHECK(tip_speed < c_R);
    } else {
      // The strip still carries its load: the crack has not cut it.
      CHECK(farthest < width - 2 * r0);
      CHECK(summary["cut_through_time_ms"].is_null());
    }
  }
}

TEST_CASE("the beam reference's main crack is under the load", "[compare][reference]") {
  const std::string variant = "ci_beam_bare";
  const toml::table scene = toml::parse_file((reference(variant) / "scene.toml").string());
  const double load_x = 0.5 * (scene["load"]["x_cm"][0].value_or(0.0) + scene["load"]["x_cm"][1].value_or(0.0));
  const auto* regions = scene["region"].as_array();
  REQUIRE(regions);
  const double r0 = scene["lattice"]["spacing_cm"].value_or(0.0);
  const auto& rows = (*(*regions)[0].as_table())["rows"];
  const double depth = (rows[1].value_or(0) - rows[0].value_or(0)) * r0 * std::sqrt(3.0) / 2;
  REQUIRE(depth > 0);
  const auto cols = read_columns(reference(variant) / "crack_tip.csv", {"tip_x_cm", "tip_y_cm", "broken_bonds"});
  // Once the main crack has broken bonds, its tip stays within one beam depth of the load line
  // (a flexural crack under a mid-span load runs up towards the load, zigzagging by a few
  // spacings), and it grows from the bottom face towards the top.
  bool cracked = false;
  double highest = 0;
  for (std::size_t i = 0; i < cols[0].size(); ++i) {
    if (!(cols[2][i] > 0) || std::isnan(cols[0][i])) continue;
    cracked = true;
    INFO("sample " << i << ": tip at x = " << cols[0][i] << " cm, load at " << load_x << " cm");
    CHECK(std::abs(cols[0][i] - load_x) < depth);
    highest = std::max(highest, cols[1][i]);
  }
  CHECK(cracked);
  CHECK(highest > 2 * r0);
  // The first bond to break is a bottom-row bond within r0 of the load line: the flexural
  // crack, not the supports or the load patch.
  const auto summary = nlohmann::json::parse(read_file(reference(variant) / "summary.json"));
  REQUIRE(summary["first_break_x_cm"].is_number());
  CHECK(std::abs(summary["first_break_x_cm"].get<double>() - load_x) <= r0);
  CHECK(summary["first_break_y_cm"].get<double>() < 0.5 * r0 * std::sqrt(3.0) / 2);
}
