// The benchmarks' loads (docs/model.md 4): a traction on an edge or a patch of it, and a grip
// on a patch of an edge; their forces, their reach and their energy books.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "core/edge_traction.hpp"
#include "scene/assemble.hpp"
#include "scene/builders.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_loader.hpp"

using namespace hlpm;

namespace {

// A 3 x 1.5 cm glass plate (r0 = 0.1 cm: 31 particles a row, rows 0 to 17) with the loads given.
std::string plate(const std::string& loads, double end_us = 20) {
  return R"(name = "loads"
[lattice]
spacing_cm = 0.1
[[material]]
name = "glass"
law = "linear_brittle"
youngs_modulus_GPa = 72.0
density_g_cm3 = 2.44
fracture_energy_J_m2 = 3.8
[[region]]
material = "glass"
x_cm = [0.0, 3.05]
rows = [0, 17]
[time]
end_ms = )" + std::to_string(end_us * 1e-3) +
         "\n" + loads;
}

Scene scene_of(const std::string& text) { return parse_scene(text, "loads.toml"); }

// Runs the scene to its end: the books at the last step, and the body's momentum (g cm/s).
// on_time: the time, s, of the steps that began in [on, off) times their kick (dt: the step
// is fixed and none of them is the first).
struct Outcome {
  EnergyReading energy;
  std::array<double, 2> momentum{0, 0};
  std::size_t broken = 0;
  double on_time = 0;
};
Outcome run_to_end(const Scene& scene, double on = 0, double off = 0) {
  Assembly a = assemble(scene);
  Simulation& sim = *a.simulation;
  const auto steps = static_cast<long>(std::ceil(scene.time.end_ms * 1e-3 / sim.time_step()));
  double on_time = 0;
  for (long k = 0; k < steps; ++k) {
    if (sim.state().time >= on && sim.state().time < off) on_time += sim.time_step();
    sim.step(k == 0 || k + 1 == steps);  // at 0 too: the books keep the initial energy
  }
  Outcome o;
  o.energy = sim.energy();
  const State& s = sim.state();
  for (std::size_t k = 0; k < s.size(); ++k) {
    o.momentum[0] += s.mass[k] * s.vx[k];
    o.momentum[1] += s.mass[k] * s.vy[k];
  }
  o.broken = sim.broken_bonds();
  o.on_time = on_time;
  return o;
}

}  // namespace

TEST_CASE("traction: each edge particle carries T h t, the whole edge T times its length in cells times r0",
          "[loads][traction]") {
  const Scene top = scene_of(plate("[[traction]]\nedge = \"top\"\ntraction_MPa = [0.0, 2.0]\n"));
  const Body body = build_scene_body(top);
  const Parts parts = build_tractions(top, body);
  REQUIRE(parts.effects.size() == 1);
  CHECK(parts.motions.empty());
  const auto* t = dynamic_cast<const EdgeTraction*>(parts.effects[0].effect.get());
  REQUIRE(t);
  CHECK(t->name() == "traction_top");
  // Row 17 is odd: 31 particles from x = 0.05 to 3.05 cm, 3.1 cm of cells.
  REQUIRE(t->particles().size() == 31);
  CHECK(t->force_per_particle()[0] == 0.0);
  CHECK(t->force_per_particle()[1] * 31 == Approx(2e7 * 3.1 * 0.1).epsilon(1e-12));

  // Along a left edge the step is the row pitch: 18 rows, 18 r0 sqrt(3)/2 of cells.
  const Scene left = scene_of(plate("[[traction]]\nedge = \"left\"\ny_cm = [0.0, 0.7]\ntraction_MPa = [-1.0, 0.0]\n"));
  const Parts lp = build_tractions(left, build_scene_body(left));
  const auto* l = dynamic_cast<const EdgeTraction*>(lp.effects.at(0).effect.get());
  REQUIRE(l);
  CHECK(l->particles().size() == 9);  // rows 0 to 8: y = 0 to 0.693 cm
  CHECK(l->force_per_particle()[0] == Approx(-1e7 * 0.1 * std::sqrt(3.0) / 2 * 0.1).epsilon(1e-12));

  // A scene without tractions builds none.
  const Scene none = scene_of(plate(""));
  CHECK(build_tractions(none, build_scene_body(none)).effects.empty());
}

TEST_CASE("traction: the body's momentum grows by the edge's force times the time it acts, and the books balance",
          "[loads][traction]") {
  // On from 2 us to 12 us, then off: the momentum after is the force times 10 us, whatever the
  // waves do inside; the work the force did is all in the body's kinetic and bond energy.
  const Scene s = scene_of(plate("[[traction]]\nedge = \"top\"\ntraction_MPa = [0.5, 2.0]\nfrom_ms = 0.002\nuntil_ms = 0.012\n"));
  const Outcome o = run_to_end(s, 2e-6, 12e-6);
  const double force_y = 2e7 * 3.1 * 0.1, force_x = 0.5e7 * 3.1 * 0.1;
  INFO("on for " << o.on_time << " s");
  CHECK(o.on_time == Approx(10e-6).epsilon(0.02));
  CHECK(o.momentum[1] == Approx(force_y * o.on_time).epsilon(1e-9));
  CHECK(o.momentum[0] == Approx(force_x * o.on_time).epsilon(1e-9));
  CHECK(o.broken == 0);
  CHECK(o.energy.external_work > 0);
  // Round-off and the bonds' geometric nonlinearity (the leapfrog's energy is an exact
  // invariant only of a linear lattice): about 1e-8 here.
  CHECK(std::abs(o.energy.balance_error()) < 1e-6);
}

