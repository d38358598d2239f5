#include "core/edge_traction.hpp"

#include <utility>

namespace hlpm {

EdgeTraction::EdgeTraction(std::string name, std::vector<std::uint32_t> particles, std::array<double, 2> force,
                           double t_on, double t_off)
    : name_(std::move(name)),
      particles_(std::move(particles)),
      force_(force),
      t_on_(t_on),
      t_off_(t_off),
      last_x_(particles_.size(), 0.0),
      last_y_(particles_.size(), 0.0) {}

void EdgeTraction::add_forces(ForceContext& ctx) {
  State& s = ctx.state;
  const double on = active(s.time) ? 1.0 : 0.0;
  double moved_x = 0, moved_y = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const std::uint32_t k = particles_[i];
    moved_x += s.x[k] - last_x_[i];
    moved_y += s.y[k] - last_y_[i];
    last_x_[i] = s.x[k];
    last_y_[i] = s.y[k];
    s.fx[k] += on * force_[0];
    s.fy[k] += on * force_[1];
  }
  work_ = evaluated_ ? 0.5 * (last_on_ + on) * (force_[0] * moved_x + force_[1] * moved_y) : 0.0;
  last_on_ = on;
  evaluated_ = true;
}

void EdgeTraction::transfer(Transfer& t) {
  t("last_x", last_x_);
  t("last_y", last_y_);
  t("last_on", last_on_);
  t("evaluated", evaluated_);
}

}  // namespace hlpm
