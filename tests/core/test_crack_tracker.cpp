// The crack tracker (docs/model.md 5) on synthetic cracks: bonds broken by hand along known paths.
#include <catch2/catch.hpp>
#include <cmath>
#include <tuple>
#include <vector>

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
  r.x_max = length + 0.5 * kR0;  // odd rows, shifted by r0/2, keep their last particle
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

TEST_CASE("tracker without a notch: the main crack is the one nearest the mouth", "[tracker]") {
  const Body body = strip(10.0, 11, false);
  CrackTracker t(body, 5.0, 0.0, 0.0, 1.0);
  CHECK_FALSE(t.read().main_crack);
  // A crack at a support, far from the mouth (farther than the strip is deep), breaks first:
  // it is not the main crack, and there is none yet.
  t.add({crossing_slot(body, 0, 9.05), 1e-3, 0.0});
  t.add({crossing_slot(body, 0, 9.15), 1.1e-3, 0.0});
  CHECK_FALSE(t.read().main_crack);
  CHECK(t.read().broken_bonds == 2);
  CHECK(t.main_crack_bonds() == 0);
  // A crack high above the mouth, within the strip's depth of it: the main crack for now.
  t.add({crossing_slot(body, 8, 5.05), 2e-3, 0.0});
  CHECK(t.read().main_crack);
  CHECK(t.read().tip_y == Approx(8.5 * kPitch));
  // One that starts nearer the mouth takes over, although it started later.
  t.add({crossing_slot(body, 0, 5.05), 3e-3, 0.0});
  t.add({crossing_slot(body, 6, 1.05), 4e-3, 0.0});
  const CrackReading reading = t.read();
  CHECK(reading.main_crack);
  CHECK(reading.tip_x == Approx(5.05));
  CHECK(reading.tip_y == Approx(0.5 * kPitch));
  CHECK(reading.length_projected == Approx(0.5 * kPitch));
  CHECK(reading.microcracks_ahead == 2);  // the crack above it and the one at (1.05, row 6)
  CHECK(t.main_crack_bonds() == 1);

  const std::vector<CrackRecord> cracks = t.cracks();
  REQUIRE(cracks.size() == 4);
  CHECK_FALSE(cracks[0].main);
  CHECK(cracks[0].start_time == 1e-3);
  CHECK(cracks[0].start_x == Approx(9.05));
  CHECK(cracks[0].broken_bonds == 2);
  CHECK(cracks[0].length == Approx(0.1));
  CHECK(cracks[0].x_min == Approx(9.05));
  CHECK(cracks[0].x_max == Approx(9.15));
  CHECK(cracks[0].mouth_distance == Approx(std::hypot(4.05, 0.5 * kPitch)));
  CHECK(cracks[0].materials == std::vector<int>{0});
  CHECK(cracks[0].interface_bonds == 0);
  CHECK_FALSE(cracks[1].main);
  CHECK(cracks[1].start_time == 2e-3);
  CHECK(cracks[2].main);
  CHECK(cracks[2].start_time == 3e-3);
  CHECK(cracks[2].tip_y == Approx(0.5 * kPitch));
  CHECK_FALSE(cracks[3].main);
  CHECK(cracks[3].start_x == Approx(1.05));
  CHECK_FALSE(cracks[3].notch);
}

TEST_CASE("tracker: the cracks of a notched strip, the notch's first", "[tracker]") {
  const Body body = notched_strip();
  CrackTracker t(body, 0.0, 10.5 * kPitch, 1.0, 0.0);
  break_along(t, body, 10, 0.85, 2.05);
  t.add({crossing_slot(body, 4, 6.05), 1e-3, 0.0});
  const std::vector<CrackRecord> cracks = t.cracks();
  REQUIRE(cracks.size() == 2);
  CHECK(cracks[0].main);
  CHECK(cracks[0].notch);
  CHECK(cracks[0].start_time == 0.0);
  CHECK(cracks[0].broken_bonds == 13);  // 0.85 to 2.05 at r0/2; the notch's bonds do not count
  CHECK(cracks[0].tip_x == Approx(2.05));
  CHECK(cracks[0].length == Approx(2.05 - cracks[0].x_min));
  CHECK(cracks[0].x_min < 0.8);
  CHECK_FALSE(cracks[1].main);
  CHECK(cracks[1].broken_bonds == 1);
  CHECK(cracks[1].length == 0.0);
  // Secondary cracks of a notched body never take over, however near the mouth.
  t.add({crossing_slot(body, 6, 0.05), 2e-3, 0.0});
  REQUIRE(t.cracks().size() == 3);
  CHECK(t.cracks()[0].main);
  CHECK_FALSE(t.cracks()[2].main);
}

