#pragma once
// The Lennard-Jones-type axial bond (docs/model.md 3.1): its force, energy, limits and kernel.
#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "core/bond_kernel.hpp"

namespace hlpm {

// F/r of the law in the loop's precision. P, Q > 0: exponents known at compile time, integer
// powers by squaring; P = Q = 0: any exponents, through exp and log.
template <class T, int P = 0, int Q = 0>
struct LennardJonesKernel {
  static constexpr bool has_history = false;
  T G, H, r0, p, q, m;  // m = q - p

  T force_over_r(const BondStretch<T>& b) const {
    if constexpr (!detail::is_single<T>) {
      // F = -G/r^p + H/r^q: in double the difference of the two terms keeps its digits.
      if constexpr (P > 0) {
        return (-G * detail::ipow<P>(b.inv) + H * detail::ipow<Q>(b.inv)) * b.inv;
      } else {
        const T log_r = T(0.5) * std::log(b.r2);
        return (-G * std::exp(-p * log_r) + H * std::exp(-q * log_r)) * b.inv;
      }
    } else if constexpr (P > 0) {
      // docs/model.md 2.1: with H = G r0^m, F = G/r^p (s^m - 1), s = r0/r, and s^m - 1 =
      // (s - 1)(1 + s + ... + s^(m-1)) with s - 1 = -e/r: no difference of nearly equal terms.
      const T s = r0 * b.inv;
      T sum = T(1);
      for (int k = 1; k < Q - P; ++k) sum = sum * s + T(1);
      return -G * detail::ipow<P>(b.inv) * b.e_over_r * sum * b.inv;
    } else {
      // s^m - 1 = expm1(m log1p(s - 1)), for exponents that are not integers (not vectorised).
      return G * std::exp(p * std::log(b.inv)) * std::expm1(m * std::log1p(-b.e_over_r)) * b.inv;
    }
  }
};

template <int P, int Q>
struct Exponents {};
// The pairs the bond loop is compiled for with integer powers: the paper's three and their
// neighbours. Any other pair runs the exp/log kernel.
using CompiledExponents = std::tuple<Exponents<3, 5>, Exponents<5, 10>, Exponents<7, 14>, Exponents<6, 12>,
                                     Exponents<4, 8>, Exponents<2, 4>, Exponents<1, 2>, Exponents<3, 6>>;

// Lennard-Jones-type law (Eq. 1): F(r) = -G/r^p + H/r^q, F > 0 pushes apart; CGS throughout.
// It breaks, permanently, past the necking length rd where dF/dr = 0.
struct LennardJonesLaw {
  static constexpr const char* kind = "lennard_jones";
  static constexpr const char* bonds_effect = "lennard_jones_bonds";
  static constexpr bool has_history = false;
  static constexpr bool can_fail_in_compression = false;

  double p = 0, q = 0;
  double r0 = 0;  // equilibrium length, cm
  double G = 0, H = 0;

  double rest_length() const { return r0; }
  double force(double r) const;
  double stiffness(double r) const;  // dF/dr
  double potential(double r) const;  // phi with F = -dphi/dr
  double energy(double r) const { return potential(r) - potential(r0); }  // phi(r) - phi(r0), erg
  // energy(r) with phi(r0) evaluated once, for loops over every bond; the history is unused.
  auto energy_evaluator() const {
    return [this, rest = potential(r0)](double r, double) { return potential(r) - rest; };
  }
  double necking_length() const;  // rd (Eq. 2 set to zero)
  double break_length() const { return necking_length(); }
  double peak_length() const { return necking_length(); }  // where the tensile force peaks
  double compression_break_length() const { return 0.0; }
  double stiffness_at_rest() const { return std::abs(stiffness(r0)); }  // S0, dyn/cm
  // Largest |dF/dr| over [r_min, rd]: it falls monotonically from r_min to rd, where it is 0.
  double max_stiffness(double r_min) const {
    return std::max(std::abs(stiffness(r_min)), std::abs(stiffness(r0)));
  }
  double youngs_modulus() const;    // nominal E = S0 / r0 (Eq. 2), dyn/cm^2
  double tensile_strength() const;  // consistent sigma_TS = N |F(rd)|, N = 1/r0^2, dyn/cm^2
  // The convention of the paper's Table 2: |F(rd)|/rd^2 read with a factor-10 unit slip
  // (docs/model.md 3.1).
  double tensile_strength_paper_MPa() const;
  std::string describe() const;

  // Calls visit(kernel) with the kernel in precision T: a pair of CompiledExponents gets its
  // integer powers, any other pair the exp/log kernel.
  template <class T, class Visit>
  void with_kernel(Visit&& visit) const {
    [&]<int... Ps, int... Qs>(std::tuple<Exponents<Ps, Qs>...>) {
      if (!((p == Ps && q == Qs && (visit(kernel<T, Ps, Qs>()), true)) || ...)) visit(kernel<T, 0, 0>());
    }(CompiledExponents{});
  }

 private:
  template <class T, int P, int Q>
  LennardJonesKernel<T, P, Q> kernel() const {
    return {static_cast<T>(G), static_cast<T>(H), static_cast<T>(r0),
            static_cast<T>(p), static_cast<T>(q), static_cast<T>(q - p)};
  }
};

// G from the nominal modulus: S0 = (q-p) G r0^-(p+1) = E r0, so G = E r0^(p+2)/(q-p); H = G r0^(q-p).
LennardJonesLaw lennard_jones_from_modulus(double p, double q, double r0, double E_dyn_cm2);
LennardJonesLaw lennard_jones_from_G(double p, double q, double r0, double G);

}  // namespace hlpm
