#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/colormap.hpp"

#include "render/frame.hpp"

namespace hlpm::render {

// PNGs through libpng, for any image (frames: render/frame_png.hpp). They carry no time or text
// chunks, so equal images give equal files. A file appears complete or not at all (written
// beside it, then renamed). Errors throw RenderError naming the file and libpng's or the
// system's message.

// Any RGB image: indexed (a palette of the image's colours in the order they first appear, 1,
// 2, 4 or 8 bits a pixel) when it has at most 256 colours, else 8-bit RGB; either reads back as
// the same pixels.
void write_png(const std::filesystem::path& path, const Image& image, int compression_level = 1);

// An image of palette indices, one byte a pixel, as an 8-bit indexed PNG with palette[0,
// colours), into bytes (cleared first). Unfiltered, zlib at compression_level with a smaller
// hash table (the frames' settings, docs/performance.md#frames).
void encode_indexed_png(const IndexedImage& image, const Rgb* palette, int colours, int compression_level,
                        std::vector<std::uint8_t>& bytes);

// Reads any PNG as 8-bit RGB.
Image read_png(const std::filesystem::path& path);

}  // namespace hlpm::render
