#include "core/rigid_indenter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace hlpm {

namespace {

// The outline's vertices with repeats dropped (a flat whose corners are rounded to half its
// width is a segment).
std::vector<std::array<double, 2>> distinct(std::vector<std::array<double, 2>> v) {
  v.erase(std::unique(v.begin(), v.end()), v.end());
  while (v.size() > 1 && v.front() == v.back()) v.pop_back();
  return v;
}

}  // namespace

StrikerOutline StrikerOutline::cylinder(double r) { return {{{0.0, r}}, r}; }

StrikerOutline StrikerOutline::flat(double w, double c, double h) {
  const double a = 0.5 * w - c;
  return {distinct({{-a, c}, {a, c}, {a, h - c}, {-a, h - c}}), c};
}

StrikerOutline StrikerOutline::wedge(double alpha, double c, double h) {
  const double top = h - c;
  const double t = (top - c) * std::tan(alpha);
  return {distinct({{0.0, c}, {t, top}, {-t, top}}), c};
}

double StrikerOutline::polygon_distance(double x, double y, double& nx, double& ny) const {
  const std::size_t n = vertices.size();
  double best = std::numeric_limits<double>::infinity();
  double qx = 0, qy = 0;  // the nearest point of the polygon's boundary
  double ex_best = 0, ey_best = 0;
  bool inside = n >= 3;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = vertices[i];
    const auto& b = vertices[(i + 1) % n];
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    const double len2 = ex * ex + ey * ey;
    const double t = len2 > 0 ? std::clamp(((x - a[0]) * ex + (y - a[1]) * ey) / len2, 0.0, 1.0) : 0.0;
    const double cx = a[0] + t * ex, cy = a[1] + t * ey;
    const double d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
    if (d2 < best) {
      best = d2;
      qx = cx;
      qy = cy;
      ex_best = ex;
      ey_best = ey;
    }
    // Counter-clockwise: the inside lies to the left of every edge.
    inside = inside && ex * (y - a[1]) - ey * (x - a[0]) >= 0;
  }
  const double d = std::sqrt(best);
  if (inside) {
    // The nearest edge's outward normal (to its right).
    const double len = std::hypot(ex_best, ey_best);
    nx = ey_best / len;
    ny = -ex_best / len;
    return -d;
  }
  if (d > 0) {
    nx = (x - qx) / d;
    ny = (y - qy) / d;
  } else {
    nx = 0;
    ny = -1;
  }
  return d;
}

std::array<double, 4> StrikerOutline::polygon_box() const {
  std::array<double, 4> b{vertices[0][0], vertices[0][0], vertices[0][1], vertices[0][1]};
  for (const auto& v : vertices) {
    b[0] = std::min(b[0], v[0]);
    b[1] = std::max(b[1], v[0]);
    b[2] = std::min(b[2], v[1]);
    b[3] = std::max(b[3], v[1]);
  }
  return b;
}

namespace {

// The length of the outline: the polygon's perimeter and the dilation's circle, cm.
double outline_length(const StrikerOutline& o) {
  double length = 2.0 * std::numbers::pi * o.radius;
  const std::size_t n = o.vertices.size();
  if (n > 1)
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = o.vertices[i];
      const auto& b = o.vertices[(i + 1) % n];
      length += std::hypot(b[0] - a[0], b[1] - a[1]);  // a segment's two sides when n = 2
    }
  return length;
}

}  // namespace

RigidIndenter::RigidIndenter(IndenterDefinition def, const Body& body)
    : def_(std::move(def)),
      particle_radius_(0.5 * body.lattice.spacing),
      min_mass_(lightest_particle_mass(body)),
      // docs/model.md 4.1: particles in contact lie at least r0/2 apart along the outline (closer,
      // their bond is compressed past the guard's limit).
      most_contacts_(std::ceil(outline_length(def_.outline) / (0.5 * body.lattice.spacing)) + 1.0),
      box_(def_.outline.polygon_box()),
      x_(def_.tip[0]),
      y_(def_.tip[1]),
      vx_(def_.velocity[0]),
      vy_(def_.velocity[1]) {
  present_.assign(body.lattice.size(), 0);
  for (std::size_t k = 0; k < present_.size(); ++k) present_[k] = body.present(k) ? 1 : 0;
  reading_.tip = def_.tip;
  reading_.velocity = def_.velocity;
}

