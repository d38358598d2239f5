// Circular regions and hole fields (docs/model.md 1.1): which particles a shape holds, and the
// random fields' draw, spacing and refusal.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "core/hole_field.hpp"
#include "scene/assemble.hpp"
#include "scene/scene_loader.hpp"
#include "support.hpp"

using namespace hlpm;
using namespace hlpm::test;

namespace {

// A 10 x 5 cm plate at r0 = 0.1 cm with whatever tables `extra` adds.
std::string plate(const std::string& extra) {
  return R"(name = "shapes"
[lattice]
spacing_cm = 0.1
[[material]]
name = "matrix"
law = "linear_brittle"
youngs_modulus_GPa = 3.0
tensile_strength_MPa = 60
density_g_cm3 = 1.2
[[material]]
name = "fibre"
law = "linear_brittle"
youngs_modulus_GPa = 70.0
tensile_strength_MPa = 1000
density_g_cm3 = 2.5
[[region]]
material = "matrix"
x_cm = [0, 10]
y_cm = [0, 5]
)" + extra + R"(
[time]
end_ms = 0.01
)";
}

}  // namespace

TEST_CASE("a circle holds the lattice points whose position lies in it", "[scene][shapes]") {
  // A disc centred on a lattice point holds it and the rings within its radius (the rule's
  // edge is closed): the 6 nearest neighbours at r0, the 6 at sqrt(3) r0, the 6 at 2 r0. The
  // disc lies inside the plate, whose lower-left corner anchors the lattice.
  BodyDefinition def;
  def.spacing = 1.0;
  def.materials = {linear_material(1e10, 0.1, 1.0, 1.0), linear_material(2e10, 0.1, 1.0, 1.0)};
  const double pitch = std::sqrt(3.0) / 2.0;
  auto count_with = [&](double radius) {
    BodyDefinition d = def;
    d.regions = {{0.0, 8.0, 0.0, 8 * pitch, 0, false}, Region::circle(4.0, 4 * pitch, radius, 1, false)};
    const Body b = build_body(d);
    return std::count(b.material.begin(), b.material.end(), std::int16_t{1});
  };
  CHECK(count_with(0.99) == 1);
  CHECK(count_with(1.0) == 7);
  CHECK(count_with(1.7) == 7);
  CHECK(count_with(std::sqrt(3.0)) == 13);
  CHECK(count_with(2.0) == 19);
  CHECK(count_with(2.6) == 19);
}

TEST_CASE("circular holes and inclusions hold what a direct point-in-shape count gives", "[scene][shapes]") {
  const Scene s = parse_scene(plate(R"(
[[region]]
hole = true
center_cm = [2.0, 2.5]
radius_cm = 0.73
[[region]]
material = "fibre"
center_cm = [6.05, 1.9]
radius_cm = 1.1
[[region]]
hole = true
x_cm = [5.5, 6.5]
y_cm = [1.5, 2.2]
[[hole_field]]
count = 6
radius_range_cm = [0.3, 0.5]
min_ligament_cm = 0.2
x_cm = [0, 10]
y_cm = [3.2, 5]
seed = 3
)"),
                              "shapes.toml");
  const Body body = build_body(body_definition(s));
  // The count made directly: each lattice point takes the last shape (in the scene's order,
  // the fields after the regions) whose closed outline contains its position.
  struct Shape {
    bool circle;
    double a, b, c, d;  // circle: centre x, y, radius; rectangle: x0, x1, y0, y1
    int material;       // -1: a hole
  };
  std::vector<Shape> shapes = {{false, 0, 10, 0, 5, 0},
                               {true, 2.0, 2.5, 0.73, 0, -1},
                               {true, 6.05, 1.9, 1.1, 0, 1},
                               {false, 5.5, 6.5, 1.5, 2.2, -1}};
  REQUIRE(s.hole_fields.size() == 1);
  REQUIRE(s.hole_fields[0].placed.size() == 6);
  for (const Circle& c : s.hole_fields[0].placed) shapes.push_back({true, c.x, c.y, c.radius, 0, -1});
  const TriangularLattice& lat = body.lattice;
  const double tol = 1e-6 * lat.spacing;
  std::map<int, long> direct, built;
  for (int j = 0; j < lat.ny; ++j)
    for (int i = 0; i < lat.nx; ++i) {
      const double x = lat.x(i, j), y = lat.y(j);
      int m = -1;
      for (const Shape& sh : shapes) {
        const bool in = sh.circle ? std::hypot(x - sh.a, y - sh.b) <= sh.c + tol
                                  : x >= sh.a - tol && x <= sh.b + tol && y >= sh.c - tol && y <= sh.d + tol;
        if (in) m = sh.material;
      }
      ++direct[m];
      ++built[body.material[lat.index(i, j)]];
    }
  CHECK(built == direct);
  CHECK(direct[1] > 300);  // the inclusion, less the rectangle cut from it
  CHECK(body.particle_count == static_cast<std::size_t>(direct[0] + direct[1]));
}

