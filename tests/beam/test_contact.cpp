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

namespace {

// A patch of the beam material, columns x rows, every bond present.
// Odd rows, shifted by r0/2, keep their last particle (regions hold the particles whose position lies in them).
Body beam_patch(int columns, int rows) {
  BodyDefinition def;
  def.spacing = r0;
  def.materials.push_back(beam_material());
  def.regions.push_back({0.0, r0 * (columns - 0.5), 0.0, r0 * std::sqrt(3.0) / 2.0 * (rows - 1), 0, false});
  return build_body(def);
}

// Contact summed over every pair of present particles closer than r0 and not joined by an intact
// bond (intact: the body's bonds less the broken slots), as a contact that looks everywhere would.
void all_pairs_contact(const Body& b, const std::vector<std::uint8_t>& broken, const State& s, std::vector<double>& fx,
                       std::vector<double>& fy, std::size_t& pairs) {
  const TriangularLattice& lat = b.lattice;
  const std::size_t n = lat.size();
  const double S = b.materials.front().law.stiffness_at_rest();
  fx.assign(n, 0.0);
  fy.assign(n, 0.0);
  pairs = 0;
  const auto joined = [&](std::size_t p, std::size_t q) {
    for (std::size_t owner : {p, q})
      for (int d = 0; d < kDirections; ++d) {
        const std::size_t slot = static_cast<std::size_t>(d) * n + owner;
        if (!b.bond[static_cast<std::size_t>(d)][owner] || broken[slot]) continue;
        const auto ends = lat.bond_ends(static_cast<std::uint32_t>(slot));
        if ((ends[0] == p && ends[1] == q) || (ends[0] == q && ends[1] == p)) return true;
      }
    return false;
  };
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t q = 0; q < n; ++q) {
      if (p == q || !b.present(p) || !b.present(q)) continue;
      const double dx = s.x[p] - s.x[q], dy = s.y[p] - s.y[q];
      const double d = std::hypot(dx, dy);
      if (d >= r0 || joined(p, q)) continue;
      fx[p] += S * (r0 - d) / d * dx;
      fy[p] += S * (r0 - d) / d * dy;
      pairs += p < q ? 1 : 0;
    }
}

}  // namespace

TEST_CASE("beam: contact: an intact lattice has no candidates, a break makes its ends and its edge candidates", "[beam][contact]") {
  const Body b = beam_patch(12, 8);
  Contact c(b, 0.0, 0.3, particle_mass(1.2, r0));
  State s;
  s.resize(b.lattice.size());
  for (int j = 0; j < b.lattice.ny; ++j)
    for (int i = 0; i < b.lattice.nx; ++i) {
      s.x[b.lattice.index(i, j)] = b.lattice.x(i, j);
      s.y[b.lattice.index(i, j)] = b.lattice.y(j);
    }
  std::vector<BreakEvent> events;
  ForceContext ctx{s, events, 0.0};
  c.add_forces(ctx);
  CHECK(c.idle_without_breaks());
  CHECK(c.candidate_count() == 0u);
  CHECK(c.rebuilds() == 0u);
  events.push_back({static_cast<std::uint32_t>(b.lattice.index(5, 4)), 0.0, 0.0});  // an interior East bond
  c.add_forces(ctx);
  CHECK_FALSE(c.idle_without_breaks());
  // The two ends and their lattice neighbours (10 particles), and the patch's edge (2 x 12 + 2 x 6).
  CHECK(c.candidate_count() == 10u + 36u);
  CHECK(c.rebuilds() == 1u);
}

