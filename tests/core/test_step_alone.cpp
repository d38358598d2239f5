// A plate's bonds stepping alone (forces, kick and drift in one pass) against the separate
// passes: the same bits at every step, through breaks, samples and a shortened step, in either
// precision.
#include <catch2/catch.hpp>

#include <cstring>

#include "support.hpp"
#include "../beam/beam_scenes.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// One scene assembled twice: `fused` may step its bonds alone, `split` keeps the separate passes.
struct FusedAndSplit {
  Assembly fused, split;
  explicit FusedAndSplit(const Scene& scene) : fused(assemble(scene)), split(assemble(scene)) {
    split.simulation->allow_step_alone(false);
  }
};

// One step of each, sampled alike; both break the same number of bonds. Returns that number.
std::size_t step_both(Simulation& a, Simulation& b, bool measure) {
  a.step(measure);
  b.step(measure);
  REQUIRE(a.last_breaks().size() == b.last_breaks().size());
  return a.last_breaks().size();
}

// Steps both until a reaches end_s, every 50th step sampled, calling check(measure, breaks so
// far) after each step. Returns the bonds broken.
template <class Check>
std::size_t step_both_until(Simulation& a, Simulation& b, double end_s, Check&& check) {
  std::size_t breaks = 0;
  for (int k = 0; a.state().time < end_s; ++k) {
    const bool measure = k % 50 == 0;
    breaks += step_both(a, b, measure);
    check(measure, breaks);
  }
  return breaks;
}

}  // namespace

TEST_CASE("stepping alone gives the bits of the separate force, kick and drift passes", "[core][step][precision]") {
  Scene scene = load_scene(source_dir() + "/experiments/ci/ci_plate_brittle.toml");
  // In either precision of the bond forces (docs/model.md 2.1).
  scene.time.precision = GENERATE(Precision::Double, Precision::Single);
  INFO("precision " << precision_name(scene.time.precision));
  // A small compression allowance, so that the guard shortens the step during the run: that
  // step is redone from the state the fused pass left untouched.
  scene.time.max_compression = 0.02;
  FusedAndSplit pair(scene);
  Assembly& fused = pair.fused;
  Assembly& split = pair.split;
  REQUIRE(fused.simulation->steps_alone());
  REQUIRE_FALSE(split.simulation->steps_alone());
  Simulation& a = *fused.simulation;
  Simulation& b = *split.simulation;
  const std::size_t breaks = step_both_until(a, b, scene.time.end_ms * 1e-3, [&](bool measure, std::size_t) {
    if (!measure) return;
    REQUIRE(a.energy().kinetic == b.energy().kinetic);
    REQUIRE(a.energy().potential == b.energy().potential);
    REQUIRE(a.energy().external_work == b.energy().external_work);
  });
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
  // On supports that hold, so the bonds and the contact are its only effects.
  scene.supports[0].kind = scene.supports[1].kind = SupportKind::Hold;
  scene.supports[0].x_cm = std::array<double, 2>{0.0, 0.2};
  scene.supports[1].x_cm = std::array<double, 2>{12.5, 12.7};
  FusedAndSplit pair(scene);
  Assembly& fused = pair.fused;
  Assembly& split = pair.split;
  REQUIRE(fused.simulation->steps_alone());
  REQUIRE(fused.simulation->effects().size() == 2u);  // the bonds and the contact
  Simulation& a = *fused.simulation;
  Simulation& b = *split.simulation;
  const std::size_t breaks = step_both_until(a, b, scene.time.end_ms * 1e-3, [&](bool measure, std::size_t) {
    if (measure) REQUIRE(a.energy().potential == b.energy().potential);
  });
  CHECK(same_bits(a.state().x, b.state().x));
  CHECK(same_bits(a.state().y, b.state().y));
  CHECK(same_bits(a.state().vx, b.state().vx));
  CHECK(same_bits(a.state().vy, b.state().vy));
  CHECK(breaks > 10);
  CHECK_FALSE(a.effects().back()->idle_without_breaks());  // the contact woke with the first break
}

TEST_CASE("the beam on its rollers steps alone, onto the rollers' forces, with the same bits", "[core][step]") {
  // The rollers' forces depend on the positions alone: they are evaluated first, and the bonds'
  // pass adds onto them, as the separate passes do.
  const Scene scene = load_scene(source_dir() + "/experiments/ci/ci_beam_bare.toml");
  FusedAndSplit pair(scene);
  Simulation& a = *pair.fused.simulation;
  Simulation& b = *pair.split.simulation;
  REQUIRE(a.steps_alone());
  REQUIRE(a.effects().front()->name() == "rigid_tools");
  double reaction = 0;
  const std::size_t breaks = step_both_until(a, b, scene.time.end_ms * 1e-3, [&](bool measure, std::size_t) {
    if (measure) REQUIRE(a.energy().potential == b.energy().potential);
    std::array<double, 2> ra{0, 0}, rb{0, 0};
    a.effects().front()->add_support_reaction(ra);
    b.effects().front()->add_support_reaction(rb);
    REQUIRE(ra[1] == rb[1]);
    reaction = std::max(reaction, ra[1]);
  });
  CHECK(same_bits(a.state().x, b.state().x));
  CHECK(same_bits(a.state().y, b.state().y));
  CHECK(same_bits(a.state().vx, b.state().vx));
  CHECK(same_bits(a.state().fy, b.state().fy));
  CHECK(reaction > 0);  // the rollers carried the beam
  CHECK(breaks > 10);
}

