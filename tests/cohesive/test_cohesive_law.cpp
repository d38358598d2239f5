// The cohesive (bilinear softening) bond law (docs/model.md 3.7): its force against its energy,
// its envelope, the energy one bond dissipates against the fracture energy, unloading along the
// secant, the bond loop against the law in both precisions, and the scene keys.
#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>

#include "core/calibration.hpp"
#include "core/stable_step.hpp"
#include "core/units.hpp"
#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {

constexpr double kR0 = 0.1;                                     // cm
constexpr double kE = 25.0 * units::dyn_per_cm2_per_GPa;         // a mortar
constexpr double kSigma = 3.0 * units::dyn_per_cm2_per_MPa;
constexpr double kGF = 60.0 * units::erg_per_cm2_per_J_per_m2;  // 60 J/m^2
constexpr double kDensity = 2.3;

CohesiveLaw mortar_law() { return cohesive_from_modulus(kR0, kE, kSigma, 0.0, bond_fracture_energy(kGF, kR0)); }

Material mortar() {
  Material m;
  m.name = "mortar";
  m.density = kDensity;
  m.law = mortar_law();
  return m;
}

// Two particles and their bond, particle 0 held and particle 1 moved along x by `speed` cm/s
// (or both held with speed 0, the positions then set by the test).
std::unique_ptr<Simulation> pulled_bond(double speed, Precision precision = Precision::Double) {
  Body body = grid_body(mortar(), kR0, 2, 1);
  const Material m = body.materials.front();
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(std::make_unique<AxialBonds>("bonds", body.lattice, m.law, body.bond,
                                                 particle_mass(m.density, kR0), 0.5, nullptr, precision));
  std::vector<PrescribedMotion> motions;
  motions.emplace_back("held", std::vector<std::uint32_t>{0}, true, true, 0.0, 0.0);
  motions.emplace_back("pulled", std::vector<std::uint32_t>{1}, true, true, speed, 0.0);
  SimulationOptions options;
  options.time_step = 0.5 * lattice_time_step(m.law.stiffness_at_rest(), particle_mass(m.density, kR0));
  options.max_compression = 0.5;
  return std::make_unique<Simulation>(std::move(body), std::move(effects), std::move(motions), options);
}

const AxialBonds& bonds_of(const Simulation& sim) { return dynamic_cast<const AxialBonds&>(*sim.effects().front()); }

// The bond's force on particle 1 along x at length r, as the bond loop gives it; its history
// afterwards; the energy that evaluation dissipated.
struct Evaluation {
  double force, history, dissipated;
};
Evaluation evaluate_at(Simulation& sim, double r) {
  State& s = sim.state();
  s.x[1] = s.x[0] + r;
  s.y[1] = s.y[0];
  std::fill(s.fx.begin(), s.fx.end(), 0.0);
  std::fill(s.fy.begin(), s.fy.end(), 0.0);
  std::vector<BreakEvent> breaks;
  ForceContext ctx{s, breaks};
  sim.effects().front()->add_forces(ctx);
  return {s.fx[1], bonds_of(sim).history(0, 0), ctx.dissipated};
}

}  // namespace

TEST_CASE("cohesive: the force is minus the derivative of the stored energy at a fixed history", "[cohesive]") {
  const CohesiveLaw law = mortar_law();
  const double e0 = law.peak_strain, eu = law.ultimate_strain;
  REQUIRE(eu > 10 * e0);
  for (double kappa : {e0, 2 * e0, 0.5 * (e0 + eu), 0.9 * eu}) {
    for (double strain : {-0.5 * e0, -1e-6, 1e-6, 0.5 * e0, 0.99 * kappa}) {
      INFO("kappa = " << kappa << ", strain = " << strain);
      const double r = kR0 * (1 + strain), h = 1e-4 * kR0 * e0;
      const double slope = (law.energy(r + h, kappa) - law.energy(r - h, kappa)) / (2 * h);
      CHECK(law.force(r, kappa) == Approx(-slope).epsilon(1e-6));
    }
  }
}