TEST_CASE("beam: contact: crack faces pressed back together and a loose piece pushed into the edge repel as an all-pairs contact does",
          "[beam][contact]") {
  const Body b = beam_patch(16, 10);
  const TriangularLattice& lat = b.lattice;
  const std::size_t n = lat.size();
  Contact c(b, 0.0, 0.3, particle_mass(1.2, r0));
  State s;
  s.resize(n);
  std::vector<double> x0(n), y0(n);
  for (int j = 0; j < lat.ny; ++j)
    for (int i = 0; i < lat.nx; ++i) {
      x0[lat.index(i, j)] = lat.x(i, j);
      y0[lat.index(i, j)] = lat.y(j);
    }
  // A crack through the patch: every bond between the columns left and right of x = 7.25 r0 breaks.
  // And the bottom-row particle (2, 0) breaks loose: every one of its bonds.
  const double cut = 7.25 * r0;
  const std::size_t loose = lat.index(2, 0);
  std::vector<BreakEvent> events;
  std::vector<std::uint8_t> broken(kDirections * n, 0);
  for (int d = 0; d < kDirections; ++d)
    for (std::size_t k = 0; k < n; ++k) {
      if (!b.bond[static_cast<std::size_t>(d)][k]) continue;
      const auto slot = static_cast<std::uint32_t>(static_cast<std::size_t>(d) * n + k);
      const auto e = lat.bond_ends(slot);
      if ((x0[e[0]] < cut) != (x0[e[1]] < cut) || e[0] == loose || e[1] == loose) {
        events.push_back({slot, 0.0, 0.0});
        broken[slot] = 1;
      }
    }
  // The right half moves by (dx, 0) and the whole patch by (0, lift); the loose particle sits at
  // where, the rest at the reference.
  const auto place = [&](double dx, double lift, double lx, double ly) {
    for (std::size_t k = 0; k < n; ++k) {
      s.x[k] = x0[k] + (x0[k] > cut ? dx : 0.0);
      s.y[k] = y0[k] + lift;
    }
    s.x[loose] = lx;
    s.y[loose] = ly + lift;
  };
  struct Stage {
    double dx, lift, lx, ly;
  };
  std::vector<Stage> stages;
  // The crack opens to half a spacing while the patch rises by three, then closes past touching
  // (overlap 0.15 r0); the loose particle travels below the bottom edge and is pushed up into it.
  for (int k = 0; k <= 10; ++k) stages.push_back({0.05 * r0 * k, 0.3 * r0 * k, x0[loose], y0[loose] - 0.05 * r0 * k});
  for (int k = 0; k <= 13; ++k)
    stages.push_back({0.5 * r0 - 0.05 * r0 * k, 3 * r0, x0[loose] + 0.5 * r0 * k, y0[loose] - 0.5 * r0 + 0.03 * r0 * k});
  std::size_t most_pairs = 0, loose_pairs = 0;
  for (std::size_t q = 0; q < stages.size(); ++q) {
    const Stage& st = stages[q];
    place(st.dx, st.lift, st.lx, st.ly);
    std::fill(s.fx.begin(), s.fx.end(), 0.0);
    std::fill(s.fy.begin(), s.fy.end(), 0.0);
    ForceContext ctx{s, events, 0.0};
    c.add_forces(ctx);
    events.clear();
    std::vector<double> fx, fy;
    std::size_t pairs = 0;
    all_pairs_contact(b, broken, s, fx, fy, pairs);
    most_pairs = std::max(most_pairs, pairs);
    if (std::abs(fy[loose]) > 1e-6 * b.materials.front().law.stiffness_at_rest() * r0) ++loose_pairs;
    // On the scale of a full overlap's force S r0: faces at exactly r0 touch to within rounding.
    const double scale = b.materials.front().law.stiffness_at_rest() * r0;
    double worst = 0;
    for (std::size_t k = 0; k < n; ++k)
      worst = std::max({worst, std::abs(s.fx[k] - fx[k]), std::abs(s.fy[k] - fy[k])});
    INFO("stage " << q << ": " << pairs << " pairs in contact");
    CHECK(worst <= 1e-12 * scale);
  }
  CHECK(most_pairs >= 10u);    // the closed crack: its faces overlap along its whole length
  CHECK(loose_pairs >= 2u);    // the loose particle was pressed into the bottom edge
  CHECK(c.rebuilds() >= 3u);   // the lists were rebuilt as the faces moved
}
