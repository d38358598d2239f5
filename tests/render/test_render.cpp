#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "render/colormap.hpp"
#include "render/frame_renderer.hpp"
#include "render/png_io.hpp"

namespace fs = std::filesystem;
using namespace hlpm::render;

namespace {

// A small triangular lattice (docs/model.md 1) with a fracture density per particle that cycles
// through [0, 1], and one absent grid point.
struct TinyLattice {
  int nx = 7, ny = 5;
  double r0 = 1.0;
  std::vector<double> x, y, f;
  std::vector<std::int16_t> material;
  std::size_t absent = 0;

  TinyLattice() {
    const double pitch = r0 * std::sqrt(3.0) / 2;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        x.push_back(r0 * (i + ((j & 1) ? 0.5 : 0.0)));
        y.push_back(pitch * j);
        f.push_back(static_cast<double>((i + 3 * j) % 9) / 8.0);
        material.push_back(0);
      }
    absent = static_cast<std::size_t>(2 * nx + 3);
    material[absent] = -1;
  }

  FrameInput input(double time = 1.25e-3) const {
    FrameInput in;
    in.count = x.size();
    in.x = x.data();
    in.y = y.data();
    in.fracture_density = f.data();
    in.material = material.data();
    in.particle_radius = r0 / 2;
    in.time = time;
    in.title = "tiny";
    return in;
  }
};

RenderSettings small_single() {
  RenderSettings s;
  s.width = 640;
  s.height = 480;
  s.layout = Layout::Single;
  s.view = ViewMode::Fit;
  return s;
}

// The image pixel that holds world point (x, y) in a panel (rows counted from the top).
std::array<int, 2> pixel_of(const Panel& p, double x, double y) {
  const int col = static_cast<int>(std::floor((x - p.world.x0) * p.scale));
  const int row = static_cast<int>(std::floor((y - p.world.y0) * p.scale));
  return {p.pixels.x + col, p.pixels.y + p.pixels.h - 1 - row};
}

Rgb at(const Image& img, std::array<int, 2> px) {
  const std::uint8_t* p = img.pixel(px[0], px[1]);
  return {p[0], p[1], p[2]};
}

