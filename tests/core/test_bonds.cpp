// Bond breaking (docs/model.md 3.1) and fracture density (Eq. 22), at edges and around a notch.
#include <catch2/catch.hpp>
#include <cmath>

#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {
constexpr double kR0 = 0.2;
}

TEST_CASE("a bond stretched past rd breaks and stays broken", "[bonds]") {
  const Material m = lj_material(7, 14, 1.5e12, 2.0, kR0);
  const auto& lj = m.law.get<LennardJonesLaw>();
  const double rd = lj.necking_length();
  auto sim = bonds_only(grid_body(m, kR0, 2, 1), 1e-9);
  State& s = sim->state();

  // Just short of rd: intact, pulling the pair together with the force of the law.
  s.x[1] = s.x[0] + 0.999 * rd;
  sim->step(false);
  CHECK(sim->broken_bonds() == 0);
  CHECK(s.fx[1] == Approx(lj.force(0.999 * rd)));

  // Past rd: breaks, once, with the energy phi(r) - phi(r0) it held.
  s.x[1] = s.x[0] + 1.001 * rd;
  sim->step(false);
  REQUIRE(sim->last_breaks().size() == 1);
  CHECK(sim->last_breaks()[0].energy == Approx(lj.potential(1.001 * rd) - lj.potential(kR0)).epsilon(1e-6));
  CHECK(s.fx[1] == 0.0);

  // Pushed back to r0 and below: no force, no second break event.
  for (double r : {kR0, 0.95 * kR0, 1.05 * kR0}) {
    s.x[1] = s.x[0] + r;
    s.vx[0] = s.vx[1] = 0;
    sim->step(false);
    CHECK(sim->last_breaks().empty());
    CHECK(s.fx[1] == 0.0);
    CHECK(s.fx[0] == 0.0);
  }
  CHECK(sim->broken_bonds() == 1);
  CHECK(sim->fracture_density(0) == 1.0);
}

TEST_CASE("forces obey Newton's third law and vanish at rest", "[bonds]") {
  const Material m = lj_material(5, 10, 7e11, 2.0, kR0);
  auto sim = bonds_only(grid_body(m, kR0, 7, 6), 1e-12);
  sim->step(false);
  for (std::size_t k = 0; k < sim->state().size(); ++k) {
    CHECK(std::abs(sim->state().fx[k]) < 1e-3);
    CHECK(std::abs(sim->state().fy[k]) < 1e-3);
  }
  // Displace one interior particle: the net force over the body is zero.
  State& s = sim->state();
  s.x[sim->body().lattice.index(3, 3)] += 0.01 * kR0;
  s.y[sim->body().lattice.index(3, 3)] -= 0.02 * kR0;
  sim->step(false);
  double fx = 0, fy = 0, fmax = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    fx += s.fx[k];
    fy += s.fy[k];
    fmax = std::max(fmax, std::hypot(s.fx[k], s.fy[k]));
  }
  CHECK(fmax > 0);
  CHECK(std::abs(fx) < 1e-10 * fmax);
  CHECK(std::abs(fy) < 1e-10 * fmax);
}

TEST_CASE("fracture density counts only original bonds, at edges and around the notch", "[bonds][fracture]") {
  // A 21-row strip with the plate's notch: rows 0-20, notch between rows 10 and 11 to x = 0.8 cm.
  const std::string text = R"(
name = "strip"
[lattice]
spacing_cm = 0.2
[[material]]
name = "brittle"
p = 7
q = 14
youngs_modulus_GPa = 150.706
density_g_cm3 = 2.0
[[region]]
material = "brittle"
x_cm = [0.0, 4.0]
rows = [0, 20]
[[notch]]
above_row = 10
x_cm = [0.0, 0.8]
[time]
end_ms = 1.0
)";
  Assembly a = assemble(parse_scene(text, "strip.toml"));
  Simulation& sim = *a.simulation;
  const Body& body = sim.body();
  const TriangularLattice& lat = body.lattice;
  // Interior 6, bottom/top edge 4, the notch faces 4 or 5 (the cut bonds never existed).
  CHECK(body.original_bonds[lat.index(10, 5)] == 6);
  CHECK(body.original_bonds[lat.index(10, 0)] == 4);
  CHECK(body.original_bonds[lat.index(10, 20)] == 4);
  CHECK(body.original_bonds[lat.index(2, 10)] == 4);  // row 10 face, two upward bonds cut
  CHECK(body.original_bonds[lat.index(2, 11)] == 4);  // row 11 face, two downward bonds cut
  CHECK(body.original_bonds[lat.index(4, 10)] == 5);  // the notch tip: one bond cut

  // Throw one particle of the lower notch face far away: all its bonds break.
  const std::size_t victim = lat.index(2, 10);
  sim.state().x[victim] += 10.0;
  sim.step(false);
  CHECK(sim.fracture_density(victim) == 1.0);
  CHECK(sim.broken_bonds() == body.original_bonds[victim]);
  // Each former neighbour lost one of its original bonds.
  const std::size_t neighbours[] = {lat.index(1, 10), lat.index(3, 10), lat.index(1, 9), lat.index(2, 9)};
  for (std::size_t k : neighbours) {
    INFO("neighbour " << k << " with " << int(body.original_bonds[k]) << " original bonds");
    CHECK(sim.fracture_density(k) == Approx(1.0 / body.original_bonds[k]));
  }
  // Particles across the notch were never bonded to it and stay intact.
  CHECK(sim.fracture_density(lat.index(2, 11)) == 0.0);
  CHECK(sim.fracture_density(lat.index(1, 11)) == 0.0);
  CHECK(sim.max_fracture_density() == 1.0);
}
