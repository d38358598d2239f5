#pragma once
// The axial bond laws (docs/model.md 3.1, 3.2), each one value that carries its force, energy,
// stiffness, break test and the kernel the bond loop inlines. A new law is one struct here, an
// alternative of BondLaw, its scene reader and its tests.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <variant>

namespace hlpm {

namespace detail {
// x^N by repeated squaring, unrolled at compile time: the paper's exponents are small integers.
template <int N, class T = double>
inline T ipow(T x) {
  if constexpr (N == 0) return T(1);
  else if constexpr (N == 1) return x;
  else {
    const T h = ipow<N / 2, T>(x);
    if constexpr (N % 2 == 0) return h * h;
    else return h * h * x;
  }
}
}  // namespace detail

// What the bond loop evaluates for one law: F/r from r^2 and 1/r (the force vector is F/r times
// (dx, dy)) and the intact test on r^2, both branch-free so that the loop vectorises.
template <int P, int Q>
struct LennardJonesFixedKernel {
  double G, H, break2;
  double force_over_r(double, double inv) const {
    return (-G * detail::ipow<P>(inv) + H * detail::ipow<Q>(inv)) * inv;
  }
  bool intact(double r2) const { return r2 <= break2; }
  // The same test with the bond's own (scattered) break length squared.
  bool intact_within(double r2, double bond_break2) const { return r2 <= bond_break2; }
};

struct LennardJonesAnyKernel {
  double G, H, p, q, break2;
  double force_over_r(double r2, double inv) const {
    const double log_r = 0.5 * std::log(r2);
    return (-G * std::exp(-p * log_r) + H * std::exp(-q * log_r)) * inv;
  }
  bool intact(double r2) const { return r2 <= break2; }
  bool intact_within(double r2, double bond_break2) const { return r2 <= bond_break2; }
};

struct LinearBrittleKernel {
  double S0, r0, break2, compress2;
  double force_over_r(double, double inv) const { return -S0 * (1.0 - r0 * inv); }
  bool intact(double r2) const { return (r2 <= break2) & (r2 >= compress2); }
  // Scatter moves the tensile limit only; the compressive one stays the material's.
  bool intact_within(double r2, double bond_break2) const { return (r2 <= bond_break2) & (r2 >= compress2); }
};

// The single-precision kernels (docs/model.md 2.1) take F/r from 1/r and e/r, e = r - r0, which
// the bond loop computes from the bond's displacement relative to its rest vector: a strain of
// 1e-4 keeps its digits there, where r - r0 from float lengths would keep about three.
template <int P, int Q>
struct LennardJonesFixedSingleKernel {
  float G, r0, break2;
  // With H = G r0^m, m = q - p: F = G/r^p (s^m - 1), s = r0/r, and s^m - 1 = (s - 1)(1 + s + ...
  // + s^(m-1)) with s - 1 = -e/r: no difference of two nearly equal terms.
  float force_over_r(float inv, float e_over_r) const {
    const float s = r0 * inv;
    float sum = 1.0f;
    for (int k = 1; k < Q - P; ++k) sum = sum * s + 1.0f;
    return -G * detail::ipow<P, float>(inv) * e_over_r * sum * inv;
  }
  bool intact(float r2) const { return r2 <= break2; }
  bool intact_within(float r2, float bond_break2) const { return r2 <= bond_break2; }
};

struct LennardJonesAnySingleKernel {
  float G, p, m, break2;
  // s^m - 1 = expm1(m log1p(s - 1)), for exponents that are not integers (scalar, not vectorised).
  float force_over_r(float inv, float e_over_r) const {
    return G * std::exp(p * std::log(inv)) * std::expm1(m * std::log1p(-e_over_r)) * inv;
  }
  bool intact(float r2) const { return r2 <= break2; }
  bool intact_within(float r2, float bond_break2) const { return r2 <= bond_break2; }
};

struct LinearBrittleSingleKernel {
  float S0, break2, compress2;
  float force_over_r(float, float e_over_r) const { return -S0 * e_over_r; }
  bool intact(float r2) const { return (r2 <= break2) & (r2 >= compress2); }
  bool intact_within(float r2, float bond_break2) const { return (r2 <= bond_break2) & (r2 >= compress2); }
};

// Lennard-Jones-type law (Eq. 1): F(r) = -G/r^p + H/r^q, F > 0 pushes apart; CGS throughout.
// It breaks, permanently, past the necking length rd where dF/dr = 0.
struct LennardJonesLaw {
  static constexpr const char* kind = "lennard_jones";
  static constexpr const char* bonds_effect = "lennard_jones_bonds";
  static constexpr bool elastic_brittle = false;

  double p = 0, q = 0;
  double r0 = 0;  // equilibrium length, cm
  double G = 0, H = 0;

  double rest_length() const { return r0; }
  double force(double r) const;
  double stiffness(double r) const;  // dF/dr
  double potential(double r) const;  // phi with F = -dphi/dr
  double energy(double r) const { return potential(r) - potential(r0); }  // phi(r) - phi(r0), erg
  // energy(r) with phi(r0) evaluated once, for loops over every bond.
  auto energy_evaluator() const {
    return [this, rest = potential(r0)](double r) { return potential(r) - rest; };
  }
  double necking_length() const;  // rd (Eq. 2 set to zero)
  double break_length() const { return necking_length(); }
  double compression_break_length() const { return 0.0; }
  double stiffness_at_rest() const { return std::abs(stiffness(r0)); }  // S0, dyn/cm
  double failure_strain() const { return necking_length() / r0 - 1.0; }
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