std::vector<char> bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("hlpm_test_render_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

double luminance(const Rgb& c) {
  auto lin = [](double v) {
    v /= 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * lin(c[0]) + 0.7152 * lin(c[1]) + 0.0722 * lin(c[2]);
}

}  // namespace

TEST_CASE("render: viridis runs smoothly from dark purple to yellow with rising luminance", "[render]") {
  const auto& t = viridis_table();
  // matplotlib's first and last entries, rounded to 8 bits.
  CHECK(t.front() == Rgb{68, 1, 84});
  CHECK(t.back() == Rgb{253, 231, 37});
  // 8-bit rounding leaves ties and dips below 0.1% between neighbours; over 8 entries the
  // rise is clear. Neighbours differ by at most a few levels per channel: a smooth map.
  for (std::size_t i = 1; i < t.size(); ++i) {
    INFO("entry " << i);
    CHECK(luminance(t[i]) > luminance(t[i - 1]) - 1e-3);
    if (i >= 8) CHECK(luminance(t[i]) > luminance(t[i - 8]));
    for (int c = 0; c < 3; ++c) CHECK(std::abs(t[i][c] - t[i - 1][c]) <= 3);
  }
  CHECK(viridis(0.0) == t[0]);
  CHECK(viridis(1.0) == t[255]);
  CHECK(viridis(-0.5) == t[0]);
  CHECK(viridis(2.0) == t[255]);
  CHECK(viridis(std::nan("")) == t[0]);
  CHECK(viridis_index(0.5) == 128);
}

TEST_CASE("render: each particle centre has its fracture density's colour and gaps show the background", "[render]") {
  unsetenv("DISPLAY");  // offscreen: no X server may be needed
  REQUIRE(std::getenv("DISPLAY") == nullptr);
  const TinyLattice lat;
  const RenderSettings settings = small_single();
  auto renderer = create_frame_renderer(settings);
  const fs::path dir = temp_dir("colours");
  renderer->write_frame(lat.input(), dir / "frame.png");
  const Image img = read_png(dir / "frame.png");
  REQUIRE(img.width == settings.width);
  REQUIRE(img.height == settings.height);

  const FrameGeometry& g = renderer->geometry();
  REQUIRE(g.panels.size() == 1);
  const Panel& p = g.panels[0];
  // Large enough discs that the centre pixel is fully covered.
  REQUIRE(p.scale * lat.r0 / 2 > 5);
  for (std::size_t k = 0; k < lat.x.size(); ++k) {
    INFO("particle " << k << " f = " << lat.f[k]);
    const Rgb c = at(img, pixel_of(p, lat.x[k], lat.y[k]));
    if (k == lat.absent)
      CHECK(c == g.background);
    else
      CHECK(c == viridis(lat.f[k]));
  }
  // The centroid of a lattice triangle is r0/sqrt(3) > r0/2 from its corners: background.
  const double pitch = lat.r0 * std::sqrt(3.0) / 2;
  int gaps = 0;
  for (int j = 0; j + 1 < lat.ny; j += 2)
    for (int i = 0; i + 1 < lat.nx; ++i) {
      const double cx = lat.r0 * (i + 0.5), cy = pitch * (j + 1.0 / 3.0);
      CHECK(at(img, pixel_of(p, cx, cy)) == g.background);
      ++gaps;
    }
  CHECK(gaps > 5);
  // Outside the body, inside the panel.
  CHECK(at(img, pixel_of(p, -1.5 * lat.r0, 0)) == g.background);
}

TEST_CASE("render: the colour bar shows the colour map across its range", "[render]") {
  const TinyLattice lat;
  auto renderer = create_frame_renderer(small_single());
  const Image& img = renderer->render(lat.input());
  const PixelRect bar = renderer->geometry().colour_bar;
  REQUIRE(bar.w > 32);
  REQUIRE(bar.h > 2);
  REQUIRE(bar.x + bar.w <= img.width);
  REQUIRE(bar.y + bar.h <= img.height);
  const int mid = bar.y + bar.h / 2;
  for (int i = 0; i < bar.w; ++i) {
    INFO("column " << i);
    CHECK(at(img, {bar.x + i, mid}) == viridis(static_cast<double>(i) / (bar.w - 1)));
  }
  CHECK(at(img, {bar.x, mid}) == viridis(0.0));
  CHECK(at(img, {bar.x + bar.w - 1, mid}) == viridis(1.0));
}

TEST_CASE("render: the simulated time is written in the frame and changes nothing else", "[render]") {
  const TinyLattice lat;
  auto renderer = create_frame_renderer(small_single());
  const Image a = renderer->render(lat.input(1.0e-3));
  const Image b = renderer->render(lat.input(2.5e-3));
  REQUIRE(a.rgb.size() == b.rgb.size());
  const int body_top = renderer->geometry().panels[0].pixels.y;
  int differing_rows_in_header = 0;
  for (int y = 0; y < a.height; ++y) {
    const bool same = std::equal(a.pixel(0, y), a.pixel(0, y) + 3 * a.width, b.pixel(0, y));
    if (y >= body_top) {
      INFO("row " << y);
      CHECK(same);
    } else if (!same) {
      ++differing_rows_in_header;
    }
  }
  CHECK(differing_rows_in_header > 3);
}

TEST_CASE("render: two renders of one state give byte-identical PNGs", "[render]") {
  unsetenv("DISPLAY");
  const TinyLattice lat;
  const fs::path dir = temp_dir("identical");
  // Separate contexts: nothing carried over from an earlier frame may change the bytes.
  create_frame_renderer(small_single())->write_frame(lat.input(), dir / "a.png");
  create_frame_renderer(small_single())->write_frame(lat.input(), dir / "b.png");
  const auto a = bytes(dir / "a.png"), b = bytes(dir / "b.png");
  REQUIRE(a.size() > 100);
  CHECK(a == b);
  // And a different state gives different bytes.
  TinyLattice other;
  other.f[0] = 1.0 - other.f[0];
  create_frame_renderer(small_single())->write_frame(other.input(), dir / "c.png");
  CHECK(bytes(dir / "c.png") != a);
}

TEST_CASE("render: a long strip gets a band and a close-up that follows the tip at fixed scales", "[render]") {
  // An 18:1 strip like the plate, 64 x 3.46 cm at r0 = 0.2 cm.
  const int nx = 321, ny = 21;
  const double r0 = 0.2, pitch = r0 * std::sqrt(3.0) / 2;
  std::vector<double> x, y, f;
  std::vector<std::int16_t> m;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      x.push_back(r0 * (i + ((j & 1) ? 0.5 : 0.0)));
      y.push_back(pitch * j);
      f.push_back(0.0);
      m.push_back(0);
    }
  FrameInput in;
  in.count = x.size();
  in.x = x.data();
  in.y = y.data();
  in.fracture_density = f.data();
  in.material = m.data();
  in.particle_radius = r0 / 2;
  RenderSettings s;
  s.width = 960;
  s.height = 540;
  auto renderer = create_frame_renderer(s);
  in.tip = std::array<double, 2>{20.0, 1.7};
  const Image first = renderer->render(in);
  const FrameGeometry g1 = renderer->geometry();
  REQUIRE(g1.panels.size() == 2);
  const Panel band = g1.panels[0], close1 = g1.panels[1];
  CHECK(band.world.x0 < 0);
  CHECK(band.world.x1 > x.back());
  CHECK(close1.scale > 3 * band.scale);
  CHECK(close1.world.x0 < 20.0);
  CHECK(close1.world.x1 > 20.0);

  in.tip = std::array<double, 2>{45.0, 1.7};
  renderer->render(in);
  const FrameGeometry g2 = renderer->geometry();
  CHECK(g2.panels[0].scale == band.scale);
  CHECK(g2.panels[0].world.x0 == band.world.x0);
  CHECK(g2.panels[1].scale == close1.scale);
  CHECK(g2.panels[1].world.x0 - close1.world.x0 == Approx(25.0));
  // At the strip's end the close-up stays inside the body's region.
  in.tip = std::array<double, 2>{64.0, 1.7};
  renderer->render(in);
  CHECK(renderer->geometry().panels[1].world.x1 <= band.world.x1 + 1e-9);
}

