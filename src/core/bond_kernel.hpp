#pragma once
// What the bond loop (core/axial_bonds.cpp) hands a law's kernel for one bond, in the loop's
// precision T (double, or float: docs/model.md 2.1), and what a kernel gives back. Each law has
// one kernel template, Kernel<T>, with
//   static constexpr bool has_history;          // a per-bond state the law carries (cohesive)
//   T force_over_r(const BondStretch<T>&) const;  // F/r, F > 0 pushing apart: the force on the
//                                                 // partner is F/r times (dx, dy)
// and, when has_history, instead
//   T advance_history(const BondStretch<T>&, T history, T was_intact) const;  // the bond's new state
//   T force_over_r(const BondStretch<T>&, T history) const;
// all branch-free, so that the loop vectorises. Whether a bond is still intact is not the
// kernel's to say: that is the failure test (core/bond_failure.hpp), composed with any kernel.
#include <type_traits>

namespace hlpm {

template <class T>
struct BondStretch {
  T r2;  // length squared, cm^2
  // 1/r, 1/cm. In single precision 0 for a slot whose bond is not intact: the repulsive powers
  // of a close unbonded pair would overflow float, and inf times 0 is not 0.
  T inv;
  // (r - r0)/r: in double 1 - r0/r; in single from the bond's displacement relative to its rest
  // vector, which keeps the digits of small strains (docs/model.md 2.1).
  T e_over_r;
};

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

template <class T>
inline constexpr bool is_single = std::is_same_v<T, float>;
}  // namespace detail

}  // namespace hlpm
