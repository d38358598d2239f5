#pragma once
#include <array>
#include <cstdint>

#include "render/colormap.hpp"
#include "render/frame.hpp"

namespace hlpm::render {

// The frames' colour model: every frame is drawn as indices into one fixed palette of at most
// 256 colours, so it is written as an indexed PNG (a byte a pixel) without counting colours.
//
// A disc is one fill colour (a level of the colour map, or a material's outline tint) at one of
// kCoverageLevels edge coverages; a partly covered pixel is the fill mixed with the background
// (docs/outputs.md#frames). Entry 0 is the background; the covered fills follow, coverage-major,
// so an entry of higher coverage has a higher index and "the disc covering a pixel most wins"
// is one comparison; the overlay's colours come last.
using PaletteIndex = std::uint8_t;

// Fracture density levels: f = c / (kColourLevels - 1). 54 steps hold every multiple of 1/6 (a
// particle's broken share of six bonds) exactly; other ratios of at most six bonds (1/4, 1/5)
// lie within 1/108 of a level.
inline constexpr int kColourLevels = 55;
// Outline tints, one per material (Okabe-Ito: distinguishable by colour-blind viewers).
inline constexpr std::array<Rgb, 7> kTints{{{0, 0, 0}, {230, 159, 0}, {0, 114, 178}, {204, 121, 167}, {0, 158, 115},
                                            {213, 94, 0}, {86, 180, 233}}};
inline constexpr int kTintCount = static_cast<int>(kTints.size());
inline constexpr int kFillCount = kColourLevels + kTintCount;
// A disc edge's coverages: 1/4, 1/2, 3/4 and whole.
inline constexpr int kCoverageLevels = 4;

inline constexpr Rgb kBackground{255, 255, 255};
inline constexpr PaletteIndex kBackgroundIndex = 0;
// The overlay's colours, after the covered fills.
inline constexpr PaletteIndex kInkIndex = 1 + kCoverageLevels * kFillCount;  // text, the colour bar's frame
inline constexpr PaletteIndex kFrameLineIndex = kInkIndex + 1;               // panel borders
inline constexpr PaletteIndex kWindowMarkIndex = kInkIndex + 2;              // the close-up's region on the band
inline constexpr PaletteIndex kBondIndex = kInkIndex + 3;                    // intact bonds
inline constexpr int kPaletteSize = kBondIndex + 1;
static_assert(kPaletteSize <= 256, "a frame's palette holds at most 256 colours");

// The colour level of fracture density f in [0, 1]; values outside are clamped, NaN gives 0.
int colour_level(double f);
// The fill of a colour level, and of material m's tint (materials past the tints reuse them).
inline constexpr int level_fill(int level) { return level; }
inline constexpr int tint_fill(int material) { return kColourLevels + material % kTintCount; }
// The entry of a fill at coverage q in 1..kCoverageLevels.
inline constexpr PaletteIndex covered(int fill, int q) {
  return static_cast<PaletteIndex>(1 + (q - 1) * kFillCount + fill);
}
// The lowest entry of coverage q: an entry below it is covered less (or is the background).
inline constexpr PaletteIndex coverage_floor(int q) { return covered(0, q); }

// The palette's kPaletteSize colours (the rest of the array is the background).
const std::array<Rgb, 256>& frame_palette();
// The colour a level shows: the colour map at f = level / (kColourLevels - 1).
Rgb level_colour(int level);
// The colour of a frame's pixel, and the frame as RGB.
inline Rgb colour_at(const IndexedImage& image, int x, int y) { return frame_palette()[image.row(y)[x]]; }
Image to_rgb(const IndexedImage& image);

}  // namespace hlpm::render
