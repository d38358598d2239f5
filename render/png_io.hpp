#pragma once
#include <filesystem>

#include "render/frame.hpp"

namespace hlpm::render {

// Writes an 8-bit RGB PNG with no time or text chunks, so equal images give equal files.
// The file appears complete or not at all (written beside it, then renamed). Throws
// RenderError naming the file and libpng's or the system's message.
void write_png(const std::filesystem::path& path, const Image& image, int compression_level = 1);

// Reads any PNG as 8-bit RGB. Throws RenderError.
Image read_png(const std::filesystem::path& path);

}  // namespace hlpm::render
