#include "core/prescribed_motion.hpp"

namespace hlpm {

PrescribedMotion::PrescribedMotion(std::string name, std::vector<std::uint32_t> particles, bool hold_x,
                                   bool hold_y, MotionProfile profile)
    : name_(std::move(name)), particles_(std::move(particles)), hold_x_(hold_x), hold_y_(hold_y), profile_(profile) {}

std::array<double, 2> PrescribedMotion::velocity(double t) const {
  return std::visit([t](const auto& p) { return p.velocity(t); }, profile_);
}

std::array<double, 2> PrescribedMotion::displacement(double t0, double t1) const {
  return std::visit([t0, t1](const auto& p) { return p.displacement(t0, t1); }, profile_);
}

void PrescribedMotion::apply(State& s) const {
  const auto v = velocity(s.time);
  for (std::uint32_t k : particles_) {
    if (hold_x_) {
      s.vx[k] = v[0];
      s.inv_mass_x[k] = 0.0;
    }
    if (hold_y_) {
      s.vy[k] = v[1];
      s.inv_mass_y[k] = 0.0;
    }
  }
}

void PrescribedMotion::set_step_velocity(State& s, double t, double dt) const {
  const auto d = displacement(t, t + dt);
  for (std::uint32_t k : particles_) {
    if (hold_x_) s.vx[k] = d[0] / dt;
    if (hold_y_) s.vy[k] = d[1] / dt;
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

double PrescribedMotion::power(const State& s, double t) const {
  const auto r = reaction(s);
  const auto v = velocity(t);
  return r[0] * (hold_x_ ? v[0] : 0.0) + r[1] * (hold_y_ ? v[1] : 0.0);
}

}  // namespace hlpm