TEST_CASE("cohesive: the envelope rises to the peak force at sigma_TS/E and falls linearly to zero at the ultimate strain",
          "[cohesive]") {
  const CohesiveLaw law = mortar_law();
  const double e0 = law.peak_strain, eu = law.ultimate_strain;
  const double peak = kSigma * kR0 * kR0;  // S0 eps0 r0 = E r0 (sigma/E) r0
  CHECK(e0 == Approx(kSigma / kE));
  // To the rounding of r - r0 at a strain of 1e-4: 1e-12.
  CHECK(-law.force(kR0 * (1 + e0)) == Approx(peak).epsilon(1e-10));
  CHECK(-law.force(kR0 * (1 + 0.5 * e0)) == Approx(0.5 * peak).epsilon(1e-10));
  for (double f : {0.1, 0.5, 0.8}) {
    INFO("a fraction " << f << " of the way down");
    CHECK(-law.force(kR0 * (1 + e0 + f * (eu - e0))) == Approx((1 - f) * peak).epsilon(1e-9));
  }
  CHECK(law.force(kR0 * (1 + eu)) == Approx(0).margin(1e-12 * peak));
  CHECK(law.force(kR0 * (1 + 1.5 * eu)) == 0.0);
  // What the envelope's work leaves unstored is what the law says it dissipated, at every point.
  for (double kappa : {e0, 3 * e0, 0.5 * (e0 + eu), eu}) {
    double work = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      const double a = kR0 * kappa * i / n, b = kR0 * kappa * (i + 1) / n;
      work += -0.5 * (law.force(kR0 + a) + law.force(kR0 + b)) * (b - a);
    }
    INFO("kappa = " << kappa);
    CHECK(work == Approx(law.energy(kR0 * (1 + kappa), kappa) + law.dissipated(kappa)).epsilon(1e-6));
  }
}

TEST_CASE("cohesive: one bond pulled apart dissipates its share of G_F, r0^2 G_F / 2, within 1%", "[cohesive][energy]") {
  // docs/model.md 3.7: a straight crack along a lattice direction cuts 2 bonds per r0 of its
  // length, through the thickness t = r0; each bond's share of G_F is G_F r0 t / 2.
  const double share = kGF * kR0 * kR0 / 2.0;
  auto sim = pulled_bond(1.0);
  while (sim->broken_bonds() == 0) sim->step(false);
  for (int k = 0; k < 10; ++k) sim->step(false);
  sim->step(true);
  const EnergyReading& e = sim->energy();
  // The pull's work, the trapezoid rule over the force the loop computed at every step, against
  // the bond's share: the bond took all of it, and gave none back when it broke at zero force.
  INFO(std::setprecision(9) << "work " << e.external_work << " erg, dissipated " << e.dissipated << " erg, share " << share << " erg");
  CHECK(e.external_work == Approx(share).epsilon(0.01));
  CHECK(e.dissipated == Approx(share).epsilon(0.01));
  CHECK(e.released == Approx(0).margin(1e-6 * share));
  CHECK(std::abs(e.balance_error()) < 1e-3);
}

TEST_CASE("cohesive: unloading follows the secant to the origin, reloading retraces it, compression is undamaged",
          "[cohesive]") {
  for (Precision precision : {Precision::Double, Precision::Single}) {
    INFO((precision == Precision::Double ? "double" : "single"));
    const double tol = precision == Precision::Double ? 1e-9 : 2e-5;
    const CohesiveLaw law = mortar_law();
    const double e0 = law.peak_strain, eu = law.ultimate_strain;
    auto sim = pulled_bond(0.0, precision);
    // Loaded into the softening branch, to kappa.
    const double kappa = e0 + 0.4 * (eu - e0);
    double dissipated = 0;
    for (int i = 1; i <= 40; ++i) dissipated += evaluate_at(*sim, kR0 * (1 + kappa * i / 40)).dissipated;
    CHECK(dissipated == Approx(law.dissipated(kappa)).epsilon(tol));
    const Evaluation at_kappa = evaluate_at(*sim, kR0 * (1 + kappa));
    CHECK(at_kappa.history == Approx(kappa).epsilon(tol));
    CHECK(at_kappa.dissipated == 0.0);
    CHECK(at_kappa.force == Approx(law.force(kR0 * (1 + kappa))).epsilon(tol));
    // Half way back: half the force (the secant), no dissipation, the history kept.
    const Evaluation half = evaluate_at(*sim, kR0 * (1 + 0.5 * kappa));
    CHECK(half.force == Approx(0.5 * at_kappa.force).epsilon(tol));
    CHECK(half.dissipated == 0.0);
    CHECK(half.history == at_kappa.history);
    // Compressed: the full stiffness S0.
    const Evaluation pushed = evaluate_at(*sim, kR0 * (1 - 0.5 * e0));
    CHECK(pushed.force == Approx(0.5 * law.S0 * e0 * kR0).epsilon(tol));
    // Reloaded to kappa: the same force as before; past it the envelope again, dissipating.
    CHECK(evaluate_at(*sim, kR0 * (1 + kappa)).force == Approx(at_kappa.force).epsilon(tol));
    const double further = kappa + 0.1 * (eu - e0);
    const Evaluation beyond = evaluate_at(*sim, kR0 * (1 + further));
    CHECK(beyond.force == Approx(law.force(kR0 * (1 + further))).epsilon(tol));
    CHECK(beyond.dissipated == Approx(law.dissipated(further) - law.dissipated(kappa)).epsilon(1e3 * tol));
  }
}

