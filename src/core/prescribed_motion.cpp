#include "core/prescribed_motion.hpp"

namespace hlpm {

PrescribedMotion::PrescribedMotion(std::string name, std::vector<std::uint32_t> particles, bool hold_x,
                                   bool hold_y, double vx, double vy)
    : name_(std::move(name)), particles_(std::move(particles)), hold_x_(hold_x), hold_y_(hold_y), vx_(vx), vy_(vy) {}

void PrescribedMotion::apply(State& s) const {
  for (std::uint32_t k : particles_) {
    if (hold_x_) {
      s.vx[k] = vx_;
      s.inv_mass_x[k] = 0.0;
    }
    if (hold_y_) {
      s.vy[k] = vy_;
      s.inv_mass_y[k] = 0.0;
    }
  }
}

std::array<double, 2> PrescribedMotion::reaction(const State& s) const {
  double rx = 0, ry = 0;
  for (std::uint32_t k : particles_) {
    if (hold_x_) rx -= s.fx[k];
    if (hold_y_) ry -= s.fy[k];
  }
  return {rx, ry};
}

double PrescribedMotion::power(const State& s) const {
  const auto r = reaction(s);
  return r[0] * (hold_x_ ? vx_ : 0.0) + r[1] * (hold_y_ ? vy_ : 0.0);
}

}  // namespace hlpm
