// The crack tracker (docs/model.md 5) on synthetic cracks: bonds broken by hand along known paths.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/crack_tracker.hpp"
#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {

constexpr double kR0 = 0.2;
const double kPitch = kR0 * std::sqrt(3.0) / 2.0;

// A strip of the brittle material, `rows` rows high, optionally with the plate's notch
// (between rows 10 and 11, to x = 0.8 cm).
Body strip(double length, int rows, bool notch) {
  BodyDefinition def;
  def.spacing = kR0;
  def.materials = {lj_material(7, 14, 1.5e12, 2.0, kR0)};
  Region r;
  r.x_max = length;
  r.y_max = (rows - 1) * kPitch;
  def.regions = {r};
  const double y = 10.5 * kPitch;
  if (notch) def.notches = {{0.0, y, 0.8, y}};
  return build_body(def);
}

Body notched_strip() { return strip(20.0, 21, true); }

// The slot of the bond that crosses the gap above row `row` with its midpoint at x.
std::uint32_t crossing_slot(const Body& body, int row, double x) {
  const TriangularLattice& lat = body.lattice;
  for (int d = 1; d < kDirections; ++d)
    for (int i = 0; i < lat.nx; ++i) {
      const auto [pi, pj] = lat.partner(static_cast<BondDirection>(d), i, row);
      if (pi < 0 || pi >= lat.nx) continue;
      const double mx = 0.5 * (lat.x(i, row) + lat.x(pi, pj));
      if (std::abs(mx - x) < 1e-9) return static_cast<std::uint32_t>(d * lat.size() + lat.index(i, row));
    }
  FAIL("no bond crosses above row " << row << " at x = " << x);
  return 0;
}

// Breaks the bonds crossing the gap above `row` with midpoints from x0 to x1 (step r0/2).
void break_along(CrackTracker& t, const Body& body, int row, double x0, double x1) {
  for (double x = x0; x <= x1 + 1e-9; x += kR0 / 2) t.add({crossing_slot(body, row, x), 0.0, 0.0});
}

}  // namespace

TEST_CASE("tracker: before any break the notch is the main crack", "[tracker]") {
  const Body body = notched_strip();
  CrackTracker t(body, 0.0, 10.5 * kPitch, 1.0, 0.0);
  const CrackReading r = t.read();
  CHECK(r.main_crack);
  CHECK(r.broken_bonds == 0);
  CHECK(t.main_crack_bonds() == 0);
  CHECK(r.tip_x == Approx(0.75));  // the last cut bond's midpoint
  CHECK(r.tip_y == Approx(10.5 * kPitch));
  CHECK(r.length_projected == Approx(0.75));
  CHECK(t.far_edge() == Approx(20.1));  // odd rows end half a spacing further
}

TEST_CASE("tracker: a straight crack from the notch", "[tracker]") {
  const Body body = notched_strip();
  CrackTracker t(body, 0.0, 10.5 * kPitch, 1.0, 0.0);
  break_along(t, body, 10, 0.85, 6.05);
  const CrackReading r = t.read();
  CHECK(r.broken_bonds == 53);
  CHECK(t.main_crack_bonds() == 53);
  CHECK(r.tip_x == Approx(6.05));
  CHECK(r.tip_y == Approx(10.5 * kPitch));
  CHECK(r.length_projected == Approx(6.05));
  CHECK(r.length_path == Approx(6.05));
  CHECK(r.roughness == Approx(0.0).margin(1e-12));
  CHECK(r.microcracks_ahead == 0);
  CHECK(r.clusters == 1);
}

