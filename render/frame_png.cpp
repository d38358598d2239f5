#include "render/frame_png.hpp"

#include "render/atomic_file.hpp"
#include "render/palette.hpp"
#include "render/png_io.hpp"

namespace hlpm::render {

void encode_png(const IndexedImage& image, int level, std::vector<std::uint8_t>& bytes) {
  if (level < 0 || level > 9) throw RenderError("PNG compression level must be 0..9");
  encode_indexed_png(image, frame_palette().data(), kPaletteSize, level, bytes);
}

void write_png(const std::filesystem::path& path, const IndexedImage& frame, int compression_level) {
  thread_local std::vector<std::uint8_t> bytes;
  try {
    encode_png(frame, compression_level, bytes);
  } catch (const RenderError& e) {
    throw RenderError(path.string() + ": " + e.what());
  }
  write_file_atomically(path, bytes.data(), bytes.size());
}

}  // namespace hlpm::render
