#pragma once
#include <array>
#include <cstdint>

namespace hlpm::render {

using Rgb = std::array<std::uint8_t, 3>;

// Viridis (van der Walt and Smith, matplotlib's default map, CC0): perceptually uniform and
// readable in grey and by colour-blind viewers, so equal steps of fracture density look equal.
// 256 entries, 8-bit sRGB.
const std::array<Rgb, 256>& viridis_table();

// The colour of fracture density f in [0, 1]; values outside are clamped, NaN gives f = 0.
Rgb viridis(double f);

// Entry index viridis(f) uses: f scaled to [0, 255] and rounded to nearest.
int viridis_index(double f);

}  // namespace hlpm::render
