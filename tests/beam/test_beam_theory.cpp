// The bare beam on rigid rollers against beam theory: the elastic slope of load against the
// mid-span deflection (relative to the supports) before any bond breaks.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "core/rigid_tools.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"

namespace {

using namespace hlpm;

// 12.7 cm by 15 rows at r0 = 0.1 cm (the CI beam's lattice), rollers of radius 0.2 cm under
// x = 0.1 and 12.6 cm (span 12.5 cm), loaded slowly (10 cm/s after a 2 ms ramp) so the
// flexural vibration is small beside the static response.
std::string slow_beam(const std::string& calibration) {
  return "name = \"slope\"\n[lattice]\nspacing_cm = 0.1\n"
         "[[material]]\nname = \"beam\"\nlaw = \"linear_brittle\"\nyoungs_modulus_GPa = 3.0\n"
         "tensile_strength_MPa = 60.0\ndensity_g_cm3 = 1.2\npoisson_ratio = 0.3333333333333333\n"
         "calibration = \"" +
         calibration +
         "\"\n"
         "[[region]]\nmaterial = \"beam\"\nx_cm = [0.0, 12.7]\nrows = [0, 14]\n"
         "[[support]]\nedge = \"bottom\"\nkind = \"roller\"\ncenter_x_cm = 0.1\nradius_cm = 0.2\n"
         "[[support]]\nedge = \"bottom\"\nkind = \"roller\"\ncenter_x_cm = 12.6\nradius_cm = 0.2\n"
         "[load]\nedge = \"top\"\nx_cm = [6.25, 6.45]\nvelocity_cm_s = [0.0, -10.0]\nramp_ms = 2.0\n"
         "[time]\nend_ms = 8.0\nmax_compression = 0.2\n";
}

struct Fit {
  double slope = 0;  // dyn/cm
  double max_abs_balance = 0;
  std::size_t broken = 0;
};

Fit measure(const std::string& calibration) {
  const Scene scene = parse_scene(slow_beam(calibration), "slope.toml");
  Assembly a = assemble(scene);
  Simulation& sim = *a.simulation;
  const TriangularLattice& lat = sim.body().lattice;
  const State& s = sim.state();
  // Mid-span bottom: the two bottom-row particles either side of x = 6.35; the supports: the
  // bottom-row particles over the rollers' axes.
  auto bottom = [&](double x) { return lat.index(static_cast<int>(std::lround((x - lat.origin_x) / lat.spacing)), 0); };
  const std::size_t m1 = bottom(6.3), m2 = bottom(6.4), s1 = bottom(0.1), s2 = bottom(12.6);
  const double y0 = s.y[m1];
  std::vector<double> load, deflection;
  Fit fit;
  while (s.time < 8.0e-3) {
    const bool measure = sim.state().step % 50 == 0;
    sim.step(measure);
    // The balance is a fraction of the work done, which is near 0 over the first steps.
    if (measure && s.time > 1.0e-3)
      fit.max_abs_balance = std::max(fit.max_abs_balance, std::abs(sim.energy().balance_error()));
    if (!measure || s.time < 2.0e-3) continue;
    const double mid = 0.5 * (s.y[m1] + s.y[m2]) - y0;
    const double support = 0.5 * (s.y[s1] + s.y[s2]) - y0;
    load.push_back(-sim.reaction(a.load->motion)[1]);
    deflection.push_back(support - mid);
  }
  fit.broken = sim.broken_bonds();
  // Least squares through the origin: the beam starts unloaded.
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < load.size(); ++i) {
    sxy += load[i] * deflection[i];
    sxx += deflection[i] * deflection[i];
  }
  fit.slope = sxy / sxx;
  return fit;
}

// Timoshenko's simply supported beam under a central point load P over span L:
// deflection = P L^3 / (48 E I) + P L / (4 k G A), per thickness t = r0 (the particle mass's),
// with I = t h^3 / 12, A = t h, h = rows * row pitch (each row stands for a strip one pitch
// deep), G = E / (2 (1 + nu)) and Cowper's k = 10 (1 + nu) / (12 + 11 nu) for a rectangle.
double timoshenko_stiffness(double E, double nu, double r0, double rows, double span) {
  const double t = r0, h = rows * r0 * std::sqrt(3.0) / 2.0;
  const double I = t * h * h * h / 12.0, A = t * h, G = E / (2.0 * (1.0 + nu));
  const double k = 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu);
  return 1.0 / (span * span * span / (48.0 * E * I) + span / (4.0 * k * G * A));
}

}  // namespace

TEST_CASE("beam on rollers: the elastic slope is Timoshenko's simply supported beam", "[beam][theory]") {
  // docs/model.md 3.3: central springs of S0 = E r0 give the plane-stress lattice E_lat t = 2 S0 / sqrt(3)
  // with t = r0 and nu = 1/3 ("paper"); "lattice-exact" makes the lattice's E the target itself.
  const double E = 3.0e10, r0 = 0.1;
  const double E_paper = 2.0 * E / std::sqrt(3.0);
  for (const auto& [calibration, E_lattice] : {std::pair<std::string, double>{"paper", E_paper}, {"lattice-exact", E}}) {
    INFO("calibration " << calibration);
    const Fit fit = measure(calibration);
    const double theory = timoshenko_stiffness(E_lattice, 1.0 / 3.0, r0, 15, 12.5);
    INFO("measured " << fit.slope << " dyn/cm, Timoshenko " << theory << " dyn/cm");
    CHECK(fit.broken == 0);  // elastic throughout
    CHECK(fit.max_abs_balance < 1e-3);
    // 5%: the beam is 15 rows deep, so where its surface lies is known to a fraction of a pitch
    // (one pitch in 15 moves h^3 by 20%); Timoshenko's shear term and the rollers' contact
    // spreading over a few particles account for a few percent at span/depth 9.6.
    CHECK(fit.slope == Approx(theory).epsilon(0.05));
  }
}

TEST_CASE("rigid rollers push and never pull", "[beam][theory]") {
  const Scene scene = parse_scene(slow_beam("paper"), "slope.toml");
  Assembly a = assemble(scene);
  Simulation& sim = *a.simulation;
  const RigidTools* tools = nullptr;
  for (const auto& e : sim.effects())
    if (const auto* t = dynamic_cast<const RigidTools*>(e.get())) tools = t;
  REQUIRE(tools != nullptr);
  REQUIRE(tools->tools().size() == 2);
  double min_push = 0, max_push = 0;
  for (int i = 0; i < 20000; ++i) {
    sim.step(false);
    for (std::size_t t = 0; t < 2; ++t) {
      const double push = tools->reaction(t)[1];
      min_push = std::min(min_push, push);
      max_push = std::max(max_push, push);
    }
  }
  CHECK(min_push >= 0.0);
  CHECK(max_push > 0.0);
  // Lifting the beam off a roller: no force at all.
  State& s = sim.state();
  for (std::size_t k = 0; k < s.size(); ++k) s.y[k] += 0.5;
  sim.step(false);
  CHECK(tools->reaction(0)[1] == 0.0);
  CHECK(tools->reaction(1)[1] == 0.0);
}
