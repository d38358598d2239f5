// The notched cohesive beam of experiments/ci/ci_beam_cohesive.toml (docs/model.md 3.7): its
// reference, what the reference shows (a crack from the notch tip under a softening load),
// its energy books, and a resume from a checkpoint that carries the bonds' damage.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <cmath>
#include <cstring>
#include <map>

#include "compare/compare_support.hpp"
#include "csv_rows.hpp"
#include "core/units.hpp"
#include "io/checkpoint_file.hpp"
#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;
namespace fs = std::filesystem;

namespace {

const std::string kVariant = "ci_beam_cohesive";

fs::path scene_path() { return fs::path(source_dir()) / "experiments/ci" / (kVariant + ".toml"); }

// A column of a CSV the run wrote, as numbers (an empty cell as NaN).
std::vector<double> column(const std::vector<std::map<std::string, std::string>>& rows, const std::string& name) {
  std::vector<double> out;
  for (const auto& row : rows) {
    const auto it = row.find(name);
    INFO("no column " << name);
    REQUIRE(it != row.end());
    out.push_back(it->second.empty() ? std::nan("") : std::stod(it->second));
  }
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("the cohesive CI beam reproduces its reference for 1 and 2 threads, the same bytes", "[cohesive][compare]") {
  TempDir tmp("cmp-cohesive");
  REQUIRE(run_shell(hlpm_binary() + " run " + scene_path().string() + " --quiet --threads 1 --out " +
                    (tmp.path / "run1").string()) == 0);
  CHECK(compare(tmp.path / "run1", reference(kVariant), tmp.path) == 0);
  INFO(read_file(tmp.path / "stdout") + read_file(tmp.path / "stderr"));
  REQUIRE(run_shell(split_threads() + hlpm_binary() + " run " + scene_path().string() + " --quiet --threads 2 --out " +
                    (tmp.path / "run2").string()) == 0);
  for (const char* f : {"energy.csv", "load_displacement.csv", "crack_tip.csv", "frames/frame_000001.png"})
    CHECK(read_file(tmp.path / "run1" / f) == read_file(tmp.path / "run2" / f));
}

TEST_CASE("the cohesive beam reference: the load softens before a bond breaks, a crack grows from the notch tip",
          "[cohesive][reference]") {
  const toml::table scene = toml::parse_file((reference(kVariant) / "scene.toml").string());
  const double r0 = scene["lattice"]["spacing_cm"].value_or(0.0);
  const auto* notches = scene["notch"].as_array();
  REQUIRE(notches);
  const auto& notch = *(*notches)[0].as_table();
  const double notch_x = notch["to_cm"][0].value_or(0.0), notch_tip_y = notch["to_cm"][1].value_or(0.0);
  REQUIRE(r0 > 0);
  REQUIRE(notch_tip_y > 0);
  const auto summary = nlohmann::json::parse(read_file(reference(kVariant) / "summary.json"));

  // The first bond breaks at the notch's tip.
  CHECK(std::abs(summary["first_break_x_cm"].get<double>() - notch_x) < r0);
  CHECK(summary["first_break_y_cm"].get<double>() > notch_tip_y - 0.5 * r0);
  CHECK(summary["first_break_y_cm"].get<double>() < notch_tip_y + 1.5 * r0);

  // The load peaks while every bond is still intact (the bonds at the notch tip soften first),
  // then falls without a step: no sample loses more than a tenth of the peak, and by the end
  // most of it is gone.
  const auto rows = read_csv_rows(reference(kVariant) / "load_displacement.csv");
  const auto time = column(rows, "time_ms"), load = column(rows, "load_filtered_N");
  const auto broken = column(rows, "broken_bonds_mortar");
  const auto peak = std::max_element(load.begin(), load.end());
  const auto at_peak = static_cast<std::size_t>(peak - load.begin());
  INFO("peak " << *peak << " N at " << time[at_peak] << " ms");
  CHECK(broken[at_peak] == 0);
  CHECK(time[at_peak] < summary["first_break_time_ms"].get<double>());
  for (std::size_t i = at_peak + 1; i < load.size(); ++i) CHECK(load[i - 1] - load[i] < 0.1 * *peak);
  CHECK(load.back() < 0.4 * *peak);
  CHECK(load.back() > 0);

  // The main crack grows up from the notch along its line.
  const auto tips = read_csv_rows(reference(kVariant) / "crack_tip.csv");
  const auto tip_x = column(tips, "tip_x_cm"), tip_y = column(tips, "tip_y_cm"), bonds = column(tips, "broken_bonds");
  double highest = 0;
  for (std::size_t i = 0; i < tip_x.size(); ++i) {
    if (!(bonds[i] > 0) || std::isnan(tip_x[i])) continue;
    CHECK(std::abs(tip_x[i] - notch_x) < 2 * r0);
    highest = std::max(highest, tip_y[i]);
  }
  CHECK(highest > notch_tip_y + r0);
}

TEST_CASE("the cohesive beam's books balance, its bonds dissipating about G_F over the ligament", "[cohesive][energy]") {
  const Scene scene = load_scene(scene_path().string());
  Assembly a = assemble(scene);
  Simulation& sim = *a.simulation;
  double worst = 0;
  for (std::int64_t k = 0; sim.state().time < scene.time.end_ms * units::s_per_ms; ++k) {
    sim.step(k % 200 == 0);
    if (k % 200 == 0) worst = std::max(worst, std::abs(sim.energy().balance_error()));
  }
  sim.step(true);
  const EnergyReading& e = sim.energy();
  INFO("work " << e.external_work << " dissipated " << e.dissipated << " released " << e.released << " erg");
  // Without the softening bonds' dissipation in the books the error would be most of the work.
  CHECK(worst < 1e-4);
  CHECK(std::abs(e.balance_error()) < 1e-4);
  // The bonds break at zero force: they release nothing, and their damage dissipated the rest.
  CHECK(e.released < 1e-3 * e.dissipated);
  // The work of fracture (RILEM's measure of G_F): the energy dissipated over the ligament's
  // area, (depth - notch) times the thickness t = r0. By the end the load has fallen below 40%
  // of its peak (previous test): most of the ligament has cracked. 0.84 at 4 ms.
  const auto& spec = std::get<CohesiveSpec>(scene.materials.front().law);
  const double r0 = scene.lattice.spacing_cm;
  const double depth = (scene.regions.front().y_cm[1] - scene.regions.front().y_cm[0]);
  const double ligament = depth - scene.notches.front().to_cm[1];
  const double expected = spec.fracture_energy_J_m2 * units::erg_per_cm2_per_J_per_m2 * ligament * r0;
  const double ratio = e.dissipated / expected;
  INFO("dissipated / (G_F ligament t) = " << ratio);
  CHECK(ratio > 0.5);
  CHECK(ratio < 1.5);
}

TEST_CASE("the cohesive beam resumes bitwise from a checkpoint, which carries each bond's damage", "[cohesive][checkpoint]") {
  TempDir tmp("cohesive-checkpoint");
  const Scene scene = load_scene(scene_path().string());
  Assembly a = assemble(scene);
  // Into the softening: the bonds at the notch tip are damaged, none broken yet.
  while (a.simulation->state().time < 1.6e-3) a.simulation->step(false);
  REQUIRE(a.simulation->broken_bonds() == 0);
  Archive saved;
  a.simulation->save(saved);
  const CheckpointHeader header{"0123456789abcdef", scene_path().string(), "{}", a.simulation->state().time,
                                a.simulation->state().step};
  write_checkpoint(tmp.path / "checkpoint.h5", saved, header);
  CheckpointHeader read_header;
  const Archive read = read_checkpoint(tmp.path / "checkpoint.h5", read_header);
  // The bonds' histories, one array a direction (core/axial_bonds.cpp names them).
  std::vector<std::string> histories;
  for (const auto& [name, array] : read.arrays())
    if (name.find("cohesive_bonds(mortar)/history_") != std::string::npos) histories.push_back(name);
  REQUIRE(histories.size() == kDirections);

  Assembly b = assemble(scene);
  b.simulation->restore(read);
  // The same checkpoint with every bond's damage forgotten (each history back at the peak
  // strain): what a checkpoint without the histories would resume to.
  Archive forgotten = read;
  const double peak =
      material_from_spec(scene.materials.front(), scene.lattice.spacing_cm).law.get<CohesiveLaw>().peak_strain;
  for (const std::string& name : histories) {
    auto h = std::get<std::vector<double>>(forgotten.arrays().at(name));
    std::fill(h.begin(), h.end(), peak);
    forgotten.set(name, h);
  }
  Assembly c = assemble(scene);
  c.simulation->restore(forgotten);

  for (int k = 0; k < 4000; ++k)
    for (Assembly* s : {&a, &b, &c}) s->simulation->step(k % 100 == 0);
  const State& sa = a.simulation->state();
  CHECK(same_bits(sa.x, b.simulation->state().x));
  CHECK(same_bits(sa.vy, b.simulation->state().vy));
  CHECK(a.simulation->energy().dissipated == b.simulation->energy().dissipated);
  CHECK(a.simulation->broken_bonds() == b.simulation->broken_bonds());
  Archive again_a, again_b;
  a.simulation->save(again_a);
  b.simulation->save(again_b);
  CHECK(again_a.arrays() == again_b.arrays());
  // Without the damage the beam goes on differently.
  CHECK_FALSE(same_bits(sa.x, c.simulation->state().x));
}