double RigidIndenter::overlap(const State& s, std::size_t k, double& nx, double& ny) const {
  const double d = def_.outline.polygon_distance(s.x[k] - x_, s.y[k] - y_, nx, ny);
  return def_.outline.radius + particle_radius_ - d;
}

template <class F>
void RigidIndenter::for_each_touching(const State& s, F&& f) const {
  // Only the particles in the outline's box grown by a particle's radius can touch it.
  const double reach = def_.outline.radius + particle_radius_;
  const double x0 = x_ + box_[0] - reach, x1 = x_ + box_[1] + reach;
  const double y0 = y_ + box_[2] - reach, y1 = y_ + box_[3] + reach;
  const std::size_t n = present_.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (!present_[k] || s.x[k] < x0 || s.x[k] > x1 || s.y[k] < y0 || s.y[k] > y1) continue;
    double nx = 0, ny = 0;
    const double o = overlap(s, k, nx, ny);
    if (o > 0) f(k, o, nx, ny);
  }
}

void RigidIndenter::add_forces(ForceContext& ctx) {
  State& s = ctx.state;
  // Summed in index order: the same bits for any thread count.
  double fx = 0, fy = 0;
  std::size_t touching = 0;
  for_each_touching(s, [&](std::size_t k, double o, double nx, double ny) {
    const double f = def_.stiffness * o;
    s.fx[k] += f * nx;
    s.fy[k] += f * ny;
    fx -= f * nx;
    fy -= f * ny;
    ++touching;
  });
  reading_.tip = {x_, y_};
  reading_.contact_force = {fx, fy};
  reading_.contacts = touching;
}

double RigidIndenter::contact_energy(const State& s) const {
  double e = 0;
  for_each_touching(s, [&](std::size_t, double o, double, double) { e += 0.5 * def_.stiffness * o * o; });
  return e;
}

double RigidIndenter::potential_energy(const State& s) const {
  return contact_energy(s) + def_.mass * def_.gravity * (y_ - def_.tip[1]);
}

double RigidIndenter::max_frequency_squared() const {
  // docs/model.md 4.1, Gershgorin's bound on the mass-weighted stiffness M^-1/2 K M^-1/2: a
  // particle touches the striker once, its row k/m + k/sqrt(m M); the striker's row, n k/M +
  // n k/sqrt(m M) over the n particles it can touch at once.
  const double a = def_.stiffness / min_mass_;
  const double q = std::sqrt(min_mass_ / def_.mass);
  return std::max(a * (1.0 + q), a * most_contacts_ * (q * q + q));
}

double RigidIndenter::own_kinetic_energy(const KickDrift& step, bool first_step) const {
  // 1/2 M v(k-1/2) . v(k+1/2) as for the particles (docs/model.md 5); v(0) at the first step.
  if (first_step) return 0.5 * def_.mass * (vx_ * vx_ + vy_ * vy_);
  const double imx = def_.hold_x ? 0.0 : 1.0 / def_.mass;
  const double ux = step.kicked(vx_, reading_.contact_force[0], imx);
  const double uy = step.kicked(vy_, force_y(), 1.0 / def_.mass);
  return 0.5 * def_.mass * (vx_ * ux + vy_ * uy);
}

bool RigidIndenter::advance_own(const KickDrift& step, bool first_step) {
  const double imx = def_.hold_x ? 0.0 : 1.0 / def_.mass;
  const double before_x = vx_, before_y = vy_;
  const bool runaway =
      step(x_, y_, vx_, vy_, reading_.contact_force[0], force_y(), imx, 1.0 / def_.mass, x_, y_, vx_, vy_) != 0;
  reading_.velocity = first_step ? std::array<double, 2>{before_x, before_y}
                                 : std::array<double, 2>{0.5 * (before_x + vx_), 0.5 * (before_y + vy_)};
  return runaway;
}

double RigidIndenter::kinetic_energy() const {
  const auto& v = reading_.velocity;
  return 0.5 * def_.mass * (v[0] * v[0] + v[1] * v[1]);
}

void RigidIndenter::transfer(Transfer& t) {
  t("x", x_);
  t("y", y_);
  t("vx", vx_);
  t("vy", vy_);
  t("reading_tip", reading_.tip);
  t("reading_velocity", reading_.velocity);
  t("reading_force", reading_.contact_force);
  t("reading_contacts", reading_.contacts);
}

}  // namespace hlpm
