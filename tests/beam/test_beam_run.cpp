#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("beam run: load_displacement.csv, crack_tip.csv and the beam's summary keys", "[beam][run]") {
  const fs::path out = fs::temp_directory_path() / "hlpm_test_beam_small";
  const std::string cmd = std::string(HLPM_BINARY) + " run " HLPM_SOURCE_DIR "/tests/beam/data/beam_small.toml --out " +
                          out.string() + " --force --quiet";
  REQUIRE(std::system(cmd.c_str()) == 0);

  std::ifstream csv(out / "load_displacement.csv");
  std::string header;
  std::getline(csv, header);
  CHECK(header ==
        "time_ms,load_displacement_cm,load_N,midspan_bottom_deflection_cm,broken_bonds_beam,broken_bonds_layer,"
        "interface_broken_bonds,support_reaction_N,load_filtered_N,midspan_relative_deflection_cm");
  std::string line, last;
  int rows = 0;
  while (std::getline(csv, line)) {
    last = line;
    ++rows;
  }
  CHECK(rows > 100);
  CHECK(fs::exists(out / "crack_tip.csv"));

  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  REQUIRE(j["status"] == "completed");
  for (const char* key : {"peak_load_N", "displacement_at_peak_cm", "energy_absorbed_J", "broken_bonds_by_material",
                          "interface_broken_bonds", "crack_entered_layer"})
    CHECK(j.contains(key));
  CHECK(j["peak_load_N"].get<double>() > 0);
  CHECK(j["displacement_at_peak_cm"].get<double>() > 0);
  CHECK(j["displacement_at_peak_cm"].get<double>() <= 400.0 * 2.0e-3 + 1e-9);
  // The work summed every step and the area under the sampled curve are the same integral.
  CHECK(j["energy_absorbed_J"].get<double>() > 0);
  CHECK(j["energy_absorbed_sampled_J"].get<double>() == Approx(j["energy_absorbed_J"].get<double>()).epsilon(0.05));
  CHECK(j["crack_entered_layer"].is_boolean());
  const auto by = j["broken_bonds_by_material"];
  const std::size_t total = by["beam"].get<std::size_t>() + by["layer"].get<std::size_t>() +
                            j["interface_broken_bonds"].get<std::size_t>();
  CHECK(total == j["broken_bonds"].get<std::size_t>());
  CHECK(total > 0);  // 400 cm/s breaks this beam within 2 ms

  // cracks.csv: every broken bond in exactly one crack, at most one main crack, and that one
  // the crack nearest the mouth.
  std::ifstream cracks(out / "cracks.csv");
  std::getline(cracks, header);
  CHECK(header ==
        "crack_id,role,start_time_ms,start_x_cm,start_y_cm,tip_x_cm,tip_y_cm,x_min_cm,x_max_cm,y_min_cm,y_max_cm,"
        "length_cm,mouth_distance_cm,broken_bonds,interface_broken_bonds,materials");
  std::size_t bonds = 0, mains = 0, rows_read = 0;
  double main_distance = 1e300, nearest = 1e300, previous_start = -1;
  while (std::getline(cracks, line)) {
    std::vector<std::string> cell;
    std::stringstream in(line);
    for (std::string c; std::getline(in, c, ',');) cell.push_back(c);
    if (line.back() == ',') cell.emplace_back();
    REQUIRE(cell.size() == 16);
    CHECK(std::stoul(cell[0]) == rows_read++);
    const double start = std::stod(cell[2]), distance = std::stod(cell[12]);
    CHECK(start >= previous_start);
    previous_start = start;
    bonds += std::stoul(cell[13]);
    nearest = std::min(nearest, distance);
    if (cell[1] == "main") {
      ++mains;
      main_distance = distance;
    } else {
      CHECK(cell[1] == "secondary");
    }
  }
  CHECK(bonds == j["broken_bonds"].get<std::size_t>());
  CHECK(mains <= 1);
  if (mains == 1) CHECK(main_distance == nearest);
  if (mains == 1) CHECK(j["final_tip_x_cm"].is_number());
  const auto& effects = j["effects"];
  CHECK(std::find(effects.begin(), effects.end(), "contact") != effects.end());
  CHECK(std::find(effects.begin(), effects.end(), "prescribed_motion(load)") != effects.end());
}