  // Calls visit(kernel): integer exponent pairs get a kernel compiled with integer powers, any
  // other pair the exp/log one.
  template <class Visit>
  void with_kernel(Visit&& visit) const {
    const double rd = necking_length();
    const double break2 = rd * rd;
    if (!(fixed<3, 5>(visit, break2) || fixed<5, 10>(visit, break2) || fixed<7, 14>(visit, break2) ||
          fixed<6, 12>(visit, break2) || fixed<4, 8>(visit, break2) || fixed<2, 4>(visit, break2) ||
          fixed<1, 2>(visit, break2) || fixed<3, 6>(visit, break2)))
      visit(LennardJonesAnyKernel{G, H, p, q, break2});
  }
  // The same for the single-precision loop (with H taken as G r0^(q-p), the law's own relation).
  template <class Visit>
  void with_single_kernel(Visit&& visit) const {
    const double rd = necking_length();
    const auto break2 = static_cast<float>(rd * rd);
    if (!(fixed_single<3, 5>(visit, break2) || fixed_single<5, 10>(visit, break2) ||
          fixed_single<7, 14>(visit, break2) || fixed_single<6, 12>(visit, break2) ||
          fixed_single<4, 8>(visit, break2) || fixed_single<2, 4>(visit, break2) ||
          fixed_single<1, 2>(visit, break2) || fixed_single<3, 6>(visit, break2)))
      visit(LennardJonesAnySingleKernel{static_cast<float>(G), static_cast<float>(p), static_cast<float>(q - p), break2});
  }

 private:
  template <int P, int Q, class Visit>
  bool fixed(Visit& visit, double break2) const {
    if (p != P || q != Q) return false;
    visit(LennardJonesFixedKernel<P, Q>{G, H, break2});
    return true;
  }
  template <int P, int Q, class Visit>
  bool fixed_single(Visit& visit, float break2) const {
    if (p != P || q != Q) return false;
    visit(LennardJonesFixedSingleKernel<P, Q>{static_cast<float>(G), static_cast<float>(r0), break2});
    return true;
  }
};

// Linear elastic-brittle law (Eq. 15): F = -S0 (r - r0) for rc <= r <= rt; outside it the bond
// breaks, permanently.
struct LinearBrittleLaw {
  static constexpr const char* kind = "linear_brittle";
  static constexpr const char* bonds_effect = "linear_bonds";
  static constexpr bool elastic_brittle = true;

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
    return [this](double r) { return potential(r); };
  }
  double break_length() const { return rt; }
  double compression_break_length() const { return rc; }
  double stiffness_at_rest() const { return S0; }
  double failure_strain() const { return rt / r0 - 1.0; }
  double max_stiffness(double) const { return S0; }
  std::string describe() const { return kind; }

  template <class Visit>
  void with_kernel(Visit&& visit) const {
    visit(LinearBrittleKernel{S0, r0, rt * rt, rc * rc});
  }
  template <class Visit>
  void with_single_kernel(Visit&& visit) const {
    visit(LinearBrittleSingleKernel{static_cast<float>(S0), static_cast<float>(rt * rt), static_cast<float>(rc * rc)});
  }
};

// One axial law, whichever it is.
class BondLaw {
 public:
  using Variant = std::variant<LennardJonesLaw, LinearBrittleLaw>;

  BondLaw() = default;
  template <class Law>
  BondLaw(Law law) : law_(std::move(law)) {}  // NOLINT: a law is a BondLaw

  template <class F>
  decltype(auto) visit(F&& f) const {
    return std::visit(std::forward<F>(f), law_);
  }
  template <class Law>
  const Law* get_if() const {
    return std::get_if<Law>(&law_);
  }
  template <class Law>
  const Law& get() const {
    return std::get<Law>(law_);
  }

  double rest_length() const { return visit([](const auto& l) { return l.rest_length(); }); }
  double break_length() const { return visit([](const auto& l) { return l.break_length(); }); }
  // Below it the bond breaks (0 if it never does in compression).
  double compression_break_length() const {
    return visit([](const auto& l) { return l.compression_break_length(); });
  }
  double force(double r) const { return visit([r](const auto& l) { return l.force(r); }); }
  double energy(double r) const { return visit([r](const auto& l) { return l.energy(r); }); }
  double stiffness_at_rest() const { return visit([](const auto& l) { return l.stiffness_at_rest(); }); }
  double failure_strain() const { return visit([](const auto& l) { return l.failure_strain(); }); }
  double max_stiffness(double r_min) const {
    return visit([r_min](const auto& l) { return l.max_stiffness(r_min); });
  }
  std::string describe() const { return visit([](const auto& l) { return l.describe(); }); }
  // The scene's name of the law and the name of its bond effect.
  const char* kind() const { return visit([](const auto& l) { return l.kind; }); }
  const char* bonds_effect() const { return visit([](const auto& l) { return l.bonds_effect; }); }
  // A linear elastic-brittle material: the beams' substrate; the rest are the layers of a retrofit.
  bool elastic_brittle() const { return visit([](const auto& l) { return l.elastic_brittle; }); }

 private:
  Variant law_;
};

}  // namespace hlpm
