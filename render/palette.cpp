#include "render/palette.hpp"

#include <cmath>

namespace hlpm::render {

namespace {

constexpr Rgb kInk{0, 0, 0};
constexpr Rgb kFrameLine{170, 170, 170};
constexpr Rgb kWindowMark{200, 30, 30};
// What the bonds' dark lines at 55% opacity showed over the background.
constexpr Rgb kBond{132, 132, 132};

Rgb fill_colour(int fill) {
  return fill < kColourLevels ? level_colour(fill) : kTints[static_cast<std::size_t>(fill - kColourLevels)];
}

// The fill over the background at coverage q / kCoverageLevels, rounded to nearest.
Rgb mixed(const Rgb& fill, int q) {
  Rgb out{};
  for (std::size_t c = 0; c < 3; ++c)
    out[c] = static_cast<std::uint8_t>((kBackground[c] * (kCoverageLevels - q) + fill[c] * q + kCoverageLevels / 2) /
                                       kCoverageLevels);
  return out;
}

std::array<Rgb, 256> make_palette() {
  std::array<Rgb, 256> p;
  p.fill(kBackground);
  for (int q = 1; q <= kCoverageLevels; ++q)
    for (int fill = 0; fill < kFillCount; ++fill) p[covered(fill, q)] = mixed(fill_colour(fill), q);
  p[kInkIndex] = kInk;
  p[kFrameLineIndex] = kFrameLine;
  p[kWindowMarkIndex] = kWindowMark;
  p[kBondIndex] = kBond;
  return p;
}

}  // namespace

int colour_level(double f) {
  if (!(f > 0.0)) return 0;  // also NaN
  if (f >= 1.0) return kColourLevels - 1;
  return static_cast<int>(std::lround(f * (kColourLevels - 1)));
}

Rgb level_colour(int level) { return viridis(static_cast<double>(level) / (kColourLevels - 1)); }

const std::array<Rgb, 256>& frame_palette() {
  static const std::array<Rgb, 256> palette = make_palette();
  return palette;
}

Image to_rgb(const IndexedImage& image) {
  const std::array<Rgb, 256>& palette = frame_palette();
  Image out;
  out.width = image.width;
  out.height = image.height;
  out.rgb.resize(image.index.size() * 3);
  for (std::size_t i = 0; i < image.index.size(); ++i) {
    const Rgb& c = palette[image.index[i]];
    out.rgb[3 * i] = c[0];
    out.rgb[3 * i + 1] = c[1];
    out.rgb[3 * i + 2] = c[2];
  }
  return out;
}

}  // namespace hlpm::render
