#include "core/hole_field.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/bond_scatter.hpp"

namespace hlpm {

namespace {

constexpr double kPi = std::numbers::pi;

// The circles placed so far (and the obstacles) in a grid of square cells at least as wide as
// the largest distance at which two circles can conflict, so a candidate is checked against
// the 3 x 3 cells around it only.
class CircleGrid {
 public:
  CircleGrid(const HoleFieldRequest& r, double cell) : x0_(r.x_min), y0_(r.y_min), cell_(cell) {
    nx_ = std::max<std::size_t>(1, static_cast<std::size_t>((r.x_max - r.x_min) / cell) + 1);
    ny_ = std::max<std::size_t>(1, static_cast<std::size_t>((r.y_max - r.y_min) / cell) + 1);
    cells_.resize(nx_ * ny_);
  }
  void add(const Circle& c) {
    circles_.push_back(c);
    cells_[cell_of(c.x, c.y)].push_back(circles_.size() - 1);
  }
  bool clear(const Circle& c, double min_ligament) const {
    const auto [cx, cy] = column_row(c.x, c.y);
    for (std::size_t j = cy > 0 ? cy - 1 : 0; j <= std::min(ny_ - 1, cy + 1); ++j)
      for (std::size_t i = cx > 0 ? cx - 1 : 0; i <= std::min(nx_ - 1, cx + 1); ++i)
        for (std::size_t k : cells_[j * nx_ + i])
          if (ligament(c, circles_[k]) < min_ligament) return false;
    return true;
  }

 private:
  std::array<std::size_t, 2> column_row(double x, double y) const {
    const auto clamp = [](double v, std::size_t n) {
      return std::min(n - 1, static_cast<std::size_t>(std::max(0.0, v)));
    };
    return {clamp((x - x0_) / cell_, nx_), clamp((y - y0_) / cell_, ny_)};
  }
  std::size_t cell_of(double x, double y) const {
    const auto [i, j] = column_row(x, y);
    return j * nx_ + i;
  }
  double x0_, y0_, cell_;
  std::size_t nx_ = 1, ny_ = 1;
  std::vector<Circle> circles_;
  std::vector<std::vector<std::size_t>> cells_;
};

// The radii the request asks for, largest first: a random sequential addition of mixed sizes
// that places the small ones first leaves no room for the large ones.
std::vector<double> draw_radii(const HoleFieldRequest& r, std::uint64_t& counter) {
  std::vector<double> radii;
  const double box_area = (r.x_max - r.x_min) * (r.y_max - r.y_min);
  double area = 0;
  // A fraction needs at most this many circles of the smallest radius; a bound, not a guess.
  const double most = r.area_fraction > 0 ? std::ceil(r.area_fraction * box_area / (kPi * r.radius_min * r.radius_min)) : 0;
  while (r.area_fraction > 0 ? area < r.area_fraction * box_area && static_cast<double>(radii.size()) < most
                             : radii.size() < r.count) {
    const double u = hash_uniform(r.seed, counter++);
    const double radius = r.radius_min + (r.radius_max - r.radius_min) * u;
    radii.push_back(radius);
    area += kPi * radius * radius;
  }
  std::stable_sort(radii.begin(), radii.end(), std::greater<>());
  return radii;
}

}  // namespace

double ligament(const Circle& a, const Circle& b) {
  return std::hypot(a.x - b.x, a.y - b.y) - a.radius - b.radius;
}

HoleField place_hole_field(const HoleFieldRequest& r) {
  std::uint64_t counter = 0;
  HoleField field;
  const std::vector<double> radii = draw_radii(r, counter);
  field.wanted = radii.size();
  double reach = 2 * r.radius_max;
  for (const Circle& o : r.obstacles) reach = std::max(reach, r.radius_max + o.radius);
  CircleGrid grid(r, reach + r.min_ligament);
  for (const Circle& o : r.obstacles) grid.add(o);
  for (double radius : radii) {
    // The centres that keep the ligament to the box's edges.
    const double margin = radius + r.min_ligament;
    const double x0 = r.x_min + margin, x1 = r.x_max - margin;
    const double y0 = r.y_min + margin, y1 = r.y_max - margin;
    if (x1 < x0 || y1 < y0) return field;
    bool placed = false;
    for (std::size_t t = 0; t < kTriesPerCircle && !placed; ++t) {
      const Circle c{x0 + (x1 - x0) * hash_uniform(r.seed, counter), y0 + (y1 - y0) * hash_uniform(r.seed, counter + 1),
                     radius};
      counter += 2;
      if (!grid.clear(c, r.min_ligament)) continue;
      grid.add(c);
      field.circles.push_back(c);
      placed = true;
    }
    if (!placed) return field;
  }
  return field;
}

}  // namespace hlpm
