// The leapfrog of docs/model.md 2 on one harmonic bond, against the exact solution.
#include <catch2/catch.hpp>
#include <cmath>

#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {

constexpr double kR0 = 0.2, kE = 1e11, kRho = 2.0;

// Two particles joined by one linear bond, the right one displaced by a0 and released.
std::unique_ptr<Simulation> dimer(double dt, double a0) {
  auto sim = bonds_only(grid_body(linear_material(kE, 0.5, kRho, kR0), kR0, 2, 1), dt);
  sim->state().x[1] += a0;
  return sim;
}

double omega() {
  // Relative coordinate: reduced mass m/2, so omega^2 = 2 S0 / m.
  return std::sqrt(2.0 * kE * kR0 / particle_mass(kRho, kR0));
}

// Stretch of the bond at time T, advanced with step dt; T must be a whole number of steps.
double stretch_at(double T, int steps, double a0) {
  auto sim = dimer(T / steps, a0);
  for (int k = 0; k < steps; ++k) sim->step(false);
  return sim->state().x[1] - sim->state().x[0] - kR0;
}

}  // namespace

TEST_CASE("leapfrog: energy of one harmonic bond stays bounded over 1e5 steps", "[leapfrog]") {
  const double a0 = 0.01 * kR0;
  const double dt = 0.2 / omega();
  auto sim = dimer(dt, a0);
  const double e0 = 0.5 * kE * kR0 * a0 * a0;
  double worst = 0;
  for (int k = 0; k < 100000; ++k) {
    const bool measure = k % 97 == 0;
    sim->step(measure);
    if (measure) {
      const double e = sim->energy().kinetic + sim->energy().potential;
      worst = std::max(worst, std::abs(e - e0) / e0);
    }
  }
  INFO("largest relative energy error over 1e5 steps: " << worst);
  // Leapfrog's energy error oscillates with amplitude O((omega dt)^2) and does not drift.
  CHECK(worst < 0.02);
  CHECK(worst > 0.0);
  // The late error is no larger than the bound the early oscillation sets: no drift.
  const double late_stretch = sim->state().x[1] - sim->state().x[0] - kR0;
  CHECK(std::abs(late_stretch) <= a0 * 1.01);
}

TEST_CASE("leapfrog: the error falls as dt^2", "[leapfrog]") {
  const double a0 = 1e-4 * kR0;
  const double T = 3.7 / omega();
  const double exact = a0 * std::cos(omega() * T);
  double errors[3];
  const int steps[3] = {40, 80, 160};
  for (int i = 0; i < 3; ++i) errors[i] = std::abs(stretch_at(T, steps[i], a0) - exact);
  INFO("errors at dt, dt/2, dt/4: " << errors[0] << " " << errors[1] << " " << errors[2]);
  const double order1 = std::log2(errors[0] / errors[1]);
  const double order2 = std::log2(errors[1] / errors[2]);
  CHECK(order1 == Approx(2.0).margin(0.15));
  CHECK(order2 == Approx(2.0).margin(0.15));
}

TEST_CASE("leapfrog: the first kick is half a step (Eq. 18)", "[leapfrog]") {
  const double a0 = 1e-3 * kR0;
  const double dt = 0.1 / omega();
  auto sim = dimer(dt, a0);
  const double m = particle_mass(kRho, kR0);
  const double force = kE * kR0 * a0;  // on the right particle, pulling it back
  sim->step(false);
  CHECK(sim->state().vx[1] == Approx(-0.5 * dt * force / m).epsilon(1e-12));
  CHECK(sim->state().x[1] == Approx(kR0 + a0 - 0.5 * dt * dt * force / m).epsilon(1e-12));
}
