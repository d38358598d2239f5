// The rigid striker with mass (docs/model.md 4.1): a rebound from a rigid face against the
// closed form of its penalty springs, the momentum it exchanges with a free plate, its books,
// its checkpoint and the scene's refusals.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/rigid_indenter.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_loader.hpp"
#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {

constexpr double kR0 = 0.1;  // cm

// A 2 x 0.52 cm plate (21 particles a row, rows 0 to 6) at r0 = 0.1 cm, strong enough never to
// break here, with the tables `extra` adds.
std::string plate(const std::string& extra) {
  return R"(name = "indenter"
[lattice]
spacing_cm = 0.1
[[material]]
name = "plate"
law = "linear_brittle"
youngs_modulus_GPa = 3.0
tensile_strength_MPa = 2000
density_g_cm3 = 1.2
[[region]]
material = "plate"
x_cm = [0, 2.0]
rows = [0, 6]
)" + extra + R"(
[time]
end_ms = 0.5
)";
}

const RigidIndenter& indenter_of(const Simulation& sim) {
  for (const auto& e : sim.effects())
    if (const auto* i = dynamic_cast<const RigidIndenter*>(e.get())) return *i;
  throw std::runtime_error("no indenter");
}

double top_row_y() { return 6 * kR0 * std::sqrt(3.0) / 2.0; }

}  // namespace

TEST_CASE("indenter: a flat striker rebounds from a rigid face as its penalty springs' closed form says",
          "[indenter]") {
  // The top row held in y (a "hold" support) is a rigid face. A sharp-cornered flat 5 r0 wide,
  // centred on a top-row particle (row 6 is even: x = i r0), covers exactly 5 particles, whose
  // springs act in parallel: K = 5 k. The outer particles' corners lie r0/2 beyond the flat's
  // ends and touch only past an overlap of 0.29 r0, far more than this impact reaches. So the
  // contact is a linear spring: it lasts pi sqrt(M/K), peaks at v0 sqrt(M K) and returns v0.
  const double k = 3e9, M_per_t = 150.0, v0 = 100.0;  // dyn/cm, g/cm, cm/s
  const double gap = 0.01;                             // cm
  const double tip_y = top_row_y() + 0.5 * kR0 + gap;
  std::ostringstream extra;
  extra << "[[support]]\nedge = \"top\"\nkind = \"hold\"\n"
        << "[indenter]\nshape = \"flat\"\nwidth_cm = 0.5\nheight_cm = 0.5\nmass_per_thickness_g_per_cm = " << M_per_t
        << "\ntip_cm = [1.0, " << tip_y << "]\nvelocity_cm_s = [0, " << -v0 << "]\nstiffness_dyn_per_cm = " << k
        << "\n";
  Assembly a = assemble(parse_scene(plate(extra.str()), "flat.toml"));
  Simulation& sim = *a.simulation;
  const RigidIndenter& striker = indenter_of(sim);
  const double M = M_per_t * kR0;  // docs/model.md 4.1: the slice's thickness is r0
  const double K = 5 * k;
  const double dt = sim.time_step();
  double t_in = -1, t_out = -1, peak = 0, worst_balance = 0;
  std::size_t most = 0;
  while (t_out < 0 && sim.state().time < 0.5e-3) {
    sim.step(true);
    const IndenterReading& r = striker.reading();
    worst_balance = std::max(worst_balance, std::abs(sim.energy().balance_error()));
    peak = std::max(peak, r.contact_force[1]);
    most = std::max(most, r.contacts);
    if (r.contacts > 0 && t_in < 0) t_in = sim.energy().time;
    if (r.contacts == 0 && t_in >= 0) t_out = sim.energy().time;
  }
  REQUIRE(t_out > 0);
  CHECK(most == 5);
  const double omega = std::sqrt(K / M);
  INFO("dt " << dt << " s, omega dt " << omega * dt);
  CHECK(omega * dt < 0.05);
  // The first sample in and the first out bracket the contact to within a step either side.
  CHECK(t_in == Approx(gap / v0).margin(1.5 * dt));
  CHECK(t_out - t_in == Approx(std::numbers::pi / omega).margin(2.0 * dt));
  CHECK(peak == Approx(v0 * std::sqrt(M * K)).epsilon(2e-3));
  // Restitution: the leapfrog's switching of a spring on and off mid-step errs by (omega dt)^2.
  for (int i = 0; i < 5; ++i) sim.step(true);
  const double v_out = striker.reading().velocity[1];
  CHECK(v_out / v0 == Approx(1.0).margin(1e-3));
  CHECK(worst_balance < 1e-3);
  CHECK(sim.broken_bonds() == 0);
}

