#include "core/wave_speeds.hpp"

#include <cmath>
#include <set>

namespace hlpm {

LatticeWaveSpeeds lattice_wave_speeds(double S0, double S_phi, double mass, double r0) {
  const double kappa = std::sqrt(3.0) / 2.0 * S0;
  const double mu = std::sqrt(3.0) / 4.0 * S0 + 1.5 * std::sqrt(3.0) * S_phi / r0;
  const double rho = mass / (std::sqrt(3.0) / 2.0 * r0 * r0);
  LatticeWaveSpeeds c;
  c.longitudinal = std::sqrt((kappa + mu) / rho);
  c.shear = std::sqrt(mu / rho);
  c.rayleigh = c.shear * rayleigh_speed_ratio(c.shear / c.longitudinal);
  return c;
}

double rayleigh_speed_ratio(double shear_over_longitudinal) {
  const double g = shear_over_longitudinal * shear_over_longitudinal;
  const auto cubic = [g](double x) { return ((x - 8.0) * x + (24.0 - 16.0 * g)) * x - 16.0 * (1.0 - g); };
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 200 && hi - lo > 1e-16; ++k) {
    const double mid = 0.5 * (lo + hi);
    (cubic(mid) < 0 ? lo : hi) = mid;
  }
  return std::sqrt(0.5 * (lo + hi));
}

std::optional<LatticeWaveSpeeds> body_wave_speeds(const Body& body) {
  std::set<int> present;
  for (std::size_t k = 0; k < body.material.size(); ++k)
    if (body.present(k)) present.insert(body.material[k]);
  if (present.size() != 1) return std::nullopt;
  const Material& m = body.materials[static_cast<std::size_t>(*present.begin())];
  const double r0 = body.lattice.spacing;
  return lattice_wave_speeds(m.law.stiffness_at_rest(), m.angular_stiffness, particle_mass(m.density, r0), r0);
}

}  // namespace hlpm
