// Hard cases: runs far from the paper's gentle loading, each to its end with every sampled
// value finite and the energy books balanced within a stated bound.
#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <utility>
#include <vector>

#include "core/axial_bonds.hpp"
#include "core/run_loop.hpp"
#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {

// Connected pieces of the body through its intact axial bonds.
class Pieces {
 public:
  explicit Pieces(const Simulation& sim) : parent_(sim.body().lattice.size()) {
    std::iota(parent_.begin(), parent_.end(), std::size_t{0});
    const TriangularLattice& lat = sim.body().lattice;
    for (const auto& e : sim.effects()) {
      const auto* bonds = dynamic_cast<const AxialBonds*>(e.get());
      if (!bonds) continue;
      for (int d = 0; d < kDirections; ++d) {
        const auto dir = static_cast<BondDirection>(d);
        for (int j = 0; j < lat.last_row(dir); ++j) {
          const auto cols = lat.valid_columns(dir, j);
          for (int i = cols[0]; i < cols[1]; ++i) {
            const std::size_t k = lat.index(i, j);
            if (!sim.body().bond[static_cast<std::size_t>(d)][k] || !bonds->intact(d, k)) continue;
            join(k, static_cast<std::size_t>(static_cast<std::ptrdiff_t>(k) + lat.partner_offset(dir, j)));
          }
        }
      }
    }
    for (std::size_t k = 0; k < parent_.size(); ++k)
      if (sim.body().present(k) && root(k) == k) ++count_;
  }
  std::size_t root(std::size_t k) {
    while (parent_[k] != k) k = parent_[k] = parent_[parent_[k]];
    return k;
  }
  std::size_t count() const { return count_; }

 private:
  void join(std::size_t a, std::size_t b) { parent_[root(a)] = root(b); }
  std::vector<std::size_t> parent_;
  std::size_t count_ = 0;
};

// Every sample, with the shortest intact bond the sample found and every value checked.
struct Record final : RunObserver {
  std::vector<Sample> samples;
  std::vector<double> min_ratio;
  bool all_finite = true;
  void on_sample(const Sample& s, const Simulation& sim) override {
    const EnergyReading& e = s.energy;
    for (double v : {e.kinetic, e.potential, e.external_work, e.released, e.dissipated, e.balance_error(),
                     s.grip_force, s.max_fracture_density})
      all_finite = all_finite && std::isfinite(v);
    double r = 1.0;
    for (const auto& eff : sim.effects()) r = std::min(r, eff->sampled_min_length_ratio());
    samples.push_back(s);
    min_ratio.push_back(r);
  }
  double max_abs_balance_error(double from_time = 0) const {
    double worst = 0;
    for (const Sample& s : samples)
      if (s.time >= from_time) worst = std::max(worst, std::abs(s.energy.balance_error()));
    return worst;
  }
};

struct Outcome {
  RunSummary summary;
  Record record;
  double wall_s = 0;
};

