#include <catch2/catch.hpp>
#include <cmath>

#include "beam_scenes.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"

using namespace hlpm;

TEST_CASE("beam: supports hold v_y = 0, the load follows its displacement and its reaction is the bonds' pull", "[beam][load]") {
  const Scene scene = parse_scene(beam_test::small_beam(false, true), "small.toml");
  Assembly a = assemble(scene);
  REQUIRE(a.load);
  Simulation& sim = *a.simulation;
  const State& s = sim.state();
  const Body& body = sim.body();
  const TriangularLattice& lat = body.lattice;
  REQUIRE(sim.motions().size() == 3);
  const PrescribedMotion& load = sim.motions()[a.load->motion];
  CHECK(load.particles().size() == 2);  // the top row (odd: x = 1.45, 1.55) within [1.4, 1.6]
  const std::vector<double> x0 = s.x, y0 = s.y;

  const int steps = 3000;
  double support_x_moved = 0;
  for (int k = 0; k < steps; ++k) {
    sim.step(false);
    for (std::size_t m = 0; m < sim.motions().size(); ++m) {
      if (m == a.load->motion) continue;
      for (std::uint32_t p : sim.motions()[m].particles()) {
        REQUIRE(s.vy[p] == 0.0);
        REQUIRE(s.y[p] == y0[p]);
        support_x_moved = std::max(support_x_moved, std::abs(s.x[p] - x0[p]));
      }
    }
  }
  CHECK(support_x_moved > 0);  // rollers: x is free
  REQUIRE(sim.broken_bonds() == 0);
  const double t = s.time;
  for (std::uint32_t p : load.particles()) {
    CHECK(s.x[p] == x0[p]);
    CHECK(s.y[p] == Approx(y0[p] - 50.0 * t).epsilon(1e-12));
    CHECK(s.vy[p] == -50.0);
  }

  // One more force evaluation, then the reaction against a direct sum of the linear bond forces
  // on the patch (no bond is broken, so contact adds nothing).
  sim.step(false);
  const auto& law = body.materials[0].law.get<LinearBrittleLaw>();
  double pull_y = 0;
  // The step moved the positions after evaluating the forces; undo that drift to recover them.
  std::vector<double> px = s.x, py = s.y;
  for (std::size_t k = 0; k < s.size(); ++k) {
    px[k] -= sim.time_step() * s.vx[k];
    py[k] -= sim.time_step() * s.vy[k];
  }
  for (std::uint32_t p : load.particles()) {
    const int i = static_cast<int>(p % static_cast<std::size_t>(lat.nx)), j = static_cast<int>(p / static_cast<std::size_t>(lat.nx));
    for (int d = 0; d < kDirections; ++d)
      for (int side = 0; side < 2; ++side) {
        // side 0: p owns the bond; side 1: p is its partner.
        std::size_t owner = p, other = 0;
        if (side == 0) {
          const auto [pi, pj] = lat.partner(static_cast<BondDirection>(d), i, j);
          if (pi < 0 || pi >= lat.nx || pj >= lat.ny) continue;
          other = lat.index(pi, pj);
        } else {
          bool found = false;
          for (std::size_t q = 0; q < s.size() && !found; ++q) {
            const int qi = static_cast<int>(q % static_cast<std::size_t>(lat.nx)), qj = static_cast<int>(q / static_cast<std::size_t>(lat.nx));
            const auto [pi, pj] = lat.partner(static_cast<BondDirection>(d), qi, qj);
            if (pi >= 0 && pi < lat.nx && pj < lat.ny && lat.index(pi, pj) == p) {
              owner = q;
              found = true;
            }
          }
          if (!found) continue;
          other = owner;
          owner = p;
        }
        const std::size_t bond_owner = side == 0 ? p : other;
        if (!body.bond[d][bond_owner]) continue;
        const double dx = px[other] - px[owner], dy = py[other] - py[owner];
        const double r = std::hypot(dx, dy);
        pull_y += law.S0 * (r - law.r0) * dy / r;  // toward the partner when stretched
      }
  }
  const double reaction_y = sim.reaction(a.load->motion)[1];
  CHECK(reaction_y == Approx(-pull_y).epsilon(1e-9));
  CHECK(-reaction_y > 0);  // the patch pushes down on the beam
}
