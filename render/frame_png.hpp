#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/frame.hpp"

namespace hlpm::render {

// A frame as an 8-bit indexed PNG with the frames' palette (render/palette.hpp), no time or
// text chunks, so equal frames give equal files: the signature, IHDR, PLTE, IDAT and IEND.
// Written by libpng, unfiltered, deflated at compression_level (docs/performance.md#frames: why
// these). Into bytes, cleared first; throws RenderError.
void encode_png(const IndexedImage& frame, int compression_level, std::vector<std::uint8_t>& bytes);
// The same into a file, whole or not at all.
void write_png(const std::filesystem::path& path, const IndexedImage& frame, int compression_level = 1);

}  // namespace hlpm::render
