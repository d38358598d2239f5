#pragma once
#include <optional>

#include "core/body.hpp"

namespace hlpm {

// Long-wavelength elastic wave speeds of the triangular lattice (spacing r0, thickness r0),
// cm/s. A uniform strain is an exact equilibrium of the lattice (every particle is a centre
// of inversion), so long waves see the lattice's elastic constants (see calibration.hpp):
//   2D bulk kappa = sqrt(3)/2 S0, 2D shear mu = sqrt(3)/4 S0 + (3 sqrt(3)/2) S_phi / r0,
//   so lambda = kappa - mu (central springs alone: lambda = mu = sqrt(3)/4 S0, per unit
//   thickness), and mass per area rho = m / (sqrt(3)/2 r0^2). Then
//   c_L = sqrt((kappa + mu) / rho), c_S = sqrt(mu / rho); central springs: c_L = r0 sqrt(9 S0 / (8 m)),
//   c_S = c_L / sqrt(3).
// The thickness cancels: per unit thickness or per volume, the ratios are the same.
// The hexagonal lattice is isotropic for these constants, so the speeds hold in every direction.
// c_R solves the Rayleigh equation for c_S / c_L (rayleigh_speed_ratio). With central springs
// alone (lambda = mu) it is the classical c_R = c_S sqrt(2 - 2/sqrt(3)) = 0.9194 c_S.
struct LatticeWaveSpeeds {
  double longitudinal = 0;  // cm/s
  double shear = 0;         // cm/s
  double rayleigh = 0;      // cm/s
};

// S0 = |dF/dr|(r0), dyn/cm; S_phi, dyn (0: central springs only); m, g; r0, cm.
LatticeWaveSpeeds lattice_wave_speeds(double S0, double S_phi, double mass, double r0);

// c_R / c_S: the root in (0, 1) of the Rayleigh equation (2 - x)^2 = 4 sqrt(1 - x) sqrt(1 - g x),
// x = (c/c_S)^2, g = (c_S/c_L)^2, found by bisection of the equivalent cubic
// x^3 - 8 x^2 + (24 - 16 g) x - 16 (1 - g) = 0 (negative at 0, 1 at x = 1, one root between).
double rayleigh_speed_ratio(double shear_over_longitudinal);

// The speeds of a body of one material (S0, S_phi, density of that material); empty when the
// body holds several materials, whose waves have no single speed.
std::optional<LatticeWaveSpeeds> body_wave_speeds(const Body& body);

}  // namespace hlpm
