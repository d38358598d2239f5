#pragma once
#include <string>

namespace hlpm {

// Lennard-Jones-type axial law (SPEC 3.1, Eq. 1): F(r) = -G/r^p + H/r^q, F > 0 pushes apart.
// All values CGS: r in cm, F in dyn.
struct LennardJonesParams {
  double p = 0, q = 0;
  double r0 = 0;  // equilibrium length, cm
  double G = 0, H = 0;

  double force(double r) const;
  double stiffness(double r) const;  // dF/dr
  double potential(double r) const;  // phi with F = -dphi/dr
  double necking_length() const;     // rd, where dF/dr = 0 (Eq. 2 set to zero)
  double youngs_modulus() const;     // nominal E = S0 / r0 (Eq. 2), dyn/cm^2
  double tensile_strength() const;   // consistent sigma_TS = N |F(rd)|, N = 1/r0^2, dyn/cm^2
  // The convention of the paper's Table 2: |F(rd)|/rd^2 read with a factor-10 unit slip (SPEC 3.1).
  double tensile_strength_paper_MPa() const;
};

// G from the nominal modulus: S0 = (q-p) G r0^-(p+1) = E r0, so G = E r0^(p+2)/(q-p); H = G r0^(q-p).
LennardJonesParams lennard_jones_from_modulus(double p, double q, double r0, double E_dyn_cm2);
LennardJonesParams lennard_jones_from_G(double p, double q, double r0, double G);

// Linear elastic-brittle axial law (SPEC 3.2, Eq. 15): F = -S0 (r - r0) for rc <= r <= rt.
struct LinearBrittleParams {
  double r0 = 0;
  double S0 = 0;  // dyn/cm
  double rt = 0;  // tensile failure length, cm
  double rc = 0;  // compressive failure length, cm (0: none)

  double force(double r) const { return -S0 * (r - r0); }
  double potential(double r) const { return 0.5 * S0 * (r - r0) * (r - r0); }
};

// S0 = E r0; rt = r0 (1 + sigma_TS/E); rc = r0 (1 - sigma_C/E) when sigma_C > 0 (Eq. 23).
LinearBrittleParams linear_brittle_from_modulus(double r0, double E_dyn_cm2, double sigma_TS_dyn_cm2,
                                                double sigma_C_dyn_cm2);

// Particle mass (SPEC 1, choice): m = rho * (sqrt(3)/2) r0^2 * t with thickness t = r0.
double particle_mass(double density_g_cm3, double r0);

}  // namespace hlpm
