#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/calibration.hpp"
#include "core/stable_step.hpp"
#include "core/units.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"

namespace hlpm::cli {

namespace {

struct Row {
  std::string name;
  MaterialSpec spec;
  double r0;
};

// docs/model.md 3.1, Table 2 of the paper: r0 = 0.2 cm, rho = 2.0 g/cm^3 (docs/model.md 6.1's choice).
std::vector<Row> paper_materials() {
  std::vector<Row> rows;
  const struct {
    const char* name;
    double p, q, E;
  } table[] = {{"ductile", 3, 5, 15.457}, {"intermediate", 5, 10, 69.557}, {"brittle", 7, 14, 150.706}};
  for (const auto& t : table) {
    MaterialSpec m;
    m.name = t.name;
    LennardJonesSpec lj;
    lj.p = t.p;
    lj.q = t.q;
    lj.youngs_modulus_GPa = t.E;
    m.law = lj;
    m.density_g_cm3 = 2.0;
    rows.push_back({t.name, m, 0.2});
  }
  return rows;
}

// The row of a LJ material: its G, H, E, necking ratio and both strengths (docs/model.md 3.1).
void report(const Row& r, const LennardJonesSpec&, const LennardJonesLaw& lj, double dt, bool json,
            nlohmann::ordered_json& j) {
  j["p"] = lj.p;
  j["q"] = lj.q;
  j["r0_cm"] = r.r0;
  j["G"] = lj.G;
  j["H"] = lj.H;
  j["E_GPa"] = lj.youngs_modulus() / units::dyn_per_cm2_per_GPa;
  j["necking_ratio"] = lj.necking_length() / lj.r0;
  j["sigma_TS_MPa"] = lj.tensile_strength() / units::dyn_per_cm2_per_MPa;
  j["sigma_TS_paper_MPa"] = lj.tensile_strength_paper_MPa();
  j["dt_stable_s"] = dt;
  if (!json)
    std::printf("%-14s (%g,%g)%*s %-6g %-11.4e %-11.4e %-9.3f %-7.4f %-14.1f %-14.3f %-11.4e\n", r.name.c_str(), lj.p,
                lj.q, lj.p >= 10 || lj.q >= 10 ? 0 : 1, "", r.r0, lj.G, lj.H, lj.youngs_modulus() / units::dyn_per_cm2_per_GPa,
                lj.necking_length() / lj.r0, lj.tensile_strength() / units::dyn_per_cm2_per_MPa,
                lj.tensile_strength_paper_MPa(), dt);
}

// The row of a linear elastic-brittle material: S0, E, failure strain, strength, and the fracture
// energy its bonds dissipate along a straight crack (docs/model.md 3.2), given or implied.
void report(const Row& r, const LinearBrittleSpec& lb, const LinearBrittleLaw& law, double dt, bool json,
            nlohmann::ordered_json& j) {
  const double strain = law.rt / law.r0 - 1.0;
  const double sigma_MPa = lb.tensile_strength_MPa.value_or(lb.youngs_modulus_GPa * 1e3 * strain);
  const double G_J_m2 = lattice_fracture_energy(law.potential(law.rt), law.r0) / units::erg_per_cm2_per_J_per_m2;
  j["law"] = LinearBrittleLaw::kind;
  j["r0_cm"] = r.r0;
  j["S0_dyn_per_cm"] = law.S0;
  j["E_GPa"] = lb.youngs_modulus_GPa;
  j["failure_strain"] = strain;
  j["sigma_TS_MPa"] = sigma_MPa;
  j["fracture_energy_J_m2"] = G_J_m2;
  j["dt_stable_s"] = dt;
  if (!json)
    std::printf("%-14s linear  %-6g S0=%-11.4e E=%-7.3f eps_max=%-9.4g sigma_TS=%-8.1f G=%-9.4g dt=%-11.4e\n",
                r.name.c_str(), r.r0, law.S0, lb.youngs_modulus_GPa, strain, sigma_MPa, G_J_m2, dt);
}

// The row of a cohesive material: S0, E, the peak and ultimate strains, sigma_TS, G_F and the
// energy each bond dissipates (docs/model.md 3.7).
void report(const Row& r, const CohesiveSpec& c, const CohesiveLaw& law, double dt, bool json,
            nlohmann::ordered_json& j) {
  const double bond_J = law.dissipated(law.ultimate_strain) / units::erg_per_J;
  j["law"] = CohesiveLaw::kind;
  j["r0_cm"] = r.r0;
  j["S0_dyn_per_cm"] = law.S0;
  j["E_GPa"] = c.youngs_modulus_GPa;
  j["peak_strain"] = law.peak_strain;
  j["ultimate_strain"] = law.ultimate_strain;
  j["sigma_TS_MPa"] = c.tensile_strength_MPa;
  j["fracture_energy_J_m2"] = c.fracture_energy_J_m2;
  j["bond_fracture_energy_J"] = bond_J;
  j["dt_stable_s"] = dt;
  if (!json)
    std::printf("%-14s cohesive %-6g S0=%-11.4e E=%-7.3f eps_peak=%-9.4g eps_u=%-9.4g sigma_TS=%-8.1f G_F=%-8.4g "
                "W_bond=%-10.4e dt=%-11.4e\n",
                r.name.c_str(), r.r0, law.S0, c.youngs_modulus_GPa, law.peak_strain, law.ultimate_strain,
                c.tensile_strength_MPa, c.fracture_energy_J_m2, bond_J, dt);
}

}  // namespace

int calibrate_command(const CalibrateOptions& options) {
  if (!options.test.empty() || !options.material.empty() || !options.calibration.empty())
    return virtual_test_command(options);
  std::vector<Row> rows;
  if (options.scene.empty()) {
    rows = paper_materials();
  } else {
    try {
      const Scene s = load_scene(resolve_scene(options.scene));
      for (const auto& m : s.materials) rows.push_back({m.name, m, s.lattice.spacing_cm});
    } catch (const std::exception& e) {
      std::cerr << e.what() << "\n";
      return kExitBadInput;
    }
  }

  nlohmann::ordered_json out;
  out["materials"] = nlohmann::ordered_json::array();
  if (!options.json)
    std::printf("%-14s %-7s %-6s %-11s %-11s %-9s %-7s %-14s %-14s %-11s\n", "material", "(p,q)", "r0_cm", "G", "H",
                "E_GPa", "rd/r0", "sigma_TS_MPa", "paper_conv_MPa", "dt_stable_s");
  for (const Row& r : rows) {
    const Material m = material_from_spec(r.spec, r.r0);
    const double mass = particle_mass(m.density, r.r0);
    const double dt = lattice_time_step(m.law.stiffness_at_rest(), mass);
    nlohmann::ordered_json j;
    j["name"] = r.name;
    // One report per law (a law without one does not compile).
    visit_law(r.spec, m, [&](const auto& spec, const auto& law) { report(r, spec, law, dt, options.json, j); });
    out["materials"].push_back(j);
  }
  if (options.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf(
        "\nsigma_TS = |F(rd)|/r0^2 (consistent, docs/model.md 3.1); paper_conv = |F(rd)|/rd^2 with the paper's factor-10 unit\n"
        "slip, as printed in its Table 2. dt_stable = 2/sqrt(6 S0/m), the triangular lattice's limit at rest\n"
        "stiffness (Eq. 21's single-spring limit is sqrt(6) = 2.45 times larger and unsafe); a run's step also\n"
        "allows for compression (time.max_compression).\n");
  }
  return kExitOk;
}

}  // namespace hlpm::cli
