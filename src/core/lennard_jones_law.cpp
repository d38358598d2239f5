#include "core/lennard_jones_law.hpp"

#include <sstream>

#include "core/units.hpp"

namespace hlpm {

namespace {

// r^e by repeated squaring when e is a small integer (the paper's exponents all are): several
// times faster than std::pow, which the energy bookkeeping calls for every bond at a sample.
double power(double r, double e) {
  if (e != std::floor(e) || std::abs(e) > 64) return std::pow(r, e);
  long n = static_cast<long>(std::abs(e));
  double base = e < 0 ? 1.0 / r : r, result = 1.0;
  while (n) {
    if (n & 1) result *= base;
    base *= base;
    n >>= 1;
  }
  return result;
}

}  // namespace

double LennardJonesLaw::force(double r) const { return -G * power(r, -p) + H * power(r, -q); }

double LennardJonesLaw::stiffness(double r) const {
  return p * G * power(r, -(p + 1)) - q * H * power(r, -(q + 1));
}

double LennardJonesLaw::potential(double r) const {
  // docs/model.md 3.1: the integral of -F; the paper's Eq. 8 prints the wrong sign on the H term.
  const double g_term = (p == 1.0) ? G * std::log(r) : G * power(r, 1 - p) / (1 - p);
  return g_term - H * power(r, 1 - q) / (1 - q);
}

double LennardJonesLaw::necking_length() const { return r0 * std::pow(q / p, 1.0 / (q - p)); }

double LennardJonesLaw::youngs_modulus() const { return std::abs(stiffness(r0)) / r0; }

double LennardJonesLaw::tensile_strength() const { return std::abs(force(necking_length())) / (r0 * r0); }

double LennardJonesLaw::tensile_strength_paper_MPa() const {
  const double rd = necking_length();
  return std::abs(force(rd)) / (rd * rd) / (10.0 * units::dyn_per_cm2_per_MPa);
}

std::string LennardJonesLaw::describe() const {
  std::ostringstream s;
  s << "lennard_jones(p=" << p << ", q=" << q << ")";
  return s.str();
}

LennardJonesLaw lennard_jones_from_G(double p, double q, double r0, double G) {
  LennardJonesLaw lj;
  lj.p = p;
  lj.q = q;
  lj.r0 = r0;
  lj.G = G;
  lj.H = G * std::pow(r0, q - p);
  return lj;
}

LennardJonesLaw lennard_jones_from_modulus(double p, double q, double r0, double E_dyn_cm2) {
  return lennard_jones_from_G(p, q, r0, E_dyn_cm2 * std::pow(r0, p + 2) / (q - p));
}

}  // namespace hlpm
