// Hard cases: runs far from the paper's gentle loading, each to its end with every sampled
// value finite and the energy books balanced within a stated bound.
#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <string>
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

// What changes a chaotic run's trajectory without changing its physics: another step fraction
// (every bit of the trajectory moves) or, for a random velocity field, another draw. The
// bounds below are set from these runs (docs/verification.md, hard cases): each is the largest
// value of its measure over the case's own run and its perturbed runs, plus a tenth, rounded
// up to two digits (bound_from). test_hard "[.spread]" runs them and checks that every bound
// is what that rule gives.
struct Perturbation {
  std::optional<double> step_fraction;  // the scene's own when empty
  std::optional<std::uint64_t> seed;    // the case's own when empty
};

std::string label(const Perturbation& p) {
  std::ostringstream s;
  if (p.step_fraction) s << "step fraction " << *p.step_fraction;
  if (p.seed) s << (p.step_fraction ? ", " : "") << "seed " << *p.seed;
  return p.step_fraction || p.seed ? s.str() : "the case's own run";
}

const std::vector<Perturbation> kStepFractions = {{0.86, {}}, {0.88, {}}, {0.92, {}}};

// The step fractions, then draws of the random velocities other than the case's own.
std::vector<Perturbation> step_fractions_and_seeds(std::initializer_list<std::uint64_t> seeds) {
  std::vector<Perturbation> p = kStepFractions;
  for (std::uint64_t seed : seeds) p.push_back({{}, seed});
  return p;
}

Assembly assemble_perturbed(Scene scene, const Perturbation& p) {
  if (p.step_fraction) scene.time.step_fraction = *p.step_fraction;
  return assemble(scene);
}

// The largest value plus a tenth, rounded up to two significant digits.
double bound_from(double largest) {
  const double v = 1.1 * largest;
  const double unit = std::pow(10.0, std::floor(std::log10(v)) - 1);
  return std::ceil(v / unit * (1 - 1e-12)) * unit;
}

// A measure of a case and the bound it must stay under.
struct Bound {
  const char* measure;
  double value;
};

// Runs a case as it is and perturbed, prints each bounded measure's values, and checks that
// each bound is what bound_from gives for the largest of them.
template <class Case>
void check_bounds_cover_spread(const char* name, const std::vector<Bound>& bounds, Case run_case,
                               const std::vector<Perturbation>& perturbations) {
  std::vector<Perturbation> runs = {Perturbation{}};
  runs.insert(runs.end(), perturbations.begin(), perturbations.end());
  std::vector<std::vector<double>> values(bounds.size());
  for (const Perturbation& p : runs) {
    const std::vector<double> m = run_case(p);
    REQUIRE(m.size() == bounds.size());
    for (std::size_t i = 0; i < m.size(); ++i) {
      values[i].push_back(m[i]);
      std::printf("%s, %s: %s %.3g\n", name, label(p).c_str(), bounds[i].measure, m[i]);
    }
    std::fflush(stdout);
  }
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    const double largest = *std::max_element(values[i].begin(), values[i].end());
    std::printf("%s: %s: largest %.3g, bound %.3g, rule gives %.3g\n", name, bounds[i].measure, largest,
                bounds[i].value, bound_from(largest));
    INFO(name << ": " << bounds[i].measure << ": largest " << largest);
    CHECK(bounds[i].value == Approx(bound_from(largest)).epsilon(1e-9));
  }
}

// Grips at the paper's 40 cm/s on the 12 cm brittle plate to the paper's 12 ms: the grip force
// drops at 1.7 ms and the main crack reaches the far edge at 4.2 ms, a loose chain keeps the
// halves joined until 8.7 ms, and once it breaks the released faces recoil into compression.
struct Separating {
  Outcome o;
  std::size_t sep = 0;  // the first sample at which no chain of intact bonds joins the two grips
  double before = 1.0, after = 1.0;  // shortest bond before the first break, after separation
  double intact_balance = 0, worst = 0, drift_after = 0;
  std::vector<double> bounded() const { return {intact_balance, worst, drift_after}; }
};

