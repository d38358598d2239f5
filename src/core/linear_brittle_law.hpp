#pragma once
// The linear elastic-brittle axial bond (docs/model.md 3.2): its force, energy, limits and kernel.
#include <string>

#include "core/bond_kernel.hpp"

namespace hlpm {

template <class T>
struct LinearBrittleKernel {
  static constexpr bool has_history = false;
  T S0;
  // F = -S0 (r - r0), so F/r = -S0 (r - r0)/r.
  T force_over_r(const BondStretch<T>& b) const { return -S0 * b.e_over_r; }
};

// Linear elastic-brittle law (Eq. 15): F = -S0 (r - r0) for rc <= r <= rt; outside it the bond
// breaks, permanently.
struct LinearBrittleLaw {
  static constexpr const char* kind = "linear_brittle";
  static constexpr const char* bonds_effect = "linear_bonds";
  static constexpr bool has_history = false;
  static constexpr bool can_fail_in_compression = true;

  double r0 = 0;
  double S0 = 0;  // dyn/cm
  double rt = 0;  // tensile failure length, cm
  double rc = 0;  // compressive failure length, cm (0: none)

  double rest_length() const { return r0; }
  double force(double r) const { return -S0 * (r - r0); }
  double stiffness(double) const { return -S0; }
  double potential(double r) const { return 0.5 * S0 * (r - r0) * (r - r0); }
  double energy(double r) const { return potential(r); }
  auto energy_evaluator() const {
    return [this](double r, double) { return potential(r); };
  }
  double break_length() const { return rt; }
  double peak_length() const { return rt; }
  double compression_break_length() const { return rc; }
  double stiffness_at_rest() const { return S0; }
  double max_stiffness(double) const { return S0; }
  std::string describe() const { return kind; }

  template <class T, class Visit>
  void with_kernel(Visit&& visit) const {
    visit(LinearBrittleKernel<T>{static_cast<T>(S0)});
  }
};

// S0 = E r0; rt = r0 (1 + sigma_TS/E); rc = r0 (1 - sigma_C/E) when sigma_C > 0 (Eq. 23).
LinearBrittleLaw linear_brittle_from_modulus(double r0, double E_dyn_cm2, double sigma_TS_dyn_cm2,
                                             double sigma_C_dyn_cm2);

// The failure strain at which a bond of stiffness S0 (dyn/cm) and rest length r0 (cm) holds the
// energy W (erg) it must dissipate (core/calibration.hpp's bond_fracture_energy): 1/2 S0 (eps r0)^2
// = W, so eps = sqrt(2 W / (S0 r0^2)); with W = G r0^2 / 2 and S0 = E r0, eps = sqrt(G / (E r0))
// (docs/model.md 3.2).
double linear_brittle_failure_strain(double S0, double r0, double W_erg);

}  // namespace hlpm