TEST_CASE("cohesive: the bond loop's force is the law's in both precisions, at every history", "[cohesive][precision]") {
  const CohesiveLaw law = mortar_law();
  const double e0 = law.peak_strain, eu = law.ultimate_strain;
  for (Precision precision : {Precision::Double, Precision::Single}) {
    INFO((precision == Precision::Double ? "double" : "single"));
    auto sim = pulled_bond(0.0, precision);
    // Monotonic loading: each evaluation is on the envelope.
    for (double strain : {-0.5 * e0, 1e-6 * e0, 0.5 * e0, e0, 2 * e0, 0.5 * (e0 + eu), 0.99 * eu}) {
      INFO("strain " << strain);
      const double r = kR0 * (1 + strain);
      const double expected = law.force(r);  // on the partner, F > 0 pushing it away
      const double got = evaluate_at(*sim, r).force;
      // Each good to its precision's rounding of the strain: double's 1 - r0/r keeps the strain
      // to a few 1e-16 (law.force's r - r0 as well); float keeps 1e-7 of the force, or of the
      // secant factor as it falls to zero.
      if (precision == Precision::Double) CHECK(got == Approx(expected).epsilon(1e-9).margin(1e-15 * law.S0 * kR0));
      else CHECK(got == Approx(expected).epsilon(2e-5).margin(1e-6 * kSigma * kR0 * kR0));
    }
  }
}

TEST_CASE("cohesive: a history exists only for the cohesive law, and is checkpointed", "[cohesive][checkpoint]") {
  auto linear = bonds_only(grid_body(linear_material(kE, kSigma / kE, kDensity, kR0), kR0, 4, 3), 1e-8);
  Archive a;
  linear->save(a);
  for (const auto& [name, array] : a.arrays()) CHECK(name.find("history") == std::string::npos);
  auto cohesive = bonds_only(grid_body(mortar(), kR0, 4, 3), 1e-8);
  Archive b;
  cohesive->save(b);
  int histories = 0;
  for (const auto& [name, array] : b.arrays()) histories += name.find("history") != std::string::npos ? 1 : 0;
  CHECK(histories == kDirections);
}

TEST_CASE("cohesive: the scene keys are checked, fracture_energy_J_m2 against the lattice", "[cohesive][scene]") {
  const std::string base = R"(
name = "c"
[lattice]
spacing_cm = 0.1
[[material]]
name = "mortar"
law = "cohesive"
youngs_modulus_GPa = 25.0
tensile_strength_MPa = 3.0
FRACTURE
density_g_cm3 = 2.3
[[region]]
material = "mortar"
x_cm = [0.0, 1.0]
rows = [0, 4]
[time]
end_ms = 0.1
)";
  auto with = [&](const std::string& line) {
    std::string t = base;
    t.replace(t.find("FRACTURE"), 8, line);
    return t;
  };
  auto error_of = [](const std::string& text) -> std::string {
    try {
      parse_scene(text, "c.toml");
    } catch (const SceneError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  const Scene ok = parse_scene(with("fracture_energy_J_m2 = 60.0"), "c.toml");
  REQUIRE(std::holds_alternative<CohesiveSpec>(ok.materials[0].law));
  CHECK(std::get<CohesiveSpec>(ok.materials[0].law).fracture_energy_J_m2 == 60.0);
  CHECK(material_from_spec(ok.materials[0], 0.1).law.kind() == std::string("cohesive"));
  CHECK(error_of(with("")).find("material[0].fracture_energy_J_m2: (missing)") != std::string::npos);
  // The ultimate strain G_F / (sigma_TS r0) must exceed the peak strain sigma_TS/E: G_F above
  // sigma_TS^2 r0 / E = 0.36 J/m^2 here, and stay below 1: G_F below sigma_TS r0 = 3000 J/m^2.
  const std::string low = error_of(with("fracture_energy_J_m2 = 0.3"));
  INFO(low);
  CHECK(low.find("c.toml:10: material[0].fracture_energy_J_m2: 0.3: (0.36, 3000) at lattice.spacing_cm = 0.1") == 0);
  CHECK(error_of(with("fracture_energy_J_m2 = 3500")).find("(0.36, 3000)") != std::string::npos);
  CHECK(error_of(with("fracture_energy_J_m2 = 60.0\np = 3")).find("material[0].p: 3: unknown key") != std::string::npos);
  CHECK(error_of(with("fracture_energy_J_m2 = 60.0\nlaw_x = 1")).find("unknown key") != std::string::npos);
}
