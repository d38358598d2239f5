#pragma once
#include <string_view>

#include "render/frame.hpp"
#include "render/palette.hpp"

namespace hlpm::render {

// Text and rectangles, drawn into a frame's palette indices: exact pixels, no font files, and
// the same bytes on every machine.

// A 5x7 bitmap font in 6x8 cells (ASCII 32..126; anything else draws as a box).
inline constexpr int kGlyphWidth = 6;
inline constexpr int kGlyphHeight = 8;

// Pixel width of text drawn at an integer scale.
int text_width(std::string_view text, int scale);
// Draws text with its top-left corner at (x, y), each font pixel a scale x scale block.
void draw_text(IndexedImage& image, int x, int y, std::string_view text, int scale, PaletteIndex colour);
void fill_rect(IndexedImage& image, const PixelRect& r, PaletteIndex colour);
// A rectangle's outline, `thickness` px inside r.
void stroke_rect(IndexedImage& image, const PixelRect& r, int thickness, PaletteIndex colour);

}  // namespace hlpm::render
