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

// Particle mass (docs/model.md 1, choice): m = rho * (sqrt(3)/2) r0^2 * t with thickness t = r0.
double particle_mass(double density_g_cm3, double r0);

}  // namespace hlpm