TEST_CASE("render: a fixed view window shows only its region", "[render]") {
  const TinyLattice lat;
  RenderSettings s = small_single();
  s.view = ViewMode::Window;
  s.window = WorldRect{1.0, 0.0, 3.0, 1.5};
  auto renderer = create_frame_renderer(s);
  const Image& img = renderer->render(lat.input());
  const Panel& p = renderer->geometry().panels[0];
  CHECK(p.world.x0 <= 1.0);
  CHECK(p.world.x1 >= 3.0);
  CHECK(p.world.width() < 4.0);
  // Particle 2 of row 0 (x = 2) is in view, coloured by its density.
  CHECK(at(img, pixel_of(p, lat.x[2], lat.y[2])) == viridis(lat.f[2]));
}

TEST_CASE("render: material outlines tint the rim and leave the centre's colour", "[render]") {
  TinyLattice lat;
  for (std::size_t k = 0; k < lat.material.size(); ++k)
    if (lat.material[k] >= 0 && lat.y[k] > 1.5) lat.material[k] = 1;
  RenderSettings s = small_single();
  s.outlines = RenderSettings::Outlines::On;
  auto renderer = create_frame_renderer(s);
  const Image& img = renderer->render(lat.input());
  const Panel& p = renderer->geometry().panels[0];
  const std::size_t k = 1;  // row 0, material 0
  CHECK(at(img, pixel_of(p, lat.x[k], lat.y[k])) == viridis(lat.f[k]));
  const double rim = lat.r0 / 2 - 1.0 / p.scale;  // a pixel inside the edge
  CHECK(at(img, pixel_of(p, lat.x[k], lat.y[k] - rim)) != viridis(lat.f[k]));
}

