// A row of bonds longer than the bond loop's whole vectors: its last bonds (the rest a vector
// does not fill, run with a widened mask) break and pull as the ones before them, with each
// bond's own strength under scatter, on both paths that sweep a row.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "support.hpp"
#include "core/bond_scatter.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {

constexpr double kR0 = 0.1;
constexpr int kParticles = 100;  // 99 East bonds in the row: 64 in whole vectors, 35 past them

// The row's bonds through the every-row path (add_forces) or the row pass.
void evaluate(AxialBonds& bonds, ForceContext& ctx, bool row_pass) {
  std::fill(ctx.state.fx.begin(), ctx.state.fx.end(), 0.0);
  std::fill(ctx.state.fy.begin(), ctx.state.fy.end(), 0.0);
  if (!row_pass) {
    bonds.add_forces(ctx);
    return;
  }
  bonds.begin_pass(false);
  bonds.sweep(ctx.state, 0);
  bonds.gather(0, ctx.state, nullptr, false);
  bonds.end_pass(ctx);
}

}  // namespace

TEST_CASE("a row's last bonds, past the loop's whole vectors, break and pull as the others", "[bonds][scatter]") {
  const double E = 3e10;
  Material m;
  m.name = "linear";
  m.density = 1.2;
  m.law = linear_brittle_from_modulus(kR0, E, 0.02 * E, 0.03 * E);
  const auto& law = m.law.get<LinearBrittleLaw>();
  const Body body = grid_body(m, kR0, kParticles, 1);
  REQUIRE(body.lattice.nx == kParticles);
  REQUIRE(body.lattice.ny == 1);
  const bool scattered = GENERATE(false, true);
  const Precision precision = GENERATE(Precision::Double, Precision::Single);
  const bool row_pass = GENERATE(false, true);
  INFO("scatter " << scattered << ", precision " << precision_name(precision) << ", row pass " << row_pass);
  BondScatter scatter;
  scatter.weibull_modulus = 8;
  scatter.seed = 3;
  AxialBonds bonds("bonds", body.lattice, m.law, body.bond, particle_mass(m.density, kR0), 0.5,
                   scattered ? &scatter : nullptr, precision);
  // Bond i (particles i and i+1) just past or just within its limits, in turn: stretched past
  // its own tensile length, within it, crushed past the compressive length, within it.
  std::vector<double> r(kParticles - 1);
  std::set<std::size_t> expected_broken;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double rt = bonds.break_length(0, i);
    const double factors[4] = {1.001 * rt, 0.999 * rt, 0.999 * law.rc, 1.001 * law.rc};
    r[i] = factors[i % 4];
    if (i % 4 == 0 || i % 4 == 2) expected_broken.insert(i);
  }
  if (scattered) CHECK(bonds.break_length(0, 90) != bonds.break_length(0, 91));  // each its own
  State s;
  s.resize(body.lattice.size());
  s.x[0] = 0;
  for (std::size_t i = 0; i < r.size(); ++i) s.x[i + 1] = s.x[i] + r[i];
  std::vector<BreakEvent> breaks;
  ForceContext ctx{s, breaks, 1e-9};
  const double tolerance = precision == Precision::Single ? 1e-5 : 1e-12;
  auto check_forces = [&] {
    for (std::size_t k = 0; k < s.size(); ++k) {
      // The owner takes -F of its bond, the partner +F (F < 0 pulls the pair together).
      double expected = 0;
      if (k < r.size() && !expected_broken.count(k)) expected -= law.force(r[k]);
      if (k > 0 && !expected_broken.count(k - 1)) expected += law.force(r[k - 1]);
      INFO("particle " << k);
      CHECK(s.fx[k] == Approx(expected).epsilon(tolerance).margin(tolerance * law.S0 * kR0));
      CHECK(s.fy[k] == 0.0);
    }
  };
  evaluate(bonds, ctx, row_pass);
  std::set<std::size_t> broken;
  for (const BreakEvent& b : breaks) broken.insert(body.lattice.unpack(b.slot).owner);
  CHECK(broken == expected_broken);
  check_forces();
  // At the same positions again: the broken stay broken, and no bond breaks twice.
  breaks.clear();
  evaluate(bonds, ctx, row_pass);
  CHECK(breaks.empty());
  check_forces();
  CHECK(bonds.intact_count() == r.size() - expected_broken.size());
}
