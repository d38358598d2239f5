#pragma once
#include <filesystem>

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

// Reads any PNG as 8-bit RGB.
Image read_png(const std::filesystem::path& path);

}  // namespace hlpm::render
