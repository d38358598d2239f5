#include <catch2/catch.hpp>
#include <cmath>

#include "beam_scenes.hpp"
#include "core/contact.hpp"
#include "core/stable_step.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"
#include "support.hpp"

using namespace hlpm;

namespace {

constexpr double r0 = 0.05;

// The beam's linear material at 3 GPa, failure strain 0.02, rho 1.2 (docs/model.md 6.2).
Material beam_material() {
  Material m = test::linear_material(3e10, 0.02, 1.2, r0);
  m.name = "beam";
  return m;
}

// Two particles of the beam material two spacings apart in one row; the hole between them
// leaves them unbonded.
Body pair_body() {
  BodyDefinition def;
  def.spacing = r0;
  def.materials.push_back(beam_material());
  def.regions.push_back({0.0, 2 * r0, 0.0, 0.0, 0, false});
  def.regions.push_back({0.5 * r0, 1.5 * r0, -1.0, 1.0, 0, true});
  return build_body(def);
}

}  // namespace

TEST_CASE("beam: contact: unbonded particles driven at each other at ten times the load speed never pass", "[beam][contact]") {
  const double speed = 10 * 50.0;  // cm/s
  for (bool driven : {false, true}) {
    Body body = pair_body();
    REQUIRE(body.particle_count == 2);
    REQUIRE(body.bond_count == 0);
    const std::size_t a = 0, b = 2;
    std::vector<std::unique_ptr<Effect>> effects;
    const double m = particle_mass(1.2, r0);
    effects.push_back(std::make_unique<Contact>(body, 0.0, 0.3, m));
    const double dt = 0.9 * stable_time_step(effects);
    std::vector<PrescribedMotion> motions;
    // Driven: the left particle is pushed at the speed and keeps pushing after the impact.
    if (driven) motions.emplace_back("push", std::vector<std::uint32_t>{0}, true, true, speed, 0.0);
    SimulationOptions options;
    options.time_step = dt;
    options.max_compression = 0.1;
    Simulation sim(std::move(body), std::move(effects), std::move(motions), options);
    State& s = sim.state();
    s.vx[a] = speed;
    if (!driven) s.vx[b] = -speed;
    double closest = 1e9;
    const double duration = 6 * r0 / speed;
    for (int k = 0; k * dt < duration; ++k) {
      sim.step(false);
      closest = std::min(closest, s.x[b] - s.x[a]);
    }
    INFO((driven ? "driven" : "free") << " pair: closest approach " << closest / r0 << " r0");
    CHECK(closest > 0.9 * r0);  // the contact stiffness is that of a bond: a bond's strain, not a pass
    CHECK(s.x[b] > s.x[a]);
    if (!driven) {
      CHECK(s.vx[a] < 0);  // they bounced
      CHECK(s.vx[b] > 0);
    } else {
      CHECK(s.vx[b] > 0.99 * speed);  // pushed ahead of the driver
    }
  }
}

TEST_CASE("beam: contact: a bonded pair is left to its bond, once it breaks the faces repel", "[beam][contact]") {
  BodyDefinition def;
  def.spacing = r0;
  def.materials.push_back(beam_material());
  def.regions.push_back({0.0, r0, 0.0, 0.0, 0, false});
  Body body = build_body(def);
  REQUIRE(body.bond_count == 1);
  Contact c(body, 0.0, 0.3, particle_mass(1.2, r0));
  State s;
  s.resize(body.lattice.size());
  s.x = {0.0, 0.9 * r0};
  s.y = {0.0, 0.0};
  std::vector<BreakEvent> events;
  ForceContext ctx{s, events, 0.0};
  c.add_forces(ctx);
  CHECK(s.fx[0] == 0.0);
  events.push_back({0, 0.0, 0.0});  // the East bond of particle 0
  c.add_forces(ctx);
  CHECK(s.fx[0] == Approx(-3e10 * r0 * 0.1 * r0));
  CHECK(s.fx[1] == Approx(3e10 * r0 * 0.1 * r0));
  CHECK(c.potential_energy(s) == Approx(0.5 * 3e10 * r0 * std::pow(0.1 * r0, 2)));
}

TEST_CASE("beam: contact: a scene without it gets no contact effect and no grid", "[beam][contact]") {
  for (bool enabled : {false, true}) {
    const Scene scene = parse_scene(beam_test::small_beam(false, enabled), "small.toml");
    const Assembly a = assemble(scene);
    int found = 0;
    for (const auto& e : a.simulation->effects()) found += dynamic_cast<const Contact*>(e.get()) ? 1 : 0;
    CHECK(found == (enabled ? 1 : 0));
    CHECK(std::count(a.effect_names.begin(), a.effect_names.end(), "contact") == (enabled ? 1 : 0));
  }
}