TEST_CASE("render: failures are errors, not black frames", "[render]") {
  RenderSettings tiny = small_single();
  tiny.width = 50;
  tiny.height = 40;
  const TinyLattice lat;
  CHECK_THROWS_AS(create_frame_renderer(tiny)->render(lat.input()), RenderError);
  RenderSettings window = small_single();
  window.view = ViewMode::Window;  // without a window
  CHECK_THROWS_AS(create_frame_renderer(window)->render(lat.input()), RenderError);
  auto renderer = create_frame_renderer(small_single());
  CHECK_THROWS_WITH(renderer->write_frame(lat.input(), "/nonexistent-dir/frame.png"),
                    Catch::Contains("/nonexistent-dir/frame.png"));
  CHECK_THROWS_AS(read_png("/nonexistent-dir/frame.png"), RenderError);
}

TEST_CASE("render: an image of at most 256 colours is written indexed and reads back as the same pixels", "[render]") {
  const fs::path dir = temp_dir("palette");
  // An odd width, so that packed rows end mid-byte; colours in stripes and a scatter, so that a
  // colour recurs far from where it first appeared.
  const int w = 203, h = 37;
  auto image_of = [&](int colours) {
    Image img;
    img.width = w;
    img.height = h;
    img.rgb.resize(static_cast<std::size_t>(w) * h * 3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int c = ((x / 3) * 7 + y * 13 + (x * y) % 5) % colours;
        std::uint8_t* p = img.pixel(x, y);
        p[0] = static_cast<std::uint8_t>(c);
        p[1] = static_cast<std::uint8_t>(255 - c / 2);
        p[2] = static_cast<std::uint8_t>(c * 37 % 256);
      }
    return img;
  };
  // Colour type (3: palette, 2: RGB) and bit depth from the IHDR chunk.
  auto header = [](const fs::path& p) {
    const auto b = bytes(p);
    REQUIRE(b.size() > 26);
    return std::array<int, 2>{static_cast<unsigned char>(b[25]), static_cast<unsigned char>(b[24])};
  };
  struct Case {
    int colours, type, depth;
  };
  for (const Case c : {Case{2, 3, 1}, Case{4, 3, 2}, Case{5, 3, 4}, Case{16, 3, 4}, Case{17, 3, 8}, Case{256, 3, 8},
                       Case{257, 2, 8}, Case{1000, 2, 8}}) {
    INFO(c.colours << " colours");
    const Image img = image_of(c.colours);
    const fs::path file = dir / (std::to_string(c.colours) + "_colours.png");
    write_png(file, img);
    CHECK(header(file) == std::array<int, 2>{c.type, c.depth});
    const Image back = read_png(file);
    CHECK(back.width == w);
    CHECK(back.height == h);
    CHECK(back.rgb == img.rgb);
  }
  // The same picture indexed and as RGB: one pixel of a 257th colour makes the difference.
  Image few = image_of(256), many = few;
  many.pixel(w - 1, h - 1)[1] = 1;  // green is never below 127 in image_of
  write_png(dir / "few.png", few);
  write_png(dir / "many.png", many);
  CHECK(header(dir / "few.png")[0] == 3);
  CHECK(header(dir / "many.png")[0] == 2);
  const Image a = read_png(dir / "few.png"), b = read_png(dir / "many.png");
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) differing += a.rgb[i] != b.rgb[i];
  CHECK(differing == 1);
  CHECK(fs::file_size(dir / "few.png") < fs::file_size(dir / "many.png"));
}

TEST_CASE("render: a rendered frame reads back as the pixels it was rendered with", "[render]") {
  unsetenv("DISPLAY");
  const TinyLattice lat;
  const fs::path dir = temp_dir("readback");
  auto renderer = create_frame_renderer(small_single());
  const Image& img = renderer->render(lat.input());
  write_png(dir / "frame.png", img);
  CHECK(read_png(dir / "frame.png").rgb == img.rgb);
}