TEST_CASE("tracker: a zigzag crack and detached microcracks", "[tracker]") {
  const Body body = notched_strip();
  CrackTracker t(body, 0.0, 10.5 * kPitch, 1.0, 0.0);
  // Notch on gap A (above row 10, 8 midpoints to 0.75), then 16 on gap B (above row 9), then
  // 8 on gap A: symmetric about x = 1.6, so the path's least-squares line is the mean line and
  // every point is half a row pitch from it.
  break_along(t, body, 9, 0.85, 2.35);
  break_along(t, body, 10, 2.45, 3.15);
  CrackReading r = t.read();
  CHECK(r.broken_bonds == 24);
  CHECK(r.clusters == 1);
  CHECK(r.tip_x == Approx(3.15));
  CHECK(r.tip_y == Approx(10.5 * kPitch));
  CHECK(r.length_projected == Approx(3.15));
  // 0.05 from the mouth, 29 steps of 0.1 and two diagonal steps of sqrt(0.1^2 + pitch^2) = 0.2.
  CHECK(r.length_path == Approx(0.05 + 2.9 + 0.4));
  CHECK(r.roughness == Approx(kPitch / 2));

  // A microcrack ahead of the tip (far along, other rows) and one behind it.
  break_along(t, body, 4, 10.05, 10.45);
  break_along(t, body, 16, 1.05, 1.25);
  r = t.read();
  CHECK(r.broken_bonds == 24 + 5 + 3);
  CHECK(t.main_crack_bonds() == 24);
  CHECK(r.clusters == 3);
  CHECK(r.microcracks_ahead == 1);
  CHECK(r.tip_x == Approx(3.15));  // microcracks are not the main crack's tip

  // The main crack runs on to x = 10.05 on its own gap: the microcrack on the gap above row 4
  // shares no particle with it, so it stays apart and, reaching x = 10.45, still lies ahead.
  break_along(t, body, 10, 3.25, 10.05);
  r = t.read();
  CHECK(r.tip_x == Approx(10.05));
  CHECK(r.clusters == 3);
  CHECK(r.microcracks_ahead == 1);

  // A chain of broken NW bonds from the microcrack's particle (50, 5) at x = 10.1 up to
  // (48, 10) at x = 9.6, a particle of the main crack, joins the two: the tip jumps to the
  // microcrack's far end.
  const TriangularLattice& lat = body.lattice;
  int i = 50;
  for (int row = 5; row < 10; ++row) {
    t.add({static_cast<std::uint32_t>(2 * lat.size() + lat.index(i, row)), 0.0, 0.0});
    i = lat.partner(BondDirection::NorthWest, i, row)[0];
  }
  CHECK(i == 48);
  r = t.read();
  CHECK(r.clusters == 2);
  CHECK(r.microcracks_ahead == 0);
  CHECK(r.tip_x == Approx(10.45));
}

TEST_CASE("tracker without a notch seeds the main crack at the first broken bond", "[tracker]") {
  const Body body = strip(10.0, 11, false);
  CrackTracker t(body, 5.0, 0.0, 0.0, 1.0);
  CHECK_FALSE(t.read().main_crack);
  t.add({crossing_slot(body, 0, 5.05), 0.0, 0.0});
  t.add({crossing_slot(body, 6, 1.05), 0.0, 0.0});
  const CrackReading reading = t.read();
  CHECK(reading.main_crack);
  CHECK(reading.tip_x == Approx(5.05));
  CHECK(reading.tip_y == Approx(0.5 * kPitch));
  CHECK(reading.length_projected == Approx(0.5 * kPitch));
  CHECK(reading.microcracks_ahead == 1);
}

TEST_CASE("tracker: a crack stepping between row gaps across an intact bond", "[tracker]") {
  const Body body = notched_strip();
  // Gap above row 10 to x = 1.45 (its last bond ends at the row-11 particle at x = 1.5), then
  // the gap above row 11 from x = 1.75 (its first bond starts at the row-11 particle at 1.7):
  // the two share no particle; the intact bond 1.5-1.7 of row 11 lies between them.
  for (bool bridge : {false, true}) {
    CrackTracker t(body, 0.0, 10.5 * kPitch, 1.0, 0.0, bridge);
    break_along(t, body, 10, 0.85, 1.45);
    break_along(t, body, 11, 1.75, 3.05);
    const CrackReading r = t.read();
    INFO("bridge_neighbours = " << bridge);
    CHECK(r.broken_bonds == 7 + 14);
    CHECK(r.clusters == (bridge ? 1 : 2));
    CHECK(r.tip_x == Approx(bridge ? 3.05 : 1.45));
    CHECK(r.microcracks_ahead == (bridge ? 0 : 1));
  }
}
