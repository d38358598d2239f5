// The lattice's stable step (docs/model.md 2): 2/sqrt(6k/m), not Eq. 21's single-spring 2/sqrt(k/m).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/stable_step.hpp"
#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {

constexpr double kR0 = 0.2, kE = 1.5e12, kRho = 2.0;

// Largest displacement from the reference after running a free lattice with a small random
// perturbation, relative to the perturbation; infinity when the state went non-finite or the
// runaway guard stopped the run (a particle moving half a spacing in one step).
double growth(double dt, int steps, std::string* failure = nullptr) {
  // A failure strain of 10: the bonds never break, so only the integrator decides.
  Body body = grid_body(linear_material(kE, 10.0, kRho, kR0), kR0, 24, 24);
  auto sim = bonds_only(std::move(body), dt, 0.99);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double amplitude = 1e-6 * kR0;
  State& s = sim->state();
  const std::vector<double> x0 = s.x, y0 = s.y;
  for (std::size_t k = 0; k < s.size(); ++k) {
    s.x[k] += amplitude * u(rng);
    s.y[k] += amplitude * u(rng);
  }
  double worst = 0;
  for (int k = 0; k < steps; ++k) {
    try {
      sim->step(false);
    } catch (const SimulationFailure& e) {
      if (failure) *failure = e.what();
      return std::numeric_limits<double>::infinity();
    }
    if (k % 50 != 0 && k != steps - 1) continue;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double d = std::hypot(s.x[i] - x0[i], s.y[i] - y0[i]);
      if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
      worst = std::max(worst, d);
    }
  }
  return worst / amplitude;
}

}  // namespace

TEST_CASE("the lattice limit is sqrt(6) times smaller than Eq. 21's", "[stable_step]") {
  const double m = particle_mass(kRho, kR0), k = kE * kR0;
  CHECK(single_bond_time_step(k, m) / lattice_time_step(k, m) == Approx(std::sqrt(6.0)));
  // The assembled effect reports the same limit at rest stiffness.
  auto sim = bonds_only(grid_body(linear_material(kE, 10.0, kRho, kR0), kR0, 4, 4), 1e-9, 0.0);
  CHECK(stable_time_step(sim->effects()) == Approx(lattice_time_step(k, m)).epsilon(1e-12));
}

TEST_CASE("a free lattice below the computed limit stays bounded, above it blows up", "[stable_step]") {
  const double limit = lattice_time_step(kE * kR0, particle_mass(kRho, kR0));
  std::string failure;
  const double below = growth(0.9 * limit, 4000);
  const double above = growth(1.1 * limit, 4000, &failure);
  INFO("growth at 0.9x: " << below << ", at 1.1x: " << above);
  CHECK(below < 20.0);
  CHECK(above > 1e6);
  // The guard stopped the unstable run and names the particle, its bonds and the cause.
  CHECK(failure.find("particle") != std::string::npos);
  CHECK(failure.find("its bonds: bonds: ") != std::string::npos);
  CHECK(failure.find("likely cause: the time step is too large") != std::string::npos);
}

TEST_CASE("Eq. 21's single-bond limit is unsafe on the lattice", "[stable_step]") {
  const double eq21 = single_bond_time_step(kE * kR0, particle_mass(kRho, kR0));
  const double g = growth(0.9 * eq21, 2000);
  INFO("growth at 0.9x Eq. 21's limit: " << g);
  CHECK(g > 1e6);
}

