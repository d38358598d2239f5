#include "core/damping.hpp"

namespace hlpm {

void Damping::add_forces(ForceContext& ctx) {
  State& s = ctx.state;
  const std::size_t n = s.size();
  double power = 0;
  // Prescribed components (inverse mass 0) are held by their constraint, not damped.
  for (std::size_t k = 0; k < n; ++k) {
    const double free_x = s.inv_mass_x[k] > 0 ? 1.0 : 0.0;
    const double free_y = s.inv_mass_y[k] > 0 ? 1.0 : 0.0;
    const double gx = -c_ * s.mass[k] * s.vx[k] * free_x;
    const double gy = -c_ * s.mass[k] * s.vy[k] * free_y;
    s.fx[k] += gx;
    s.fy[k] += gy;
    power -= gx * s.vx[k] + gy * s.vy[k];
  }
  dissipated_ = power * ctx.dt;
}

}  // namespace hlpm