TEST_CASE("tracker: a crack stepping between row gaps across an intact bond", "[tracker]") {
  const Body body = notched_strip();
  // Gap above row 10 to x = 1.45 (its last bond ends at the row-11 particle at x = 1.5, which
  // lost its SW bond), then the gap above row 11 from x = 1.75 (its first bond starts at the
  // row-11 particle at 1.7, which lost its NE bond): the two share no particle; the intact bond
  // 1.5-1.7 of row 11 lies between them, with the crack below its one end and above the other.
  for (CrackJoin join : {CrackJoin::SharedParticle, CrackJoin::Neighbours, CrackJoin::LooseChain}) {
    const bool joined = join != CrackJoin::SharedParticle;
    CrackTracker t(body, 0.0, 10.5 * kPitch, 1.0, 0.0, join);
    break_along(t, body, 10, 0.85, 1.45);
    break_along(t, body, 11, 1.75, 3.05);
    const CrackReading r = t.read();
    INFO("crack.join = " << crack_join_name(join));
    CHECK(r.broken_bonds == 7 + 14);
    CHECK(r.clusters == (joined ? 1 : 2));
    CHECK(r.tip_x == Approx(joined ? 3.05 : 1.45));
    CHECK(r.microcracks_ahead == (joined ? 0 : 1));
  }
}

namespace {

// A fast crack as the brittle plate makes it: from the notch on the gap above row 10, up a
// row gap, down again, and on, each step past one intact bond of row 11 along the crack
// (1.5-1.7 and 3.1-3.3), which the opening turns but does not stretch: a loose chain.
void break_stepping_crack(CrackTracker& t, const Body& body) {
  break_along(t, body, 10, 0.85, 1.45);
  break_along(t, body, 11, 1.75, 3.05);  // ends at the row-11 particle at 3.1, which lost its NW bond
  break_along(t, body, 10, 3.35, 5.05);  // starts at the row-11 particle at 3.3, which lost its SE bond
}

}  // namespace

TEST_CASE("tracker: the loose-chain rule follows a stepping crack, the old rule stops at the first step",
          "[tracker]") {
  const Body body = notched_strip();
  CrackTracker loose(body, 0.0, 10.5 * kPitch, 1.0, 0.0, CrackJoin::LooseChain);
  CrackTracker shared(body, 0.0, 10.5 * kPitch, 1.0, 0.0, CrackJoin::SharedParticle);
  break_stepping_crack(loose, body);
  break_stepping_crack(shared, body);
  const CrackReading r = loose.read();
  CHECK(r.broken_bonds == 7 + 14 + 18);
  CHECK(r.clusters == 1);
  CHECK(r.tip_x == Approx(5.05));
  CHECK(r.tip_y == Approx(10.5 * kPitch));
  CHECK(r.microcracks_ahead == 0);
  CHECK(loose.main_crack_bonds() == 39);
  // shared_particle (the first rule of docs/model.md 5) keeps the notch's segment alone: the record stops at
  // the first step, and the rest of the crack is counted as two microcracks ahead of it.
  const CrackReading old = shared.read();
  CHECK(old.tip_x == Approx(1.45));
  CHECK(old.clusters == 3);
  CHECK(old.microcracks_ahead == 2);
  CHECK(shared.main_crack_bonds() == 7);
}

