// Energy balance on the paper's plate up to crack initiation (docs/model.md 5).
#include <catch2/catch.hpp>
#include <cmath>

#include "core/run_loop.hpp"
#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {
struct Collect final : RunObserver {
  std::vector<Sample> samples;
  void on_sample(const Sample& s, const Simulation&) override { samples.push_back(s); }
};
}  // namespace

TEST_CASE("brittle plate: the grips' work equals kinetic plus bond energy within 1% until initiation",
          "[energy][plate]") {
  Scene scene = load_scene(source_dir() + "/experiments/notched_plate_brittle.toml");
  scene.time.end_ms = 1.7;  // the main crack starts at about 1.6 ms
  Assembly a = assemble(scene);
  Collect c;
  const RunSummary summary = run(*a.simulation, *a.tracker, a.control, c);
  REQUIRE(summary.failure.empty());
  REQUIRE(summary.crack_initiation_time.has_value());
  std::size_t checked = 0;
  for (const Sample& s : c.samples) {
    if (s.crack.broken_bonds > 0) break;
    const EnergyReading& e = s.energy;
    if (s.time < 0.1e-3) continue;  // the work is still tiny next to the grips' own kinetic energy
    const double stored = e.kinetic + e.potential - e.initial;
    INFO("t = " << s.time * 1e3 << " ms, work " << e.external_work << " erg, stored " << stored << " erg");
    CHECK(std::abs(stored - e.external_work) <= 0.01 * e.external_work);
    CHECK(e.released == 0.0);
    ++checked;
  }
  CHECK(checked > 100);
  // The balance holds far better than 1%: report it so a regression shows.
  const Sample& last_intact = *std::find_if(c.samples.rbegin(), c.samples.rend(),
                                            [](const Sample& s) { return s.crack.broken_bonds == 0; });
  WARN("balance error just before initiation: " << last_intact.energy.balance_error());
  CHECK(std::abs(last_intact.energy.balance_error()) < 1e-3);
}
