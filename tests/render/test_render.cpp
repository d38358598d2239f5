#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "render/colormap.hpp"
#include "render/disc_raster.hpp"
#include "render/frame_renderer.hpp"
#include "render/palette.hpp"
#include "render/frame_png.hpp"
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

Rgb at(const IndexedImage& img, std::array<int, 2> px) { return colour_at(img, px[0], px[1]); }

// The colour a particle of fracture density f shows: its level of the colour map.
Rgb disc_colour(double f) { return level_colour(colour_level(f)); }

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
      CHECK(c == disc_colour(lat.f[k]));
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
  const IndexedImage& img = renderer->render(lat.input());
  const PixelRect bar = renderer->geometry().colour_bar;
  REQUIRE(bar.w > 32);
  REQUIRE(bar.h > 2);
  REQUIRE(bar.x + bar.w <= img.width);
  REQUIRE(bar.y + bar.h <= img.height);
  const int mid = bar.y + bar.h / 2;
  for (int i = 0; i < bar.w; ++i) {
    INFO("column " << i);
    CHECK(at(img, {bar.x + i, mid}) == disc_colour(static_cast<double>(i) / (bar.w - 1)));
  }
  CHECK(at(img, {bar.x, mid}) == viridis(0.0));
  CHECK(at(img, {bar.x + bar.w - 1, mid}) == viridis(1.0));
}

TEST_CASE("render: the simulated time is written in the frame and changes nothing else", "[render]") {
  const TinyLattice lat;
  auto renderer = create_frame_renderer(small_single());
  const IndexedImage a = renderer->render(lat.input(1.0e-3));
  const IndexedImage b = renderer->render(lat.input(2.5e-3));
  REQUIRE(a.index.size() == b.index.size());
  const int body_top = renderer->geometry().panels[0].pixels.y;
  int differing_rows_in_header = 0;
  for (int y = 0; y < a.height; ++y) {
    const bool same = std::equal(a.row(y), a.row(y) + a.width, b.row(y));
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
  renderer->render(in);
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
  const IndexedImage& img = renderer->render(lat.input());
  const Panel& p = renderer->geometry().panels[0];
  CHECK(p.world.x0 <= 1.0);
  CHECK(p.world.x1 >= 3.0);
  CHECK(p.world.width() < 4.0);
  // Particle 2 of row 0 (x = 2) is in view, coloured by its density.
  CHECK(at(img, pixel_of(p, lat.x[2], lat.y[2])) == disc_colour(lat.f[2]));
}

TEST_CASE("render: material outlines tint the rim and leave the centre's colour", "[render]") {
  TinyLattice lat;
  for (std::size_t k = 0; k < lat.material.size(); ++k)
    if (lat.material[k] >= 0 && lat.y[k] > 1.5) lat.material[k] = 1;
  RenderSettings s = small_single();
  s.outlines = RenderSettings::Outlines::On;
  auto renderer = create_frame_renderer(s);
  const IndexedImage& img = renderer->render(lat.input());
  const Panel& p = renderer->geometry().panels[0];
  const std::size_t k = 1;  // row 0, material 0
  CHECK(at(img, pixel_of(p, lat.x[k], lat.y[k])) == disc_colour(lat.f[k]));
  const double rim = lat.r0 / 2 - 1.0 / p.scale;  // a pixel inside the edge
  CHECK(at(img, pixel_of(p, lat.x[k], lat.y[k] - rim)) == kTints[0]);
  // Material 1's rim takes its own tint.
  const std::size_t top = lat.x.size() - 2;
  REQUIRE(lat.material[top] == 1);
  CHECK(at(img, pixel_of(p, lat.x[top], lat.y[top] + rim)) == kTints[1]);
  CHECK(at(img, pixel_of(p, lat.x[top], lat.y[top])) == disc_colour(lat.f[top]));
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
  const IndexedImage& img = renderer->render(lat.input());
  write_png(dir / "frame.png", img);
  CHECK(read_png(dir / "frame.png").rgb == to_rgb(img).rgb);
}

TEST_CASE("render: the frames' palette holds the colour map's levels at every edge coverage, by construction", "[render]") {
  STATIC_REQUIRE(kPaletteSize <= 256);
  const auto& palette = frame_palette();
  CHECK(palette[kBackgroundIndex] == kBackground);
  // Multiples of 1/6 (a particle's broken share of six bonds) are levels exactly; any density
  // shows the colour map within half a level of itself.
  for (int k = 0; k <= 6; ++k) CHECK(level_colour(colour_level(k / 6.0)) == viridis(k / 6.0));
  const double step = 1.0 / (kColourLevels - 1);
  for (int i = 0; i <= 1000; ++i) {
    const double f = i / 1000.0;
    const int level = colour_level(f);
    INFO("f = " << f << ", level " << level);
    CHECK(std::abs(level * step - f) <= 0.5 * step + 1e-12);
    CHECK(disc_colour(f) == viridis(static_cast<double>(level) / (kColourLevels - 1)));
  }
  for (int fill = 0; fill < kFillCount; ++fill) {
    INFO("fill " << fill);
    // Whole coverage is the fill itself; less is mixed towards the background, and a higher
    // coverage is a higher entry (what "the disc covering a pixel most wins" relies on).
    const Rgb whole = palette[covered(fill, kCoverageLevels)];
    CHECK(whole == (fill < kColourLevels ? level_colour(fill) : kTints[static_cast<std::size_t>(fill - kColourLevels)]));
    for (int q = 1; q < kCoverageLevels; ++q) {
      CHECK(covered(fill, q) < covered(0, q + 1));
      const Rgb part = palette[covered(fill, q)];
      for (int c = 0; c < 3; ++c) {
        const double expected = kBackground[c] + (whole[c] - kBackground[c]) * static_cast<double>(q) / kCoverageLevels;
        CHECK(std::abs(part[c] - expected) <= 0.5);
      }
    }
  }
  // The overlay's colours follow the discs'.
  CHECK(covered(kFillCount - 1, kCoverageLevels) < kInkIndex);
  CHECK(palette[kInkIndex] == Rgb{0, 0, 0});
}

TEST_CASE("render: a frame is an 8-bit indexed PNG with the frames' palette however many colours it shows", "[render]") {
  // A strip whose densities take every level, at a size where discs have wide edges.
  TinyLattice lat;
  for (std::size_t k = 0; k < lat.f.size(); ++k) lat.f[k] = static_cast<double>(k % kColourLevels) / (kColourLevels - 1);
  const fs::path dir = temp_dir("indexed");
  auto renderer = create_frame_renderer(small_single());
  renderer->write_frame(lat.input(), dir / "frame.png");
  const auto b = bytes(dir / "frame.png");
  REQUIRE(b.size() > 33 + 8 + 3 * kPaletteSize);
  CHECK(static_cast<unsigned char>(b[24]) == 8);  // bit depth
  CHECK(static_cast<unsigned char>(b[25]) == 3);  // colour type: palette
  // The PLTE chunk follows IHDR: its length is the palette's.
  const auto u32 = [&](std::size_t at) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(b[at])) << 24 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 1])) << 16 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 2])) << 8 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 3]));
  };
  CHECK(std::string(b.begin() + 37, b.begin() + 41) == "PLTE");
  CHECK(u32(33) == 3u * kPaletteSize);
  // Every pixel reads back as its palette entry.
  CHECK(read_png(dir / "frame.png").rgb == to_rgb(renderer->render(lat.input())).rgb);
}

