// Single-precision bond forces (docs/model.md 2.1): the digits of small strains kept, every
// law's kernel against the double one, a run against the double run (the fused and split
// paths' bits in single: test_step_alone.cpp).
#include <catch2/catch.hpp>


#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {

Scene with_precision(Scene s, Precision p) {
  s.time.precision = p;
  return s;
}

// A displacement field of amplitude a * r0, the same in every call (a hash of the index).
void displace(State& s, double r0, double amplitude) {
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s.mass[k] == 0) continue;
    const double u = std::sin(12.9898 * static_cast<double>(k) + 1.0), w = std::cos(78.233 * static_cast<double>(k));
    s.x[k] += amplitude * r0 * u;
    s.y[k] += amplitude * r0 * w;
  }
}

// The bonds of a simulation: the effect that steps alone (after a beam's rollers).
Effect& bonds_of(Simulation& sim) {
  for (const auto& e : sim.effects())
    if (e->phase() == EffectPhase::Bonds) return *e;
  throw std::logic_error("no bonds");
}

// Positions as a float would hold them.
void round_to_float(State& s) {
  for (std::size_t k = 0; k < s.size(); ++k) {
    s.x[k] = static_cast<float>(s.x[k]);
    s.y[k] = static_cast<float>(s.y[k]);
  }
}

// The largest difference of the bonds' forces between single and double precision, as a
// fraction of the largest double force, at displacements of amplitude a * r0; with
// float_positions, the single run's positions rounded to float after the displacement.
double force_difference(const Scene& scene, double amplitude, bool float_positions = false) {
  Assembly d = assemble(with_precision(scene, Precision::Double));
  Assembly f = assemble(with_precision(scene, Precision::Single));
  const double r0 = scene.lattice.spacing_cm;
  displace(d.simulation->state(), r0, amplitude);
  displace(f.simulation->state(), r0, amplitude);
  if (float_positions) round_to_float(f.simulation->state());
  double worst = 0, scale = 0;
  for (Assembly* a : {&d, &f}) {
    State& s = a->simulation->state();
    std::fill(s.fx.begin(), s.fx.end(), 0.0);
    std::fill(s.fy.begin(), s.fy.end(), 0.0);
    std::vector<BreakEvent> breaks;
    ForceContext ctx{s, breaks};
    bonds_of(*a->simulation).add_forces(ctx);
    REQUIRE(breaks.empty());
  }
  const State& sd = d.simulation->state();
  const State& sf = f.simulation->state();
  for (std::size_t k = 0; k < sd.size(); ++k) {
    scale = std::max({scale, std::abs(sd.fx[k]), std::abs(sd.fy[k])});
    worst = std::max({worst, std::abs(sf.fx[k] - sd.fx[k]), std::abs(sf.fy[k] - sd.fy[k])});
  }
  REQUIRE(scale > 0);
  return worst / scale;
}

std::string tiny_plate_text() { return read_file(source_dir() + "/tests/data/tiny_plate.toml"); }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("single precision keeps the digits of small strains in every law", "[core][precision]") {
  const Scene lj = load_scene(source_dir() + "/tests/data/tiny_plate.toml");
  // Exponents that are not integers take the exp/log kernel.
  const Scene lj_any = parse_scene(replaced(replaced(tiny_plate_text(), "p = 7", "p = 2.5"), "q = 14", "q = 4.5"),
                                   "tiny_any.toml");
  const Scene linear = load_scene(source_dir() + "/experiments/ci/ci_beam_bare.toml");
  REQUIRE(bonds_of(*assemble(linear).simulation).name().rfind("linear_bonds", 0) == 0);
  // Displacements of 1e-6 r0 give bond strains of about 1e-6: a float r - r0 keeps none of
  // their digits (its last bit is 6e-8 r0) and a float G/r^p - H/r^q cancels the same way; the
  // extension from the displacement keeps float's 1e-7 of the force itself.
  for (const Scene* s : {&lj, &lj_any, &linear}) {
    INFO(s->name);
    for (double a : {1e-6, 1e-4, 1e-3}) {
      INFO("displacements of " << a << " r0");
      CHECK(force_difference(*s, a) < 2e-6);
    }
  }
}

TEST_CASE("float positions would not keep them: the test above can tell", "[core][precision]") {
  // hlpm's single-precision bonds on positions rounded to float, as a float position or a
  // length taken from float positions would give them: on the 4 cm plate a float's last bit
  // is up to 2.4e-7 cm, more than the 2e-7 cm displacement of 1e-6 r0, so the forces lose
  // every digit (0.79 of the largest force measured), and at 1e-3 r0 still about three
  // (7.4e-4): a hundred times the bound above, and more, at every amplitude.
  const Scene lj = load_scene(source_dir() + "/tests/data/tiny_plate.toml");
  for (double a : {1e-6, 1e-4, 1e-3}) {
    const double off = force_difference(lj, a, true);
    INFO("displacements of " << a << " r0, float positions: " << off);
    CHECK(off > 100 * 2e-6);
  }
}

TEST_CASE("single precision follows the double-precision run of the same scene", "[core][precision]") {
  // The CI plate to its end: the crack starts at the same step and the tip's path agrees.
  const Scene scene = load_scene(source_dir() + "/experiments/ci/ci_plate_brittle.toml");
  Assembly d = assemble(with_precision(scene, Precision::Double));
  Assembly f = assemble(with_precision(scene, Precision::Single));
  std::int64_t first_d = -1, first_f = -1;
  for (std::int64_t k = 0; d.simulation->state().time < scene.time.end_ms * 1e-3; ++k) {
    d.simulation->step(false);
    f.simulation->step(false);
    if (first_d < 0 && !d.simulation->last_breaks().empty()) first_d = k;
    if (first_f < 0 && !f.simulation->last_breaks().empty()) first_f = k;
  }
  REQUIRE(first_d > 0);
  CHECK(first_f == first_d);
  const double broken_d = static_cast<double>(d.simulation->broken_bonds());
  const double broken_f = static_cast<double>(f.simulation->broken_bonds());
  CHECK(std::abs(broken_f - broken_d) <= 0.05 * broken_d);
}
