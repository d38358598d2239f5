#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hlpm {

// A circle in the plane, cm.
struct Circle {
  double x = 0, y = 0, radius = 0;
};

// A field of non-overlapping circles drawn at random in a box (docs/model.md 1.1): a count, or
// an area fraction of the box, of radii uniform in [radius_min, radius_max], each circle at
// least min_ligament from every other (boundary to boundary), from the box's edges and from the
// obstacles (the circles of fields placed before it).
struct HoleFieldRequest {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // cm, the box
  std::size_t count = 0;                               // used when area_fraction is 0
  double area_fraction = 0;                            // of the box; > 0: draws until reached
  double radius_min = 0, radius_max = 0;               // cm
  double min_ligament = 0;                             // cm
  std::uint64_t seed = 1;
  std::vector<Circle> obstacles;
};

struct HoleField {
  std::vector<Circle> circles;  // in the order placed: largest radius first
  std::size_t wanted = 0;       // the circles the request drew radii for
  bool complete() const { return circles.size() == wanted; }
};

// Random sequential addition: every radius is drawn first (the count, or until their area
// reaches the fraction), the circles are placed largest first, each at the first of up to
// kTriesPerCircle uniform positions that keeps every ligament. The draws are a pure function
// of the seed and the request, so the field is the same on every machine and thread count.
// An incomplete field (a circle found no place) is returned as far as it got.
HoleField place_hole_field(const HoleFieldRequest& request);

inline constexpr std::size_t kTriesPerCircle = 20000;

// Boundary-to-boundary distance of two circles (negative: they overlap).
double ligament(const Circle& a, const Circle& b);

}  // namespace hlpm