Separating separating_plate(const Perturbation& perturbation) {
  Assembly a = assemble_perturbed(parse_scene(plate("/tests/data/small_plate.toml", "40.0", "12.0", "0.01"),
                                              "hard_plate.toml"),
                                  perturbation);
  Simulation& sim = *a.simulation;
  REQUIRE(sim.motions().size() == 2);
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
  Separating r;
  r.o.summary = run(sim, *a.tracker, a.control, obs);
  r.o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.o.record = obs.record;
  require_ran_through(r.o, 12.0);
  REQUIRE(obs.at.has_value());
  const std::vector<Sample>& samples = r.o.record.samples;
  r.sep = *obs.at;
  std::size_t first_break = 0;
  while (first_break < samples.size() && samples[first_break].crack.broken_bonds == 0) ++first_break;
  REQUIRE(first_break < r.sep);
  for (std::size_t i = 0; i < first_break; ++i) {
    r.before = std::min(r.before, r.o.record.min_ratio[i]);
    r.intact_balance = std::max(r.intact_balance, std::abs(samples[i].energy.balance_error()));
  }
  for (std::size_t i = r.sep; i < samples.size(); ++i) {
    r.after = std::min(r.after, r.o.record.min_ratio[i]);
    r.drift_after = std::max(r.drift_after,
                             std::abs(samples[i].energy.balance_error() - samples[r.sep].energy.balance_error()));
  }
  r.worst = r.o.record.max_abs_balance_error();
  return r;
}

// Before any break the leapfrog's books close to rounding and the LJ anharmonicity; each break
// drops a finite bond force within one step, an O(dt) error per break, over the ~190 breaks of
// this plate (tests/cli: the error falls with the step); once the halves are apart, few bonds
// break and the books must not drift.
const std::vector<Bound> kSeparatingBounds = {{"|balance| before the first break", 4.1e-7},
                                              {"max |balance|", 0.026},
                                              {"balance change after separation", 8.9e-4}};

}  // namespace

TEST_CASE("hard: the brittle plate separates completely and its released faces snap back", "[hard][plate]") {
  const Separating r = separating_plate({});
  const std::vector<Sample>& samples = r.o.record.samples;
  WARN("brittle plate: separated at " << samples[r.sep].time * 1e3 << " ms (" << samples[r.sep].crack.broken_bonds
       << " broken bonds, " << samples.back().crack.broken_bonds << " at the end); shortest bond while intact "
       << r.before << " r0, after separation " << r.after << " r0; |balance| before the first break "
       << r.intact_balance << ", max " << r.worst << ", change after separation " << r.drift_after << "; wall "
       << r.o.wall_s << " s");
  CHECK(samples[r.sep].time < 11e-3);  // separated with time left for the recoil
  // The recoil compresses bonds further than the loading ever did.
  CHECK(r.after < r.before - 0.01);
  const std::vector<double> m = r.bounded();
  for (std::size_t i = 0; i < m.size(); ++i) {
    INFO(kSeparatingBounds[i].measure);
    CHECK(m[i] < kSeparatingBounds[i].value);
  }
}

namespace {

// The 64 cm plate of the paper with grips at 4000 cm/s: the lattice tears at many places at once.
struct Fragmenting {
  Outcome o;
  std::size_t pieces = 0, broken = 0;
  std::vector<double> bounded() const { return {o.record.max_abs_balance_error()}; }
};

Fragmenting fast_plate(const Perturbation& perturbation) {
  Assembly a = assemble_perturbed(
      parse_scene(plate("/experiments/notched_plate_brittle.toml", "4000.0", "0.5", "0.002"), "hard_fast_plate.toml"),
      perturbation);
  Fragmenting r;
  r.o = run_to_end(a);
  require_ran_through(r.o, 0.5);
  r.pieces = Pieces(*a.simulation).count();
  r.broken = r.o.record.samples.back().crack.broken_bonds;
  return r;
}

// O(dt) per break over thousands of breaks. The fragmentation is chaotic: another compiler's
// or CPU's rounding gives another sequence of breaks, as another step fraction does here.
const std::vector<Bound> kFragmentingBounds = {{"max |balance|", 0.035}};

}  // namespace

TEST_CASE("hard: the plate pulled 100 times faster than the paper fragments", "[hard][plate]") {
  const Fragmenting r = fast_plate({});
  WARN("fast plate: " << r.pieces << " pieces, " << r.broken << " broken bonds, shortest bond "
       << r.o.summary.min_bond_length_ratio << " r0, " << r.o.summary.step_changes << " step changes; max |balance| "
       << r.bounded()[0] << "; wall " << r.o.wall_s << " s");
  CHECK(r.pieces > 50);
  CHECK(r.broken > 3000);
  // The impact of the grips' start compresses bonds past the step's range: the adaptive step acts.
  CHECK(r.o.summary.step_changes >= 1);
  CHECK(r.bounded()[0] < kFragmentingBounds[0].value);
}

