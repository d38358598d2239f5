#pragma once

namespace hlpm {

// Elastic constants of the infinite triangular lattice (spacing r0, thickness t = r0) with
// central springs S0 and angular springs S_phi (U = 1/2 S_phi r0 dphi^2 per adjacent bond pair).
// Every particle is a centre of inversion, so a uniform strain is an exact equilibrium and the
// constants follow from the energy of an affine strain:
//   2D bulk  kappa = sqrt(3)/2 S0   (a dilation changes no angle),
//   2D shear mu    = sqrt(3)/4 S0 + (3 sqrt(3)/2) S_phi / r0,
//   E t = 4 kappa mu / (kappa + mu),  nu = (kappa - mu) / (kappa + mu)   (plane stress).
struct LatticeElasticity {
  double youngs_modulus = 0;  // dyn/cm^2
  double poisson_ratio = 0;
};
LatticeElasticity lattice_elasticity(double S0, double S_phi, double r0);

// The modulus to calibrate the axial bonds with so that the lattice has modulus E and ratio nu
// ("lattice-exact", docs/model.md 3.3): S0 = E r0 / (sqrt(3) (1 - nu)). With that S0, Eq. 17's S_phi is
// already the exact angular stiffness, so only the bonds change; at nu = 1/3 the factor is
// sqrt(3)/2, which removes the 2/sqrt(3) excess of the paper's S0 = E r0.
double lattice_exact_bond_modulus(double youngs_modulus, double poisson_ratio);

// The energy one bond must dissipate, erg, for a straight crack along a lattice direction to
// dissipate the fracture energy G_F (erg/cm^2) over its area (docs/model.md 3.7): such a crack
// cuts 2 bonds per r0 of its length, and the out-of-plane thickness is t = r0 (docs/model.md
// 1), so W = G_F t r0 / 2 = G_F r0^2 / 2. Any law calibrated from a fracture energy takes it.
double bond_fracture_energy(double fracture_energy_erg_cm2, double r0);
// Its inverse: the fracture energy, erg/cm^2, of bonds that each dissipate W (erg) when they break.
double lattice_fracture_energy(double bond_energy_erg, double r0);

}  // namespace hlpm