TEST_CASE("the LJ step accounts for compression", "[stable_step]") {
  const auto lj = lennard_jones_from_modulus(7, 14, kR0, kE);
  const BondLaw law = lj;
  CHECK(law.max_stiffness(kR0) == Approx(kE * kR0));
  // At 0.9 r0 the (7,14) bond is 7.4 times stiffer than at rest: the step must shrink. From
  // F = -G/r^p + H/r^q with F(r0) = 0, |dF/dr| / S0 at r = x r0 is
  // (q x^-(q+1) - p x^-(p+1)) / (q - p); and the slope of the law's own force, by a central
  // difference, must agree.
  const double x = 0.9, p = 7, q = 14;
  const double closed = (q * std::pow(x, -(q + 1)) - p * std::pow(x, -(p + 1))) / (q - p);
  const double h = 1e-6 * kR0;
  const double slope = std::abs(law.force(x * kR0 + h) - law.force(x * kR0 - h)) / (2 * h);
  CHECK(closed == Approx(7.391).epsilon(1e-3));
  CHECK(slope / (kE * kR0) == Approx(closed).epsilon(1e-6));
  CHECK(law.max_stiffness(0.9 * kR0) / (kE * kR0) == Approx(closed).epsilon(1e-9));
  // Stretched, the bond softens: the rest stiffness stays the bound.
  CHECK(law.max_stiffness(1.05 * kR0) == Approx(kE * kR0));
}

namespace {
// Two particles of a (7,14) bond driven together at speed v, with the step of its rest stiffness.
std::unique_ptr<Simulation> collision(bool adaptive, double v, double fraction) {
  Body body = grid_body(lj_material(7, 14, kE, kRho, kR0), kR0, 2, 1);
  const Material m = body.materials.front();
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(std::make_unique<AxialBonds>("bonds", body.lattice, m.law, body.bond, particle_mass(kRho, kR0), 0.0));
  SimulationOptions o;
  o.step_fraction = fraction;
  effects.front()->set_compression_allowance(0.05);
  o.time_step = o.step_fraction * stable_time_step(effects);
  o.max_compression = 0.05;
  o.adaptive = adaptive;
  auto sim = std::make_unique<Simulation>(std::move(body), std::move(effects), std::vector<PrescribedMotion>{}, o);
  sim->state().vx[0] = v;
  sim->state().vx[1] = -v;
  return sim;
}
}  // namespace

TEST_CASE("compression past the allowed range: the guard stops, or the adaptive step shortens", "[stable_step]") {
  // Fast enough to compress the bond past the 5% the first step allows for; the pair closes
  // by 4% of r0 a step, a violent collision that the leapfrog resolves only roughly at 0.9 of
  // the limit (12% energy error, 1.5% at 0.45).
  const double v = 4.0e4;
  auto fixed = collision(false, v, 0.9);
  bool failed = false;
  try {
    for (int k = 0; k < 20000; ++k) fixed->step(false);
  } catch (const SimulationFailure& e) {
    failed = true;
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.find("compressed to r/r0") != std::string::npos);
    CHECK(msg.find("time.max_compression") != std::string::npos);
  }
  CHECK(failed);

  // The adaptive run goes through; its energy error is the leapfrog's own and falls with the
  // step fraction (second order).
  double error[2];
  const double fractions[2] = {0.9, 0.45};
  for (int f = 0; f < 2; ++f) {
    auto adaptive = collision(true, v, fractions[f]);
    const double dt0 = adaptive->time_step();
    adaptive->step(true);
    const double e0 = adaptive->energy().kinetic + adaptive->energy().potential;
    double shortest = 1.0, worst = 0.0;
    for (int k = 1; k < 20000; ++k) {
      adaptive->step(k % 10 == 0);
      shortest = std::min(shortest, adaptive->effects().front()->min_length_ratio(adaptive->state()));
      if (k % 10 == 0) {
        // The pair rebounds and may break its bond: the energy it took counts.
        const double e =
            adaptive->energy().kinetic + adaptive->energy().potential + adaptive->energy().released;
        worst = std::max(worst, std::abs(e - e0) / e0);
      }
    }
    INFO("fraction " << fractions[f] << ": shortest r/r0 " << shortest << ", step changes "
                     << adaptive->step_changes() << ", energy error " << worst);
    CHECK(shortest < 0.95);
    CHECK(adaptive->step_changes() > 0);
    CHECK(adaptive->time_step() < dt0);
    CHECK(std::isfinite(adaptive->state().x[1]));
    error[f] = worst;
  }
  CHECK(error[1] < error[0] / 4);
}