namespace {

// The coarse CI beam resting on a support along its whole bottom, crushed by a 2 cm platen at
// 500 cm/s (ten times the paper's load speed) to 0.9 cm, three quarters of its depth.
struct Crushing {
  Outcome o;
  double r0 = 0, closest = std::numeric_limits<double>::infinity();
  std::vector<double> bounded() const { return {o.record.max_abs_balance_error()}; }
};

Crushing crushed_beam(const Perturbation& perturbation) {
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
  Assembly a = assemble_perturbed(scene, perturbation);
  Crushing r;
  r.r0 = a.simulation->body().lattice.spacing;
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
  r.o.summary = run(*a.simulation, *a.tracker, a.control, obs);
  r.o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.o.record = obs.record;
  r.closest = obs.closest;
  require_ran_through(r.o, 1.8);
  return r;
}

// Linear bonds break at their peak force, an O(dt) error per break, over ~420 breaks; the
// crushing is chaotic (see the fast plate).
const std::vector<Bound> kCrushingBounds = {{"max |balance|", 0.069}};

}  // namespace

TEST_CASE("hard: the beam crushed under its load far past failure, with contact", "[hard][beam]") {
  const Crushing r = crushed_beam({});
  const std::size_t broken = r.o.record.samples.back().crack.broken_bonds;
  WARN("crushed beam: " << broken << " broken bonds, closest pair " << r.closest / r.r0 << " r0, shortest bond "
       << r.o.summary.min_bond_length_ratio << " r0, peak grip force " << r.o.summary.peak_grip_force / 1e5
       << " N; max |balance| " << r.bounded()[0] << ", end " << r.o.record.samples.back().energy.balance_error()
       << "; wall " << r.o.wall_s << " s");
  CHECK(broken > 200);
  // Contact is as stiff as a bond: pairs come no closer than a bond compresses (0.96 r0 measured).
  CHECK(r.closest > 0.85 * r.r0);
  CHECK(r.bounded()[0] < kCrushingBounds[0].value);
}

namespace {

// A free 30 x 30 lattice, every particle at a normal random velocity of 1e5 cm/s (about 0.1
// of the wave speed): bonds compress to about 0.86 r0 in the first drift, the adaptive step
// shortens, and the lattice shatters.
constexpr std::uint64_t kFieldSeed = 20090811;

struct Shattering {
  Outcome o;
  std::size_t pieces = 0;
  std::vector<double> bounded() const { return {o.record.max_abs_balance_error()}; }
};

Shattering random_field(const Perturbation& perturbation) {
  Assembly a = assemble_perturbed(parse_scene(free_lattice(30, 30, 0.2, 0.001), "hard_random.toml"), perturbation);
  random_velocities(a.simulation->state(), 1e5, perturbation.seed.value_or(kFieldSeed));
  Shattering r;
  r.o = run_to_end(a);
  require_ran_through(r.o, 0.2);
  r.pieces = Pieces(*a.simulation).count();
  return r;
}

// The kick across the step change takes the force at the compressed state for half the old
// step (4.8% at the first step), then O(dt) per break over ~2000 breaks; the field's draw
// matters more than the trajectory's bits.
const std::vector<Bound> kShatteringBounds = {{"max |balance|", 0.064}};

}  // namespace

TEST_CASE("hard: a free lattice under a large random velocity field", "[hard][lattice]") {
  const Shattering r = random_field({});
  WARN("random field: " << r.pieces << " pieces, " << r.o.record.samples.back().crack.broken_bonds
       << " broken bonds, shortest sampled bond " << r.o.summary.min_bond_length_ratio << " r0, "
       << r.o.summary.step_changes << " step changes; max |balance| " << r.bounded()[0] << "; wall " << r.o.wall_s
       << " s");
  CHECK(r.o.summary.min_bond_length_ratio < 0.9);
  CHECK(r.o.summary.step_changes >= 1);
  CHECK(r.pieces > 100);
  CHECK(r.bounded()[0] < kShatteringBounds[0].value);
}

