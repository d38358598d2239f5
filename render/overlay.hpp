#pragma once
#include <string_view>

#include "render/colormap.hpp"
#include "render/frame.hpp"

namespace hlpm::render {

// Text, rectangles and the colour bar, drawn on the CPU into the read-back image: exact
// pixels, no font files, and the same bytes on every machine.

// A 5x7 bitmap font in 6x8 cells (ASCII 32..126; anything else draws as a box).
inline constexpr int kGlyphWidth = 6;
inline constexpr int kGlyphHeight = 8;

// Pixel width of text drawn at an integer scale.
int text_width(std::string_view text, int scale);
// Draws text with its top-left corner at (x, y), each font pixel a scale x scale block.
void draw_text(Image& image, int x, int y, std::string_view text, int scale, Rgb colour);
void fill_rect(Image& image, const PixelRect& r, Rgb colour);
// A rectangle's outline, `thickness` px inside r.
void stroke_rect(Image& image, const PixelRect& r, int thickness, Rgb colour);

}  // namespace hlpm::render
