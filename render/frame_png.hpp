#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/frame.hpp"

namespace hlpm::render {

// A frame as an 8-bit indexed PNG with the frames' palette (render/palette.hpp), no time or
// text chunks, so equal frames give equal files: the signature, IHDR, PLTE, one IDAT and IEND.
// The pixels are filtered with "none" and compressed by zlib's deflate at compression_level
// (docs/performance.md#frames: why these). Into bytes, cleared first; throws RenderError.
void encode_png(const IndexedImage& frame, int compression_level, std::vector<std::uint8_t>& bytes);
// The same into a file, whole or not at all.
void write_png(const std::filesystem::path& path, const IndexedImage& frame, int compression_level = 1);

// Adler-32 (RFC 1950) of n bytes, continuing from `adler` (1 for a new stream): the zlib
// stream's checksum, in vector code (zlib 1.2's is byte by byte).
std::uint32_t adler32_of(std::uint32_t adler, const std::uint8_t* data, std::size_t n);

}  // namespace hlpm::render