// Three times that velocity: the first drift compresses bonds to 0.6 r0 and the kick across
// the step change multiplies the energy by 16. The adaptive step shortens the steps after the
// one that over-compressed, not that one, so this run cannot be accurate; the energy guard
// must stop it as failed, naming the cause, instead of letting it complete.
TEST_CASE("hard: a random velocity field past the adaptive step's reach fails clearly", "[hard][lattice]") {
  Scene scene = parse_scene(free_lattice(30, 30, 0.02, 0.001), "hard_random_limit.toml");
  Assembly a = assemble(scene);
  random_velocities(a.simulation->state(), 3e5, kFieldSeed);
  struct Nothing final : RunObserver {
    void on_sample(const Sample&, const Simulation&) override {}
  } nothing;
  const RunSummary s = run(*a.simulation, *a.tracker, a.control, nothing);
  INFO(s.failure);
  CHECK(s.failure.find("the energy balance error is") != std::string::npos);
  CHECK(s.failure.find("likely cause: a motion so violent") != std::string::npos);
  CHECK(s.end_time < 0.02e-3);
}

namespace {

// An 8 x 8 lattice with small random velocities (1e3 cm/s), no damping, no breaks, a million
// steps: the leapfrog's energy error oscillates and does not drift.
constexpr std::uint64_t kQuietSeed = 1;

struct Oscillating {
  Outcome o;
  double first = 0, last = 0;  // mean balance error over the first and the last tenth
  std::vector<double> bounded() const { return {o.record.max_abs_balance_error(), std::abs(last - first)}; }
};

Oscillating million_steps(const Perturbation& perturbation) {
  Scene probe = parse_scene(free_lattice(8, 8, 1.0, 0.1), "probe.toml");
  const double dt = assemble_perturbed(probe, perturbation).simulation->time_step();
  const double end_ms = 1e6 * dt * 1e3;
  Assembly a = assemble_perturbed(parse_scene(free_lattice(8, 8, end_ms, end_ms / 1000), "hard_long.toml"),
                                  perturbation);
  random_velocities(a.simulation->state(), 1e3, perturbation.seed.value_or(kQuietSeed));
  Oscillating r;
  r.o = run_to_end(a);
  require_ran_through(r.o, end_ms);
  const std::vector<Sample>& samples = r.o.record.samples;
  REQUIRE(samples.size() > 900);
  CHECK(r.o.summary.steps >= 1000000);
  CHECK(samples.back().crack.broken_bonds == 0);
  const std::size_t tenth = samples.size() / 10;
  for (std::size_t i = 0; i < tenth; ++i) {
    r.first += samples[i].energy.balance_error() / static_cast<double>(tenth);
    r.last += samples[samples.size() - 1 - i].energy.balance_error() / static_cast<double>(tenth);
  }
  return r;
}

// The oscillation's amplitude depends on which modes the draw excites; the tenths' means move
// with the slow beating of the modes, so the drift bound covers what that beating gives.
const std::vector<Bound> kOscillatingBounds = {{"max |balance|", 0.0058},
                                               {"|mean of the last tenth - mean of the first|", 2.5e-3}};

}  // namespace

TEST_CASE("hard: a million steps of an intact lattice without damping", "[hard][lattice]") {
  const Oscillating r = million_steps({});
  WARN("million steps: " << r.o.summary.steps << " steps, shortest bond " << r.o.summary.min_bond_length_ratio
       << " r0; max |balance| " << r.bounded()[0] << ", mean first tenth " << r.first << ", last tenth " << r.last
       << "; wall " << r.o.wall_s << " s");
  const std::vector<double> m = r.bounded();
  for (std::size_t i = 0; i < m.size(); ++i) {
    INFO(kOscillatingBounds[i].measure);
    CHECK(m[i] < kOscillatingBounds[i].value);
  }
}

// The runs the bounds above are set from, 25 of them (about a minute): hidden from make test;
// build/tests/test_hard "[.spread]" runs them (docs/verification.md, hard cases).
TEST_CASE("hard: every bound is the largest of its case's perturbed runs plus a tenth", "[.spread]") {
  check_bounds_cover_spread("brittle plate", kSeparatingBounds,
                            [](const Perturbation& p) { return separating_plate(p).bounded(); }, kStepFractions);
  check_bounds_cover_spread("fast plate", kFragmentingBounds,
                            [](const Perturbation& p) { return fast_plate(p).bounded(); }, kStepFractions);
  check_bounds_cover_spread("crushed beam", kCrushingBounds,
                            [](const Perturbation& p) { return crushed_beam(p).bounded(); }, kStepFractions);
  check_bounds_cover_spread("random field", kShatteringBounds,
                            [](const Perturbation& p) { return random_field(p).bounded(); }, step_fractions_and_seeds({1, 2, 3}));
  check_bounds_cover_spread("million steps", kOscillatingBounds,
                            [](const Perturbation& p) { return million_steps(p).bounded(); },
                            step_fractions_and_seeds({2, 3, 4}));
}
