// A plate's bonds stepping alone (forces, kick and drift in one pass) against the separate
// passes: the same bits at every step, through breaks, samples and a shortened step.
#include <catch2/catch.hpp>

#include <cstring>

#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("stepping alone gives the bits of the separate force, kick and drift passes", "[core][step]") {
  Scene scene = load_scene(source_dir() + "/experiments/ci/ci_plate_brittle.toml");
  // A small compression allowance, so that the guard shortens the step during the run: that
  // step is redone from the state the fused pass left untouched.
  scene.time.max_compression = 0.02;
  Assembly fused = assemble(scene), split = assemble(scene);
  split.simulation->allow_step_alone(false);
  REQUIRE(fused.simulation->steps_alone());
  REQUIRE_FALSE(split.simulation->steps_alone());
  Simulation& a = *fused.simulation;
  Simulation& b = *split.simulation;
  std::size_t breaks = 0;
  for (int k = 0; a.state().time < scene.time.end_ms * 1e-3; ++k) {
    const bool measure = k % 50 == 0;
    a.step(measure);
    b.step(measure);
    REQUIRE(a.last_breaks().size() == b.last_breaks().size());
    breaks += a.last_breaks().size();
    if (measure) {
      REQUIRE(a.energy().kinetic == b.energy().kinetic);
      REQUIRE(a.energy().potential == b.energy().potential);
      REQUIRE(a.energy().external_work == b.energy().external_work);
    }
  }
  const State& sa = a.state();
  const State& sb = b.state();
  CHECK(same_bits(sa.x, sb.x));
  CHECK(same_bits(sa.y, sb.y));
  CHECK(same_bits(sa.vx, sb.vx));
  CHECK(same_bits(sa.vy, sb.vy));
  CHECK(same_bits(sa.fx, sb.fx));
  CHECK(same_bits(sa.fy, sb.fy));
  CHECK(a.time_step() == b.time_step());
  // The run exercised what it claims to: bonds broke and the guard shortened the step.
  CHECK(breaks > 100);
  CHECK(a.step_changes() >= 1);
  CHECK(a.step_changes() == b.step_changes());
}

TEST_CASE("the beam's bonds step alone while its contact is idle, and the same bits through its breaks", "[core][step]") {
  Scene scene = load_scene(source_dir() + "/experiments/ci/ci_beam_bare.toml");
  Assembly fused = assemble(scene), split = assemble(scene);
  split.simulation->allow_step_alone(false);
  REQUIRE(fused.simulation->steps_alone());
  REQUIRE(fused.simulation->effects().size() == 2u);  // the bonds and the contact
  Simulation& a = *fused.simulation;
  Simulation& b = *split.simulation;
  std::size_t breaks = 0;
  for (int k = 0; a.state().time < scene.time.end_ms * 1e-3; ++k) {
    const bool measure = k % 50 == 0;
    a.step(measure);
    b.step(measure);
    REQUIRE(a.last_breaks().size() == b.last_breaks().size());
    breaks += a.last_breaks().size();
    if (measure) REQUIRE(a.energy().potential == b.energy().potential);
  }
  CHECK(same_bits(a.state().x, b.state().x));
  CHECK(same_bits(a.state().y, b.state().y));
  CHECK(same_bits(a.state().vx, b.state().vx));
  CHECK(same_bits(a.state().vy, b.state().vy));
  CHECK(breaks > 10);
  CHECK_FALSE(a.effects().back()->idle_without_breaks());  // the contact woke with the first break
}
