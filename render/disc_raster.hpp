#pragma once
#include <cstdint>
#include <vector>

#include "render/frame.hpp"
#include "render/palette.hpp"

namespace hlpm::render {

// Particles as anti-aliased discs, drawn on the CPU straight into a frame's palette indices
// (render/palette.hpp): exact, the same bytes on every machine and thread count, and no cost
// beyond the pixels the discs cover. Coordinates are the image's, in px: x to the right, y
// down; pixel (i, j) covers [i, i+1) x [j, j+1) and is sampled at its centre.

struct DiscPen {
  double radius = 0;   // px
  double outline = 0;  // px of rim drawn in the rim fill; 0: none
};

// What a disc puts into a pixel whose centre is (dx, dy) px from the disc's centre: its
// coverage clamp(radius - d + 1/2, 0, 1) (a one-pixel ramp across the edge) rounded to the
// nearest of the palette's kCoverageLevels, 0 for none; and whether the pixel lies in the rim
// (d >= radius - outline, with an outline).
struct DiscSample {
  int coverage = 0;
  bool rim = false;
};
DiscSample sample_disc(const DiscPen& pen, double dx, double dy);

// Discs of one pen. A pixel keeps the higher of its entry and the disc's (the palette orders
// entries by coverage, then fill), so touching discs share their edge pixels and the result
// does not depend on the order the discs come in. A disc's centre is rounded to the nearest
// 1/kSubpixels px and the disc copied from a stamp of sample_disc at that offset, built on
// first use; so a frame of thousands of discs costs little more than its pixels.
class DiscStamps {
 public:
  static constexpr int kSubpixels = 16;
  static constexpr int kChunk = 16;

  explicit DiscStamps(const DiscPen& pen);
  const DiscPen& pen() const { return pen_; }
  // A disc centred at (cx, cy) in `fill`, its rim (if the pen has an outline) in `rim_fill`,
  // clipped to clip.
  void draw(IndexedImage& image, const PixelRect& clip, double cx, double cy, int fill, int rim_fill);

 private:
  struct Stamp {
    bool built = false;
    // size_ rows of stride_ bytes (the pixels past size_ are 0): 0 or the entry of fill 0 at
    // the pixel's coverage; and 1 where the rim fill shows (with an outline only).
    std::vector<PaletteIndex> base, rim;
  };
  const Stamp& stamp(int sub_x, int sub_y);

  DiscPen pen_;
  int half_ = 0;  // a stamp's pixels reach half_ px either side of the centre's pixel
  int size_ = 0;  // 2 half_ + 1
  int stride_ = 0;  // size_ rounded up to whole vectors of kChunk bytes
  std::vector<Stamp> stamps_;  // kSubpixels^2, by sub-pixel offset (y major)
};

// A one-pixel line from (x0, y0) to (x1, y1), one pixel per step along its longer axis,
// drawn over whatever is there, clipped.
void draw_line(IndexedImage& image, const PixelRect& clip, double x0, double y0, double x1, double y1,
               PaletteIndex colour);

}  // namespace hlpm::render
