#include "render/disc_raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace hlpm::render {

DiscSample sample_disc(const DiscPen& pen, double dx, double dy) {
  const double d2 = dx * dx + dy * dy;
  DiscSample s;
  // Coverage reaches level q where clamp(r - d + 1/2, 0, 1) >= (q - 1/2) / K, i.e. inside
  // d = r + 1/2 - (q - 1/2) / K; compared squared, so no square root decides a pixel.
  for (int q = 1; q <= kCoverageLevels; ++q) {
    const double d = pen.radius + 0.5 - (q - 0.5) / kCoverageLevels;
    if (d > 0 && d2 <= d * d) s.coverage = q;
  }
  const double inner = std::max(pen.radius - pen.outline, 0.0);
  s.rim = pen.outline > 0 && d2 >= inner * inner;
  return s;
}

DiscStamps::DiscStamps(const DiscPen& pen)
    : pen_(pen),
      half_(static_cast<int>(std::ceil(pen.radius + 0.5)) + 1),
      size_(2 * half_ + 1),
      stride_((size_ + kChunk - 1) / kChunk * kChunk),
      stamps_(static_cast<std::size_t>(kSubpixels * kSubpixels)) {}

const DiscStamps::Stamp& DiscStamps::stamp(int sub_x, int sub_y) {
  Stamp& s = stamps_[static_cast<std::size_t>(sub_y * kSubpixels + sub_x)];
  if (s.built) return s;
  const auto n = static_cast<std::size_t>(size_) * static_cast<std::size_t>(stride_);
  s.base.assign(n, 0);
  if (pen_.outline > 0) s.rim.assign(n, 0);
  for (int b = 0; b < size_; ++b)
    for (int a = 0; a < size_; ++a) {
      // Pixel a of the stamp's row b is the centre pixel's column - half_ + a.
      const double dx = a - half_ + 0.5 - static_cast<double>(sub_x) / kSubpixels;
      const double dy = b - half_ + 0.5 - static_cast<double>(sub_y) / kSubpixels;
      const DiscSample p = sample_disc(pen_, dx, dy);
      const std::size_t i = static_cast<std::size_t>(b) * static_cast<std::size_t>(stride_) + static_cast<std::size_t>(a);
      if (p.coverage > 0) s.base[i] = covered(0, p.coverage);
      if (p.rim && p.coverage > 0) s.rim[i] = 1;
    }
  s.built = true;
  return s;
}

namespace {

// One stamp row onto n pixels: each keeps the higher of its entry and the disc's.
template <bool kRim>
inline void blit(PaletteIndex* out, const PaletteIndex* base, const PaletteIndex* rim, long n, PaletteIndex fill,
                 PaletteIndex rim_fill) {
  for (long i = 0; i < n; ++i) {
    const PaletteIndex add = kRim && rim[i] ? rim_fill : fill;
    const PaletteIndex e = base[i] ? static_cast<PaletteIndex>(base[i] + add) : PaletteIndex{0};
    out[i] = std::max(out[i], e);
  }
}

// The same over whole chunks of 16 pixels in vector registers (SSE2 on any x86-64); a stamp
// row's padding is 0, which leaves a pixel as it is.
using Chunk = PaletteIndex __attribute__((vector_size(16)));
static_assert(DiscStamps::kChunk == sizeof(Chunk));

inline Chunk load(const PaletteIndex* p) {
  Chunk c;
  std::memcpy(&c, p, sizeof c);
  return c;
}

template <bool kRim>
inline void blit_chunks(PaletteIndex* out, const PaletteIndex* base, const PaletteIndex* rim, long n,
                        PaletteIndex fill, PaletteIndex rim_fill) {
  const Chunk f = Chunk{} + fill, rf = Chunk{} + rim_fill;
  for (long c = 0; c < n; c += DiscStamps::kChunk) {
    const Chunk b = load(base + c);
    Chunk add = f;
    if constexpr (kRim) add = load(rim + c) != 0 ? rf : f;
    const Chunk e = (b + add) & reinterpret_cast<Chunk>(b != 0);
    const Chunk o = load(out + c);
    const Chunk m = o > e ? o : e;
    std::memcpy(out + c, &m, sizeof m);
  }
}

long floor_div(long v, long d) { return v >= 0 ? v / d : -((-v + d - 1) / d); }

}  // namespace

void DiscStamps::draw(IndexedImage& image, const PixelRect& clip, double cx, double cy, int fill, int rim_fill) {
  // The centre in 1/kSubpixels px, rounded; a disc this far out has been culled, the clamp only
  // keeps the conversion defined.
  constexpr double kFar = 1e9;
  const auto fx = static_cast<long>(std::floor(std::clamp(cx, -kFar, kFar) * kSubpixels + 0.5));
  const auto fy = static_cast<long>(std::floor(std::clamp(cy, -kFar, kFar) * kSubpixels + 0.5));
  const long cell_x = floor_div(fx, kSubpixels), cell_y = floor_div(fy, kSubpixels);
  const Stamp& s = stamp(static_cast<int>(fx - cell_x * kSubpixels), static_cast<int>(fy - cell_y * kSubpixels));
  const long x0 = cell_x - half_, y0 = cell_y - half_;
  const long a0 = std::max(0L, clip.x - x0), a1 = std::min<long>(size_, clip.x + clip.w - x0);
  const long b0 = std::max(0L, clip.y - y0), b1 = std::min<long>(size_, clip.y + clip.h - y0);
  if (a0 >= a1 || b0 >= b1) return;
  const auto f = static_cast<PaletteIndex>(fill), rf = static_cast<PaletteIndex>(rim_fill);
  // Unclipped on the left and right, the whole padded row fits in the image: whole chunks.
  const bool whole = a0 == 0 && a1 == size_ && x0 + stride_ <= image.width;
  const long n = whole ? stride_ : a1 - a0;
  const bool rim = !s.rim.empty();
  for (long b = b0; b < b1; ++b) {
    PaletteIndex* out = image.row(static_cast<int>(y0 + b)) + (x0 + a0);
    const std::size_t at = static_cast<std::size_t>(b * stride_ + a0);
    const PaletteIndex* base = s.base.data() + at;
    const PaletteIndex* rims = rim ? s.rim.data() + at : nullptr;
    if (whole && rim) blit_chunks<true>(out, base, rims, n, f, rf);
    else if (whole) blit_chunks<false>(out, base, rims, n, f, rf);
    else if (rim) blit<true>(out, base, rims, n, f, rf);
    else blit<false>(out, base, rims, n, f, rf);
  }
}

void draw_line(IndexedImage& image, const PixelRect& clip, double x0, double y0, double x1, double y1,
               PaletteIndex colour) {
  const double dx = x1 - x0, dy = y1 - y0;
  const double length = std::max(std::abs(dx), std::abs(dy));
  if (!(length < 1e6)) return;  // also NaN: nothing sensible to draw
  const int steps = static_cast<int>(std::ceil(length));
  for (int s = 0; s <= steps; ++s) {
    const double t = steps ? static_cast<double>(s) / steps : 0.0;
    const double x = std::floor(x0 + dx * t), y = std::floor(y0 + dy * t);
    if (x < clip.x || x >= clip.x + clip.w || y < clip.y || y >= clip.y + clip.h) continue;
    image.row(static_cast<int>(y))[static_cast<int>(x)] = colour;
  }
}

}  // namespace hlpm::render
