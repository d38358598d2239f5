#pragma once
// The cohesive (bilinear softening) axial bond (docs/model.md 3.7): linear to the peak force,
// then linear softening to zero at the ultimate strain, with damage that never heals. Its
// per-bond history is the largest strain the bond has reached (at least the peak strain).
#include <algorithm>
#include <string>

#include "core/bond_kernel.hpp"

namespace hlpm {

template <class T>
struct CohesiveKernel {
  static constexpr bool has_history = true;
  T S0;
  T peak;      // eps0, the strain of the peak force
  T ultimate;  // epsu
  T span;      // epsu - eps0, in T: the secant below is then exactly 1 at kappa = eps0

  // The largest strain reached: a bond that was intact at the start of the evaluation takes
  // its strain (r - r0)/r0 = (e/r) / (1 - e/r) into it, a slot without a bond keeps its own.
  T advance_history(const BondStretch<T>& b, T kappa, T was_intact) const {
    const T reached = b.e_over_r / (T(1) - b.e_over_r) * was_intact;
    return reached > kappa ? reached : kappa;
  }
  // F = -s S0 (r - r0) when stretched, -S0 (r - r0) when compressed, with the secant factor
  // s = 1 - D = eps0 (epsu - kappa) / (kappa (epsu - eps0)), 0 past epsu: written so, s keeps
  // its digits as it falls to 0 (1 - D would not, in float).
  T force_over_r(const BondStretch<T>& b, T kappa) const {
    const T secant = peak * (ultimate - kappa) / (kappa * span);
    const T s = secant > T(0) ? secant : T(0);
    const T stretched = static_cast<T>(b.e_over_r > T(0));
    return -S0 * (s * stretched + (T(1) - stretched)) * b.e_over_r;
  }
};

// Cohesive law: F = -S0 (r - r0) up to the peak strain eps0 = sigma_TS/E, then along the line
// from the peak force S0 eps0 r0 down to zero at the ultimate strain epsu; unloading and
// reloading follow the secant to the origin, and compression keeps the full stiffness. The
// bond breaks past r0 (1 + epsu), or below rc when the material has a compressive strength.
struct CohesiveLaw {
  static constexpr const char* kind = "cohesive";
  static constexpr const char* bonds_effect = "cohesive_bonds";
  static constexpr bool has_history = true;
  static constexpr bool can_fail_in_compression = true;

  double r0 = 0;
  double S0 = 0;                // dyn/cm
  double peak_strain = 0;       // eps0
  double ultimate_strain = 0;   // epsu > eps0
  double rc = 0;                // compressive failure length, cm (0: none)

  double rest_length() const { return r0; }
  double break_length() const { return r0 * (1.0 + ultimate_strain); }
  double peak_length() const { return r0 * (1.0 + peak_strain); }
  double compression_break_length() const { return rc; }
  double stiffness_at_rest() const { return S0; }
  // Unloading runs along the secant, at most S0; the softening branch's slope is negative.
  double max_stiffness(double) const { return S0; }
  std::string describe() const { return kind; }

  // The history of a bond never stretched past the peak, and of one stretched to r.
  double initial_history() const { return peak_strain; }
  double history_at(double r) const { return std::max(peak_strain, r / r0 - 1.0); }
  // The secant stiffness's fraction of S0 at history kappa (as the kernel has it), and the
  // damage D = 1 - secant.
  double secant(double kappa) const;
  double damage(double kappa) const { return 1.0 - secant(kappa); }
  double force(double r, double kappa) const;
  // Stored (recoverable) energy: 1/2 (1 - D) S0 (r - r0)^2 stretched, 1/2 S0 (r - r0)^2 compressed, erg.
  double energy(double r, double kappa) const;
  // Energy dissipated by a bond whose history is kappa: linear in kappa between the peak and
  // the ultimate strain, 1/2 S0 r0^2 eps0 epsu at full separation (docs/model.md 3.7), erg.
  double dissipated(double kappa) const;
  // A bond loaded monotonically to r (the law's envelope).
  double force(double r) const { return force(r, history_at(r)); }
  double energy(double r) const { return energy(r, history_at(r)); }
  auto energy_evaluator() const {
    return [this](double r, double kappa) { return energy(r, kappa); };
  }

  template <class T, class Visit>
  void with_kernel(Visit&& visit) const {
    const auto peak = static_cast<T>(peak_strain), ultimate = static_cast<T>(ultimate_strain);
    visit(CohesiveKernel<T>{static_cast<T>(S0), peak, ultimate, ultimate - peak});
  }
};

// S0 = E r0, eps0 = sigma_TS/E and the ultimate strain at which the bond has dissipated
// bond_energy_erg, 1/2 S0 eps0 r0 * epsu r0 = W (docs/model.md 3.7); rc as for the linear law.
CohesiveLaw cohesive_from_modulus(double r0, double E_dyn_cm2, double sigma_TS_dyn_cm2, double sigma_C_dyn_cm2,
                                  double bond_energy_erg);

}  // namespace hlpm