TEST_CASE("a ramped load moves the same bits stepping alone, along its profile", "[core][step]") {
  // The plate pulled by a ramped load on its top edge, its bottom edge held: the ramp's
  // velocities change every step, and the fused pass must drift them as the separate one does.
  Scene scene = load_scene(source_dir() + "/experiments/ci/ci_plate_brittle.toml");
  scene.grips.clear();
  SupportSpec bottom;
  bottom.edge = Edge::Bottom;
  scene.supports = {bottom};
  LoadSpec load;
  load.edge = Edge::Top;
  load.velocity_cm_s = {0.0, 400.0};
  load.ramp_ms = 0.5;
  scene.load = load;
  scene.time.max_compression = 0.02;
  FusedAndSplit pair(scene);
  Assembly& fused = pair.fused;
  Assembly& split = pair.split;
  REQUIRE(fused.simulation->steps_alone());
  Simulation& a = *fused.simulation;
  Simulation& b = *split.simulation;
  const std::uint32_t k = a.motions()[fused.load->motion].particles().front();
  const double y0 = a.state().y[k];
  double worst_balance = 0;
  const std::size_t breaks = step_both_until(a, b, 1.5e-3, [&](bool measure, std::size_t broken) {
    if (!measure) return;
    REQUIRE(a.energy().kinetic == b.energy().kinetic);
    REQUIRE(a.energy().external_work == b.energy().external_work);
    // Before the first break: a bond breaking far from rest takes an energy the books value
    // at its own step, which is what moves the balance afterwards, ramp or not.
    if (a.state().time > 0.2e-3 && broken == 0) worst_balance = std::max(worst_balance, std::abs(a.energy().balance_error()));
  });
  CHECK(same_bits(a.state().y, b.state().y));
  CHECK(same_bits(a.state().vy, b.state().vy));
  // The load's particles are where the profile puts them: 0.5 t^2 / T for t < T, then t - T/2.
  const double t = a.state().time, T = 0.5e-3;
  CHECK(a.state().y[k] - y0 == Approx(400.0 * (t - 0.5 * T)).epsilon(1e-9));
  CHECK(worst_balance > 0);
  CHECK(worst_balance < 1e-4);
  CHECK(breaks > 0);
}

TEST_CASE("a layered beam's three bond groups step alone together, with the bits of the separate passes",
          "[core][step]") {
  // The beam's bonds, the layer's and the interface's: one row pass, each group adding onto the
  // ones before it, the last that reaches a row advancing it. Loaded fast, so that bonds of two
  // groups break within the run and the contact wakes.
  std::string text = beam_test::small_beam(true, true);
  const std::string slow = "velocity_cm_s = [0.0, -50.0]";
  text.replace(text.find(slow), slow.size(), "velocity_cm_s = [0.0, -500.0]");
  const Scene scene = parse_scene(text, "small_layered_beam.toml");
  FusedAndSplit pair(scene);
  Simulation& a = *pair.fused.simulation;
  Simulation& b = *pair.split.simulation;
  REQUIRE(a.steps_alone());
  int groups = 0;
  for (const auto& e : a.effects()) groups += e->phase() == EffectPhase::Bonds;
  REQUIRE(groups == 3);
  const std::size_t breaks = step_both_until(a, b, scene.time.end_ms * 1e-3, [&](bool measure, std::size_t) {
    if (!measure) return;
    REQUIRE(a.energy().kinetic == b.energy().kinetic);
    REQUIRE(a.energy().potential == b.energy().potential);
    REQUIRE(a.energy().dissipated == b.energy().dissipated);
  });
  CHECK(same_bits(a.state().x, b.state().x));
  CHECK(same_bits(a.state().y, b.state().y));
  CHECK(same_bits(a.state().vx, b.state().vx));
  CHECK(same_bits(a.state().vy, b.state().vy));
  CHECK(breaks > 10);
  // The beam's bonds and the interface's broke (the layer's held).
  int broke = 0;
  bool interface_broke = false;
  for (const auto& e : a.effects())
    if (const auto* g = dynamic_cast<const AxialBonds*>(e.get())) {
      const bool some = g->intact_count() < g->bond_count();
      broke += some;
      interface_broke = interface_broke || (some && g->name().rfind("interface_bonds", 0) == 0);
    }
  CHECK(broke >= 2);
  CHECK(interface_broke);
}
