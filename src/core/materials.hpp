#pragma once
#include <optional>
#include <string>

#include "core/bond_law.hpp"
#include "core/bond_scatter.hpp"

namespace hlpm {

// A material as the solver needs it: its axial law, its density and Poisson's ratio.
struct Material {
  std::string name;
  BondLaw law;
  double density = 0;  // g/cm^3
  double poisson_ratio = 1.0 / 3.0;
  double angular_stiffness = 0;  // S_phi, dyn (docs/model.md 3.3); 0: no angular springs
  std::optional<BondScatter> scatter;  // of its own bonds' failure strains (docs/model.md 3.6)
};

// G from the nominal modulus: S0 = (q-p) G r0^-(p+1) = E r0, so G = E r0^(p+2)/(q-p); H = G r0^(q-p).
LennardJonesLaw lennard_jones_from_modulus(double p, double q, double r0, double E_dyn_cm2);
LennardJonesLaw lennard_jones_from_G(double p, double q, double r0, double G);

// S0 = E r0; rt = r0 (1 + sigma_TS/E); rc = r0 (1 - sigma_C/E) when sigma_C > 0 (Eq. 23).
LinearBrittleLaw linear_brittle_from_modulus(double r0, double E_dyn_cm2, double sigma_TS_dyn_cm2,
                                             double sigma_C_dyn_cm2);

// Particle mass (docs/model.md 1, choice): m = rho * (sqrt(3)/2) r0^2 * t with thickness t = r0.
double particle_mass(double density_g_cm3, double r0);

}  // namespace hlpm