TEST_CASE("traction: a load suddenly applied on both edges keeps the books to round-off", "[loads][traction]") {
  // The branching benchmark's load on a small plate: the jump at t = 0 and the waves it sends.
  const Scene s = scene_of(plate("[[traction]]\nedge = \"top\"\ntraction_MPa = [0.0, 2.0]\n"
                                 "[[traction]]\nedge = \"bottom\"\ntraction_MPa = [0.0, -2.0]\n"));
  const Outcome o = run_to_end(s);
  CHECK(o.broken == 0);
  CHECK(o.energy.external_work > 0);
  CHECK(std::abs(o.momentum[1]) < 1e-9 * 2e7 * 3.1 * 0.1 * 20e-6);
  // The first step's half kick has its own weights (EdgeTraction): with the trapezoid there
  // too, this plate's books were 1.9% off.
  CHECK(std::abs(o.energy.balance_error()) < 1e-6);
}

TEST_CASE("grip on a patch: only the particles of the edge in the range move, and its work is booked", "[loads][grip]") {
  // Slow enough that no bond breaks (a break's sudden loss of force costs the books their
  // exactness, docs/model.md 5).
  const Scene s = scene_of(plate("[[grip]]\nedge = \"left\"\ny_cm = [0.5, 1.0]\nvelocity_cm_s = [20.0, 0.0]\n"));
  Assembly a = assemble(s);
  const Simulation& sim = *a.simulation;
  REQUIRE(sim.motions().size() == 1);
  const auto& particles = sim.motions()[0].particles();
  // Rows 6 to 11 (y = 0.52 to 0.95 cm), their first particles.
  CHECK(particles.size() == 6);
  const TriangularLattice& lat = sim.body().lattice;
  for (const std::uint32_t k : particles) {
    CHECK(lat.position(k)[1] >= 0.5);
    CHECK(lat.position(k)[1] <= 1.0);
    CHECK(lat.position(k)[0] <= 0.05 + 1e-12);
  }
  const Outcome o = run_to_end(s);
  CHECK(o.broken == 0);
  CHECK(o.energy.external_work > 0);
  CHECK(std::abs(o.energy.balance_error()) < 1e-6);
}

TEST_CASE("grip on a patch: hold_tangential = false holds only the component normal to the edge", "[loads][grip]") {
  const Scene s = scene_of(plate("[[grip]]\nedge = \"left\"\ny_cm = [0.5, 1.0]\nvelocity_cm_s = [20.0, 0.0]\n"
                                 "hold_tangential = false\n"
                                 "[[grip]]\nedge = \"top\"\nvelocity_cm_s = [0.0, 5.0]\nhold_tangential = false\n"));
  Assembly a = assemble(s);
  const auto& motions = a.simulation->motions();
  REQUIRE(motions.size() == 2);
  CHECK(motions[0].holds_x());
  CHECK_FALSE(motions[0].holds_y());
  CHECK_FALSE(motions[1].holds_x());
  CHECK(motions[1].holds_y());
  const Outcome o = run_to_end(s);
  CHECK(o.broken == 0);
  CHECK(std::abs(o.energy.balance_error()) < 1e-6);
}

TEST_CASE("loads: a patch on the wrong axis, an empty patch and a zero traction are refused by name", "[loads]") {
  auto message = [](const std::string& loads) {
    try {
      assemble(scene_of(plate(loads)));
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  CHECK_THAT(message("[[traction]]\nedge = \"left\"\nx_cm = [0.0, 1.0]\ntraction_MPa = [1.0, 0.0]\n"),
             Catch::Contains("x_cm") && Catch::Contains("only with edge"));
  CHECK_THAT(message("[[traction]]\nedge = \"top\"\ntraction_MPa = [0.0, 0.0]\n"),
             Catch::Contains("traction_MPa") && Catch::Contains("non-zero"));
  CHECK_THAT(message("[[traction]]\nedge = \"right\"\ny_cm = [5.0, 6.0]\ntraction_MPa = [1.0, 0.0]\n"),
             Catch::Contains("traction.y_cm") && Catch::Contains("at least one particle"));
  CHECK_THAT(message("[[grip]]\nedge = \"top\"\nx_cm = [8.0, 9.0]\nvelocity_cm_s = [0.0, 1.0]\n"),
             Catch::Contains("grip.x_cm"));
  CHECK_THAT(message("[[traction]]\nedge = \"top\"\ntraction_MPa = [0.0, 1.0]\nfrom_ms = 0.01\nuntil_ms = 0.005\n"),
             Catch::Contains("until_ms"));
  CHECK_THAT(message("[[grip]]\nedge = \"left\"\nvelocity_cm_s = [10.0, 1.0]\nhold_tangential = false\n"),
             Catch::Contains("velocity_cm_s") && Catch::Contains("0 along the edge (y)"));
}