Outcome run_to_end(Assembly& a) {
  Outcome o;
  const auto t0 = std::chrono::steady_clock::now();
  o.summary = run(*a.simulation, *a.tracker, a.control, o.record);
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

// The run reached its end time (no failure, no early stop) with every sample finite.
void require_ran_through(const Outcome& o, double end_ms) {
  INFO("failure: " << o.summary.failure);
  REQUIRE(o.summary.failure.empty());
  REQUIRE(o.record.all_finite);
  REQUIRE(!o.record.samples.empty());
  CHECK(o.summary.end_time >= end_ms * 1e-3 * (1 - 1e-6));
}

// text with each (from, to) replaced once; every from must be there.
std::string edited(std::string text, const std::vector<std::pair<std::string, std::string>>& edits) {
  for (const auto& edit : edits) {
    const std::size_t at = text.find(edit.first);
    REQUIRE(at != std::string::npos);
    text.replace(at, edit.first.size(), edit.second);
  }
  return text;
}

// A scene file of the repository with its grips' speed, end time and sample interval replaced.
std::string plate(const std::string& file, const std::string& speed_cm_s, const std::string& end_ms,
                  const std::string& sample_ms) {
  const std::string t = read_file(source_dir() + file);
  const std::string end = t.substr(t.find("end_ms = "), t.find('\n', t.find("end_ms = ")) - t.find("end_ms = "));
  return edited(t, {{"velocity_cm_s = [0.0, 40.0]", "velocity_cm_s = [0.0, " + speed_cm_s + "]"},
                    {"velocity_cm_s = [0.0, -40.0]", "velocity_cm_s = [0.0, -" + speed_cm_s + "]"},
                    {end, "end_ms = " + end_ms},
                    {"sample_interval_ms = 0.01", "sample_interval_ms = " + sample_ms}});
}

// A free (7,14) lattice at r0 = 0.2 cm: no grips, no notch, the default step settings.
std::string free_lattice(int columns, int rows, double end_ms, double sample_ms) {
  std::ostringstream s;
  s.precision(17);
  s << "name = \"free_lattice\"\n[lattice]\nspacing_cm = 0.2\n"
    << "[[material]]\nname = \"brittle\"\np = 7\nq = 14\nyoungs_modulus_GPa = 150.706\ndensity_g_cm3 = 2.0\n"
    << "[[region]]\nmaterial = \"brittle\"\nx_cm = [0.0, " << 0.2 * (columns - 1) << "]\nrows = [0, " << rows - 1
    << "]\n[time]\nend_ms = " << end_ms << "\n[output]\nsample_interval_ms = " << sample_ms << "\n";
  return s.str();
}

// Independent normal velocities of standard deviation sigma for every particle (fixed seed).
void random_velocities(State& s, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  for (std::size_t k = 0; k < s.size(); ++k) {
    s.vx[k] = sigma * n(rng);
    s.vy[k] = sigma * n(rng);
  }
}

// The shortest distance between any two present particles, bonded or not.
double closest_pair(const Simulation& sim) {
  const State& s = sim.state();
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (sim.body().present(k)) order.push_back(k);
  std::sort(order.begin(), order.end(), [&s](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size() && s.x[order[j]] - s.x[order[i]] < best; ++j)
      best = std::min(best, std::hypot(s.x[order[j]] - s.x[order[i]], s.y[order[j]] - s.y[order[i]]));
  return best;
}

}  // namespace

// Grips at the paper's 40 cm/s on the 12 cm brittle plate to the paper's 12 ms: the grip force
// drops at 1.7 ms and the main crack reaches the far edge at 4.2 ms, a loose chain keeps the
// halves joined until 8.7 ms, and once it breaks the released faces recoil into compression.
TEST_CASE("hard: the brittle plate separates completely and its released faces snap back", "[hard][plate]") {
  Scene scene = parse_scene(plate("/tests/data/small_plate.toml", "40.0", "12.0", "0.01"), "hard_plate.toml");
  Assembly a = assemble(scene);
  Simulation& sim = *a.simulation;
  REQUIRE(sim.motions().size() == 2);
  // Separation: the first sample at which no chain of intact bonds joins the two grips.
  struct Separation final : RunObserver {
    Record record;
    std::size_t top = 0, bottom = 0;
    std::optional<std::size_t> at;  // sample index
    void on_sample(const Sample& s, const Simulation& sim) override {
      record.on_sample(s, sim);
      if (at) return;
      Pieces p(sim);
      if (p.root(top) != p.root(bottom)) at = record.samples.size() - 1;
    }
  } obs;
  obs.top = sim.motions()[0].particles().front();
  obs.bottom = sim.motions()[1].particles().front();
  const auto t0 = std::chrono::steady_clock::now();
  Outcome o;
  o.summary = run(sim, *a.tracker, a.control, obs);
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.record = obs.record;
  require_ran_through(o, 12.0);
  REQUIRE(obs.at.has_value());
  const std::vector<Sample>& samples = o.record.samples;
  const std::size_t sep = *obs.at;
  std::size_t first_break = 0;
  while (first_break < samples.size() && samples[first_break].crack.broken_bonds == 0) ++first_break;
  REQUIRE(first_break < sep);
  double before = 1.0, after = 1.0, intact_balance = 0.0;
  for (std::size_t i = 0; i < first_break; ++i) {
    before = std::min(before, o.record.min_ratio[i]);
    intact_balance = std::max(intact_balance, std::abs(samples[i].energy.balance_error()));
  }
  for (std::size_t i = sep; i < samples.size(); ++i) after = std::min(after, o.record.min_ratio[i]);
  double drift_after = 0.0;
  for (std::size_t i = sep; i < samples.size(); ++i)
    drift_after = std::max(drift_after, std::abs(samples[i].energy.balance_error() - samples[sep].energy.balance_error()));
  const double worst = o.record.max_abs_balance_error();
  WARN("brittle plate: separated at " << samples[sep].time * 1e3 << " ms (" << samples[sep].crack.broken_bonds
       << " broken bonds, " << samples.back().crack.broken_bonds << " at the end); shortest bond while intact "
       << before << " r0, after separation " << after << " r0; |balance| before the first break " << intact_balance
       << ", max " << worst << ", change after separation " << drift_after << "; wall " << o.wall_s << " s");
  CHECK(samples[sep].time < 11e-3);  // separated with time left for the recoil
  // The recoil compresses bonds further than the loading ever did.
  CHECK(after < before - 0.01);
  // Before any break the leapfrog's books close to rounding and the LJ anharmonicity: 3.5e-7
  // measured, 3.2e-7 to 3.6e-7 at step fractions 0.86, 0.88 and 0.92; the largest plus a tenth.
  CHECK(intact_balance < 4e-7);
  // Each break drops a finite bond force within one step, an O(dt) error per break; the
  // ~190 breaks of this plate leave 2.1% (tests/cli: the error falls with the step). The
  // fracture is chaotic (see the fast plate): step fractions 0.86, 0.88 and 0.92 gave 2.1%,
  // 2.1% and 2.3%; the bound is the largest plus a tenth, rounded up.
  CHECK(worst < 0.026);
  // Once the halves are apart, few bonds break: the books must not drift.
  CHECK(drift_after < 2e-3);
}

// The 64 cm plate of the paper with grips at 4000 cm/s: the lattice tears at many places at once.
TEST_CASE("hard: the plate pulled 100 times faster than the paper fragments", "[hard][plate]") {
  Scene scene =
      parse_scene(plate("/experiments/notched_plate_brittle.toml", "4000.0", "0.5", "0.002"), "hard_fast_plate.toml");
  Assembly a = assemble(scene);
  Outcome o = run_to_end(a);
  require_ran_through(o, 0.5);
  const Pieces p(*a.simulation);
  const std::size_t broken = o.record.samples.back().crack.broken_bonds;
  const double worst = o.record.max_abs_balance_error();
  WARN("fast plate: " << p.count() << " pieces, " << broken << " broken bonds, shortest bond "
       << o.summary.min_bond_length_ratio << " r0, " << o.summary.step_changes << " step changes; max |balance| "
       << worst << "; wall " << o.wall_s << " s");
  CHECK(p.count() > 50);
  CHECK(broken > 3000);
  // The impact of the grips' start compresses bonds past the step's range: the adaptive step acts.
  CHECK(o.summary.step_changes >= 1);
  // O(dt) per break over thousands of breaks: 3.1% measured. The fragmentation is chaotic:
  // another compiler's or CPU's rounding gives another sequence of breaks. Perturbing every
  // bit of the trajectory shows the spread: step fractions 0.86, 0.88 and 0.92 gave 3.1%,
  // 2.6% and 2.5%. The bound is the largest of these plus a tenth.
  CHECK(worst < 0.035);
}

// The coarse CI beam resting on a support along its whole bottom, crushed by a 2 cm platen at
// 500 cm/s (ten times the paper's load speed) to 0.9 cm, three quarters of its depth.
TEST_CASE("hard: the beam crushed under its load far past failure, with contact", "[hard][beam]") {
  const std::string text = edited(read_file(source_dir() + "/experiments/ci/ci_beam_bare.toml"),
                                  {{"kind = \"roller\"\ncenter_x_cm = 0.1\nradius_cm = 0.2\n", ""},
                                   {"[[support]]\nedge = \"bottom\"\nkind = \"roller\"\ncenter_x_cm = 12.6\nradius_cm = 0.2\n", ""},
                                   {"x_cm = [6.25, 6.45]", "x_cm = [5.35, 7.35]"},
                                   {"velocity_cm_s = [0.0, -200.0]", "velocity_cm_s = [0.0, -500.0]"},
                                   {"end_ms = 3.0", "end_ms = 1.8"},
                                   {"frames_every_ms = 1.5\n", ""},
                                   {"frame_size = [480, 270]\n", ""}});
  Scene scene = parse_scene(text, "hard_beam.toml");
  REQUIRE(scene.contact.enabled);
  Assembly a = assemble(scene);
  const double r0 = a.simulation->body().lattice.spacing;
  // Contact keeps every pair apart: the closest pair at every tenth sample.
  struct Closest final : RunObserver {
    Record record;
    double closest = std::numeric_limits<double>::infinity();
    void on_sample(const Sample& s, const Simulation& sim) override {
      record.on_sample(s, sim);
      if (record.samples.size() % 10 == 1) closest = std::min(closest, closest_pair(sim));
    }
  } obs;
  const auto t0 = std::chrono::steady_clock::now();
  Outcome o;
  o.summary = run(*a.simulation, *a.tracker, a.control, obs);
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.record = obs.record;
  require_ran_through(o, 1.8);
  const std::size_t broken = o.record.samples.back().crack.broken_bonds;
  const double worst = o.record.max_abs_balance_error();
  WARN("crushed beam: " << broken << " broken bonds, closest pair " << obs.closest / r0 << " r0, shortest bond "
       << o.summary.min_bond_length_ratio << " r0, peak grip force " << o.summary.peak_grip_force / 1e5
       << " N; max |balance| " << worst << ", end " << o.record.samples.back().energy.balance_error() << "; wall "
       << o.wall_s << " s");
  CHECK(broken > 200);
  // Contact is as stiff as a bond: pairs come no closer than a bond compresses (0.96 r0 measured).
  CHECK(obs.closest > 0.85 * r0);
  // Linear bonds break at their peak force, an O(dt) error per break: 6.9% measured over ~450
  // breaks. The crushing is chaotic (see the fast plate): step fractions 0.86, 0.88 and 0.92
  // gave 6.9%, 7.9% and 6.6%; the bound is the largest plus a tenth, rounded up.
  CHECK(worst < 0.088);
}

// A free 30 x 30 lattice, every particle at a normal random velocity of 1e5 cm/s (about 0.1
// of the wave speed): bonds compress to about 0.86 r0 in the first drift, the adaptive step
// shortens, and the lattice shatters.
TEST_CASE("hard: a free lattice under a large random velocity field", "[hard][lattice]") {
  Scene scene = parse_scene(free_lattice(30, 30, 0.2, 0.001), "hard_random.toml");
  Assembly a = assemble(scene);
  random_velocities(a.simulation->state(), 1e5, 20090811);
  Outcome o = run_to_end(a);
  require_ran_through(o, 0.2);
  const Pieces p(*a.simulation);
  const double worst = o.record.max_abs_balance_error();
  WARN("random field: " << p.count() << " pieces, " << o.record.samples.back().crack.broken_bonds
       << " broken bonds, shortest sampled bond " << o.summary.min_bond_length_ratio << " r0, "
       << o.summary.step_changes << " step changes; max |balance| " << worst << "; wall " << o.wall_s << " s");
  CHECK(o.summary.min_bond_length_ratio < 0.9);
  CHECK(o.summary.step_changes >= 1);
  CHECK(p.count() > 100);
  // The kick across the step change takes the force at the compressed state for half the old
  // step (4.8% at the first step), then O(dt) per break over ~2000 breaks: 4.4% measured.
  // Step fractions 0.86 to 0.92 gave 4.35% to 4.41%; another seed (1) gave 5.0%, the field's
  // draw mattering more than the trajectory's bits. The bound is that plus a tenth, rounded up.
  CHECK(worst < 0.056);
}

// Three times that velocity: the first drift compresses bonds to 0.6 r0 and the kick across
// the step change multiplies the energy by 16. The adaptive step shortens the steps after the
// one that over-compressed, not that one, so this run cannot be accurate; the energy guard
// must stop it as failed, naming the cause, instead of letting it complete.
TEST_CASE("hard: a random velocity field past the adaptive step's reach fails clearly", "[hard][lattice]") {
  Scene scene = parse_scene(free_lattice(30, 30, 0.02, 0.001), "hard_random_limit.toml");
  Assembly a = assemble(scene);
  random_velocities(a.simulation->state(), 3e5, 20090811);
  struct Nothing final : RunObserver {
    void on_sample(const Sample&, const Simulation&) override {}
  } nothing;
  const RunSummary s = run(*a.simulation, *a.tracker, a.control, nothing);
  INFO(s.failure);
  CHECK(s.failure.find("the energy balance error is") != std::string::npos);
  CHECK(s.failure.find("likely cause: a motion so violent") != std::string::npos);
  CHECK(s.end_time < 0.02e-3);
}

// An 8 x 8 lattice with small random velocities (1e3 cm/s), no damping, no breaks, a million
// steps: the leapfrog's energy error oscillates and does not drift.
TEST_CASE("hard: a million steps of an intact lattice without damping", "[hard][lattice]") {
  const double dt = assemble(parse_scene(free_lattice(8, 8, 1.0, 0.1), "probe.toml")).simulation->time_step();
  const double end_ms = 1e6 * dt * 1e3;
  Scene scene = parse_scene(free_lattice(8, 8, end_ms, end_ms / 1000), "hard_long.toml");
  Assembly a = assemble(scene);
  random_velocities(a.simulation->state(), 1e3, 1);
  Outcome o = run_to_end(a);
  require_ran_through(o, end_ms);
  const std::vector<Sample>& samples = o.record.samples;
  REQUIRE(samples.size() > 900);
  CHECK(o.summary.steps >= 1000000);
  CHECK(samples.back().crack.broken_bonds == 0);
  // Drift: the mean error over the last tenth of the run against the first tenth.
  const std::size_t tenth = samples.size() / 10;
  double first = 0, last = 0;
  for (std::size_t i = 0; i < tenth; ++i) {
    first += samples[i].energy.balance_error() / static_cast<double>(tenth);
    last += samples[samples.size() - 1 - i].energy.balance_error() / static_cast<double>(tenth);
  }
  const double worst = o.record.max_abs_balance_error();
  WARN("million steps: " << o.summary.steps << " steps, shortest bond " << o.summary.min_bond_length_ratio
       << " r0; max |balance| " << worst << ", mean first tenth " << first << ", last tenth " << last << "; wall "
       << o.wall_s << " s");
  // The oscillation's amplitude depends on which modes the draw excites: 0.0043 measured;
  // step fractions 0.86 and 0.92 gave 0.0044 and 0.0054, seeds 2 and 3 gave 0.0068 and 0.0053.
  // The bound is the largest plus a tenth, rounded up.
  CHECK(worst < 0.0075);
  // 3.2e-4 measured; but the tenths' means move with the slow beating of the modes: the same
  // perturbations gave -1.0e-4, 2.0e-3, -1.3e-3 and 1.6e-3, so this bound holds this build's
  // trajectory only (docs/verification.md, hard cases).
  CHECK(std::abs(last - first) < 1e-3);
}