TEST_CASE("indenter: a cylinder on a free plate exchanges momentum exactly and keeps the books", "[indenter]") {
  // Nothing holds the plate: the contact's forces are equal and opposite, so the total momentum
  // M V + sum m v stays what the striker brought, to round-off, with the books balanced.
  const double M_per_t = 50.0, v0 = 200.0;
  const double tip_y = top_row_y() + 0.5 * kR0 + 0.005;
  std::ostringstream extra;
  extra << "[indenter]\nshape = \"cylinder\"\nradius_cm = 0.3\nmass_per_thickness_g_per_cm = " << M_per_t
        << "\ntip_cm = [1.0, " << tip_y << "]\nvelocity_cm_s = [0, " << -v0 << "]\n";
  Assembly a = assemble(parse_scene(plate(extra.str()), "cylinder.toml"));
  Simulation& sim = *a.simulation;
  const RigidIndenter& striker = indenter_of(sim);
  const double M = M_per_t * kR0;
  const double p0 = -M * v0;
  double worst_momentum = 0, worst_balance = 0;
  bool touched = false;
  // The plate (0.15 g) is lighter than the striker's slice (5 g): it is knocked ahead and met
  // again, so the check runs over the first 1,500 steps (0.6 ms), contacts and all.
  for (int n = 0; n < 1500; ++n) {
    sim.step(true);
    touched = touched || striker.reading().contacts > 0;
    const State& s = sim.state();
    double p = M * striker.half_step_velocity()[1];
    for (std::size_t k = 0; k < s.size(); ++k) p += s.mass[k] * s.vy[k];
    worst_momentum = std::max(worst_momentum, std::abs(p - p0) / std::abs(p0));
    worst_balance = std::max(worst_balance, std::abs(sim.energy().balance_error()));
  }
  REQUIRE(touched);
  CHECK(worst_momentum < 1e-12);
  CHECK(worst_balance < 2e-3);
  CHECK(sim.broken_bonds() == 0);
}

TEST_CASE("indenter: gravity's potential is in the books", "[indenter]") {
  // A striker falling freely under g: its velocity is v0 - g t and the books hold its weight's work.
  std::ostringstream extra;
  extra << "[indenter]\nshape = \"wedge\"\nhalf_angle_deg = 30\nradius_cm = 0.02\nheight_cm = 0.4\n"
        << "mass_per_thickness_g_per_cm = 10\ntip_cm = [1.0, 2.0]\nvelocity_cm_s = [0, -50]\ngravity_cm_s2 = 981000\n";
  Assembly a = assemble(parse_scene(plate(extra.str()), "wedge.toml"));
  Simulation& sim = *a.simulation;
  for (int n = 0; n < 400; ++n) sim.step(n % 10 == 0);
  sim.step(true);
  const RigidIndenter& striker = indenter_of(sim);
  const double t = sim.energy().time;
  CHECK(striker.reading().velocity[1] == Approx(-50 - 981000 * t).epsilon(1e-9));
  // Under a constant force the leapfrog keeps v(k)^2 + 2 g y(k) exactly, so the books' 1/2 M
  // v(k-1/2) v(k+1/2) sits M g^2 dt^2 / 8 below 1/2 M v(k)^2 from the second step on (the first
  // step books v(0) itself): the balance's error is that offset and nothing more.
  const double g_dt = 981000 * sim.time_step();
  CHECK(sim.energy().balance_error() == Approx(-g_dt * g_dt / (4 * 50.0 * 50.0)).epsilon(1e-6));
  CHECK(sim.energy().kinetic > 0);
}

TEST_CASE("indenter: a resumed run continues bitwise", "[indenter][checkpoint]") {
  std::ostringstream extra;
  extra << "[indenter]\nradius_cm = 0.3\nmass_per_thickness_g_per_cm = 20\ntip_cm = [1.0, "
        << top_row_y() + 0.06 << "]\nvelocity_cm_s = [0, -300]\n";
  const Scene scene = parse_scene(plate(extra.str()), "resume.toml");
  Assembly a = assemble(scene);
  for (int n = 0; n < 150; ++n) a.simulation->step(n % 25 == 0);
  Archive saved;
  a.simulation->save(saved);
  Assembly b = assemble(scene);
  b.simulation->restore(saved);
  std::size_t touching = 0;
  for (int n = 0; n < 150; ++n) {
    a.simulation->step(n % 25 == 0);
    b.simulation->step(n % 25 == 0);
    touching = std::max(touching, indenter_of(*a.simulation).reading().contacts);
  }
  INFO("tip " << indenter_of(*a.simulation).reading().tip[1] << " top row " << top_row_y());
  REQUIRE(touching > 0);
  CHECK(a.simulation->state().x == b.simulation->state().x);
  CHECK(a.simulation->state().vy == b.simulation->state().vy);
  CHECK(indenter_of(*a.simulation).reading().tip == indenter_of(*b.simulation).reading().tip);
  CHECK(indenter_of(*a.simulation).half_step_velocity() == indenter_of(*b.simulation).half_step_velocity());
}

TEST_CASE("indenter: refused where it starts inside the body or its outline cannot be built", "[indenter]") {
  CHECK_THROWS_WITH(assemble(parse_scene(plate("[indenter]\nradius_cm = 0.3\nmass_per_thickness_g_per_cm = 20\n"
                                               "tip_cm = [1.0, 0.5]\n"),
                                         "inside.toml")),
                    Catch::Contains("inside.toml") && Catch::Contains("indenter.tip_cm"));
  CHECK_THROWS_WITH(parse_scene(plate("[indenter]\nshape = \"flat\"\nwidth_cm = 0.2\nradius_cm = 0.2\nheight_cm = 1\n"
                                      "mass_per_thickness_g_per_cm = 20\ntip_cm = [1.0, 2.0]\n"),
                                "flat.toml"),
                    Catch::Contains("indenter.radius_cm") && Catch::Contains("half of width_cm"));
  CHECK_THROWS_WITH(parse_scene(plate("[indenter]\nradius_cm = 0.2\nmass_per_thickness_g_per_cm = 20\n"
                                      "tip_cm = [1.0, 2.0]\nvelocity_cm_s = [5, -100]\n"),
                                "guided.toml"),
                    Catch::Contains("indenter.velocity_cm_s") && Catch::Contains("guided"));
}
