#include "core/edge_traction.hpp"

#include <algorithm>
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
  double moved_x = 0, moved_y = 0, vx = 0, vy = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const std::uint32_t k = particles_[i];
    moved_x += s.x[k] - last_x_[i];
    moved_y += s.y[k] - last_y_[i];
    vx += s.vx[k];
    vy += s.vy[k];
    last_x_[i] = s.x[k];
    last_y_[i] = s.y[k];
    s.fx[k] += on * force_[0];
    s.fy[k] += on * force_[1];
  }
  const double along_now = force_[0] * moved_x + force_[1] * moved_y;
  if (evaluations_ == 0) first_drift_ = {ctx.dt * vx, ctx.dt * vy};
  if (evaluations_ == 1)
    ctx.external_work += last_on_ * 0.25 * (along_now + force_[0] * first_drift_[0] + force_[1] * first_drift_[1]) +
                         on * 0.5 * along_now;
  if (evaluations_ >= 2) ctx.external_work += 0.5 * (last_on_ + on) * along_now;
  last_on_ = on;
  evaluations_ = std::min(evaluations_ + 1, 2);
}

void EdgeTraction::transfer(Transfer& t) {
  t("last_x", last_x_);
  t("last_y", last_y_);
  t("last_on", last_on_);
  t("evaluations", evaluations_);
  t("first_drift", first_drift_);
}

}  // namespace hlpm