TEST_CASE("a hole field is a function of its seed, never overlaps and keeps its ligaments", "[scene][shapes]") {
  HoleFieldRequest r;
  r.x_min = 0;
  r.x_max = 10;
  r.y_min = 0;
  r.y_max = 6;
  r.count = 40;
  r.radius_min = 0.2;
  r.radius_max = 0.45;
  r.min_ligament = 0.15;
  r.seed = 11;
  const HoleField a = place_hole_field(r), b = place_hole_field(r);
  REQUIRE(a.complete());
  REQUIRE(a.circles.size() == 40);
  REQUIRE(b.circles.size() == 40);
  for (std::size_t i = 0; i < a.circles.size(); ++i) {
    CHECK(a.circles[i].x == b.circles[i].x);
    CHECK(a.circles[i].y == b.circles[i].y);
    CHECK(a.circles[i].radius == b.circles[i].radius);
  }
  r.seed = 12;
  const HoleField c = place_hole_field(r);
  REQUIRE(c.complete());
  std::size_t same = 0;
  for (std::size_t i = 0; i < c.circles.size(); ++i) same += c.circles[i].x == a.circles[i].x;
  CHECK(same == 0);
  for (const HoleField* f : {&a, &c}) {
    double smallest = 1e9, largest = 0, edge = 1e9;
    for (std::size_t i = 0; i < f->circles.size(); ++i) {
      const Circle& p = f->circles[i];
      smallest = std::min(smallest, p.radius);
      largest = std::max(largest, p.radius);
      edge = std::min({edge, p.x - p.radius, 10 - p.x - p.radius, p.y - p.radius, 6 - p.y - p.radius});
      for (std::size_t k = 0; k < i; ++k) CHECK(ligament(p, f->circles[k]) >= 0.15);
      if (i > 0) CHECK(p.radius <= f->circles[i - 1].radius);  // placed largest first
    }
    CHECK(smallest >= 0.2);
    CHECK(largest <= 0.45);
    CHECK(edge >= 0.15);
    CHECK(largest - smallest > 0.15);  // the radii spread over the range
  }
}

TEST_CASE("an area fraction draws circles until their area reaches it", "[scene][shapes]") {
  HoleFieldRequest r;
  r.x_max = 8;
  r.y_max = 5;
  r.area_fraction = 0.12;
  r.radius_min = r.radius_max = 0.3;
  r.min_ligament = 0.1;
  const HoleField f = place_hole_field(r);
  REQUIRE(f.complete());
  // n pi r^2 >= 0.12 * 40 cm^2 with n the smallest such count: 17 circles of 0.283 cm^2.
  CHECK(f.circles.size() == 17);
}

TEST_CASE("a field keeps clear of the circles placed before it", "[scene][shapes]") {
  const Scene s = parse_scene(plate(R"(
[[region]]
hole = true
center_cm = [5.0, 2.5]
radius_cm = 1.5
[[hole_field]]
count = 25
radius_cm = 0.3
min_ligament_cm = 0.1
[[hole_field]]
material = "fibre"
count = 10
radius_cm = 0.2
min_ligament_cm = 0.1
seed = 2
)"),
                              "shapes.toml");
  REQUIRE(s.hole_fields.size() == 2);
  std::vector<Circle> all = {{5.0, 2.5, 1.5}};
  for (const HoleFieldSpec& f : s.hole_fields)
    for (const Circle& c : f.placed) {
      for (const Circle& o : all) CHECK(ligament(c, o) >= 0.1);
      all.push_back(c);
    }
  CHECK(all.size() == 36);
}

TEST_CASE("a field that cannot be placed is refused naming the file, the key and why", "[scene][shapes]") {
  const std::string text = plate(R"(
[[hole_field]]
count = 200
radius_cm = 0.4
min_ligament_cm = 0.2
)");
  const std::string msg = error_of(text);
  INFO(msg);
  CHECK(msg.rfind("bad.toml:22: hole_field[0].count: 200: placed ", 0) == 0);  // the line of count
  CHECK(msg.find(" of 200 circles in [0, 10] x [0, 5] cm") != std::string::npos);
  CHECK(msg.find("min_ligament_cm = 0.2") != std::string::npos);
  // The keys' own checks.
  CHECK(error_of(plate("[[hole_field]]\nradius_cm = 0.3\n")).find("hole_field[0].count: (missing): exactly one of count and area_fraction") !=
        std::string::npos);
  CHECK(error_of(plate("[[hole_field]]\ncount = 3\n")).find("hole_field[0].radius_cm: (missing)") != std::string::npos);
  CHECK(error_of(plate("[[hole_field]]\narea_fraction = 0.7\nradius_cm = 0.3\n")).find("hole_field[0].area_fraction: 0.7: allowed range (0, 0.6]") !=
        std::string::npos);
  CHECK(error_of(plate("[[region]]\nhole = true\ncenter_cm = [1, 1]\nradius_cm = 0.5\ny_cm = [0, 1]\n"))
            .find("region[1].y_cm: (with a circle's center_cm or radius_cm)") != std::string::npos);
}
