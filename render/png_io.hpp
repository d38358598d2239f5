#pragma once
#include <filesystem>

#include "render/frame.hpp"

namespace hlpm::render {

// Writes a PNG with no time or text chunks, so equal images give equal files: indexed (a
// palette of the image's colours in the order they first appear, 1, 2, 4 or 8 bits a pixel)
// when the image has at most 256 colours, else 8-bit RGB; either reads back as the same pixels.
// The file appears complete or not at all (written beside it, then renamed). Throws
// RenderError naming the file and libpng's or the system's message.
void write_png(const std::filesystem::path& path, const Image& image, int compression_level = 1);

// Reads any PNG as 8-bit RGB. Throws RenderError.
Image read_png(const std::filesystem::path& path);

}  // namespace hlpm::render
