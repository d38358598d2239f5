#pragma once
// The solver works in CGS (cm, g, s, dyn, erg); these convert at the edges.
namespace hlpm::units {
inline constexpr double dyn_per_cm2_per_GPa = 1e10;
inline constexpr double dyn_per_cm2_per_MPa = 1e7;
inline constexpr double dyn_per_N = 1e5;
inline constexpr double erg_per_J = 1e7;
inline constexpr double erg_per_cm2_per_J_per_m2 = 1e3;  // 1 J/m^2 = 1e7 erg / 1e4 cm^2
inline constexpr double s_per_ms = 1e-3;
inline constexpr double cm_per_m = 100.0;
}  // namespace hlpm::units