TEST_CASE("tracker: a microcrack ahead stays apart until the bonds between are loose", "[tracker]") {
  const Body body = notched_strip();
  for (CrackJoin join : {CrackJoin::LooseChain, CrackJoin::Neighbours}) {
    INFO("crack.join = " << crack_join_name(join));
    CrackTracker t(body, 0.0, 10.5 * kPitch, 1.0, 0.0, join);
    break_stepping_crack(t, body);
    // A microcrack on the tip's own gap, two bonds ahead (5.45 to 5.85; the tip's last bond
    // ends at the row-11 particle at 5.1, the microcrack's first starts at the one at 5.5).
    break_along(t, body, 10, 5.45, 5.85);
    // One on the gap above row 12 beyond it, and one on the gap above row 6 far behind.
    break_along(t, body, 12, 7.05, 7.45);
    break_along(t, body, 6, 2.05, 2.45);
    CrackReading r = t.read();
    CHECK(r.tip_x == Approx(5.05));
    CHECK(r.clusters == 4);
    CHECK(r.microcracks_ahead == 2);
    CHECK(t.main_crack_bonds() == 39);

    // One bond on the same gap closer in (5.25: from the row-11 particle at 5.3): between it
    // and the tip one intact diagonal, 5.1-5.2, still holds the gap closed and carries the
    // load. The loose-chain rule keeps it a microcrack; "neighbours" joins it to the crack.
    t.add({crossing_slot(body, 10, 5.25), 0.0, 0.0});
    r = t.read();
    const bool loose = join == CrackJoin::LooseChain;
    CHECK(r.tip_x == Approx(loose ? 5.05 : 5.85));  // neighbours also reaches the next microcrack
    CHECK(r.microcracks_ahead == (loose ? 3 : 1));

    // The ligament breaks: now every rule joins the bonds on the gap up to 5.85.
    t.add({crossing_slot(body, 10, 5.15), 0.0, 0.0});
    t.add({crossing_slot(body, 10, 5.35), 0.0, 0.0});
    r = t.read();
    CHECK(r.tip_x == Approx(5.85));
    CHECK(r.microcracks_ahead == 1);  // the one above row 12 still lies ahead, apart
    CHECK(r.clusters == 3);
  }
}

TEST_CASE("tracker: overlapping crack segments are joined across the strip between them", "[tracker]") {
  const Body body = notched_strip();
  // From the notch on the gap above row 10 to x = 2.05, and a crack on the gap above row 12
  // from x = 1.65 on: over 1.65-2.05 the two rows between (11 and 12) hang from the upper
  // face below and from the lower face above, so the opening presses the diagonal bonds
  // between them together: they hold nothing, and the segments are one crack.
  for (CrackJoin join : {CrackJoin::LooseChain, CrackJoin::SharedParticle}) {
    INFO("crack.join = " << crack_join_name(join));
    CrackTracker t(body, 0.0, 10.5 * kPitch, 1.0, 0.0, join);
    break_along(t, body, 10, 0.85, 2.05);
    break_along(t, body, 12, 1.65, 4.05);
    const CrackReading r = t.read();
    const bool loose = join == CrackJoin::LooseChain;
    CHECK(r.clusters == (loose ? 1 : 2));
    CHECK(r.tip_x == Approx(loose ? 4.05 : 2.05));
    CHECK(r.tip_y == Approx((loose ? 12.5 : 10.5) * kPitch));
  }
  // Two parallel cracks two gaps apart that do not overlap in x stay apart: no bond of the
  // strip between has the crack above its upper end and below its lower end.
  CrackTracker t(body, 0.0, 10.5 * kPitch, 1.0, 0.0, CrackJoin::LooseChain);
  break_along(t, body, 10, 0.85, 2.05);
  break_along(t, body, 12, 2.45, 4.05);
  CHECK(t.read().clusters == 2);
  CHECK(t.read().tip_x == Approx(2.05));
}

TEST_CASE("tracker: the clusters do not depend on the order of the breaks", "[tracker]") {
  const Body body = notched_strip();
  std::vector<std::uint32_t> slots;
  for (const auto& [row, x0, x1] : std::vector<std::tuple<int, double, double>>{
           {10, 0.85, 1.45}, {11, 1.75, 3.05}, {10, 3.35, 5.05}, {10, 5.45, 5.85}, {12, 1.65, 2.45}, {6, 2.05, 2.45}})
    for (double x = x0; x <= x1 + 1e-9; x += kR0 / 2) slots.push_back(crossing_slot(body, row, x));
  CrackTracker forward(body, 0.0, 10.5 * kPitch, 1.0, 0.0);
  CrackTracker backward(body, 0.0, 10.5 * kPitch, 1.0, 0.0);
  for (std::uint32_t s : slots) forward.add({s, 0.0, 0.0});
  for (auto it = slots.rbegin(); it != slots.rend(); ++it) backward.add({*it, 0.0, 0.0});
  const CrackReading a = forward.read(), b = backward.read();
  CHECK(a.tip_x == b.tip_x);
  CHECK(a.tip_y == b.tip_y);
  CHECK(a.clusters == b.clusters);
  CHECK(a.microcracks_ahead == b.microcracks_ahead);
  CHECK(forward.main_crack_bonds() == backward.main_crack_bonds());
  CHECK(a.tip_x == Approx(5.05));
}