TEST_CASE("render: a stamped disc is its coverage rule at the centre rounded to a sixteenth of a pixel", "[render]") {
  for (const DiscPen pen : {DiscPen{0.6, 0}, DiscPen{2.3, 0}, DiscPen{11.7, 0}, DiscPen{11.7, 2.34}}) {
    for (const auto& centre : {std::array<double, 2>{40.0, 30.0}, std::array<double, 2>{40.47, 30.81},
                               std::array<double, 2>{40.97, 30.03}}) {
      INFO("radius " << pen.radius << " outline " << pen.outline << " centre " << centre[0] << ", " << centre[1]);
      IndexedImage img;
      img.width = 96;
      img.height = 64;
      img.index.assign(96 * 64, kBackgroundIndex);
      DiscStamps stamps(pen);
      const int fill = level_fill(17), rim = tint_fill(2);
      stamps.draw(img, {0, 0, 96, 64}, centre[0], centre[1], fill, rim);
      const double sx = std::floor(centre[0] * 16 + 0.5) / 16, sy = std::floor(centre[1] * 16 + 0.5) / 16;
      int covered_pixels = 0, rim_pixels = 0;
      for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 96; ++x) {
          const DiscSample s = sample_disc(pen, x + 0.5 - sx, y + 0.5 - sy);
          const PaletteIndex expected = s.coverage ? covered(s.rim ? rim : fill, s.coverage) : kBackgroundIndex;
          if (img.row(y)[x] != expected) FAIL_CHECK("pixel " << x << ", " << y);
          covered_pixels += s.coverage > 0;
          rim_pixels += s.rim && s.coverage > 0;
        }
      // The covered area is the disc's, to within its one-pixel edge.
      const double r = pen.radius;
      CHECK(covered_pixels >= static_cast<int>(3.14159 * (r - 0.5) * (r - 0.5)));
      CHECK(covered_pixels <= static_cast<int>(3.14159 * (r + 0.5) * (r + 0.5)) + 1);
      CHECK((rim_pixels > 0) == (pen.outline > 0));
    }
  }
  // Coverage falls from whole at the centre to none a pixel past the edge, through every level.
  const DiscPen pen{10.0, 0};
  CHECK(sample_disc(pen, 0, 0).coverage == kCoverageLevels);
  CHECK(sample_disc(pen, 9.4, 0).coverage == kCoverageLevels);
  CHECK(sample_disc(pen, 10.0, 0).coverage == kCoverageLevels / 2);
  CHECK(sample_disc(pen, 10.6, 0).coverage == 0);
}

TEST_CASE("render: overlapping discs give the same pixels in any order, the higher coverage winning", "[render]") {
  const DiscPen pen{6.3, 0};
  const std::array<double, 2> a{20.2, 20.4}, b{32.3, 20.9}, c{26.1, 27.6};  // touching and overlapping
  const int fa = level_fill(3), fb = level_fill(40), fc = level_fill(54);
  auto draw = [&](const std::vector<int>& order) {
    IndexedImage img;
    img.width = img.height = 48;
    img.index.assign(48 * 48, kBackgroundIndex);
    DiscStamps stamps(pen);
    for (int i : order) {
      const auto& p = i == 0 ? a : i == 1 ? b : c;
      stamps.draw(img, {0, 0, 48, 48}, p[0], p[1], i == 0 ? fa : i == 1 ? fb : fc, 0);
    }
    return img.index;
  };
  const auto first = draw({0, 1, 2});
  CHECK(draw({2, 1, 0}) == first);
  CHECK(draw({1, 0, 2}) == first);
  // The clip holds: a disc across the clip's edge stops at it.
  IndexedImage img;
  img.width = img.height = 48;
  img.index.assign(48 * 48, kBackgroundIndex);
  DiscStamps(pen).draw(img, {10, 10, 12, 48}, 20.2, 20.4, fa, 0);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x)
      if ((x < 10 || x >= 22 || y < 10) && img.row(y)[x] != kBackgroundIndex) FAIL_CHECK("pixel " << x << ", " << y);
}

