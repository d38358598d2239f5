#include "render/png_io.hpp"

#include <png.h>

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "render/atomic_file.hpp"

namespace hlpm::render {

namespace {

struct ErrorText {
  char message[256] = {0};
};

extern "C" void on_png_error(png_structp png, png_const_charp msg) {
  auto* err = static_cast<ErrorText*>(png_get_error_ptr(png));
  std::snprintf(err->message, sizeof err->message, "%s", msg);
  png_longjmp(png, 1);
}

extern "C" void on_png_warning(png_structp, png_const_charp) {}

// libpng's output goes to memory; the file is written whole afterwards (write_file_atomically).
struct MemorySink {
  std::vector<std::uint8_t>* bytes = nullptr;
  bool failed = false;
};

extern "C" void on_png_write(png_structp png, png_bytep data, png_size_t size) {
  auto* sink = static_cast<MemorySink*>(png_get_io_ptr(png));
  try {
    sink->bytes->insert(sink->bytes->end(), data, data + size);
  } catch (...) {
    sink->failed = true;  // reported after libpng returns: no exception may cross it
  }
}

extern "C" void on_png_flush(png_structp) {}

// The image's colours in the order they first appear and each pixel's index into them, when
// there are at most 256; false as soon as a 257th turns up. A frame is mostly runs of one
// colour, so the previous pixel's colour is tried before the table.
bool index_colours(const Image& image, std::vector<png_color>& palette, std::vector<std::uint8_t>& indices) {
  constexpr std::uint32_t kSlots = 1024, kEmpty = 0xffffffffu;  // a quarter full at most
  std::uint32_t keys[kSlots];
  std::uint8_t values[kSlots];
  std::fill(std::begin(keys), std::end(keys), kEmpty);
  palette.clear();
  const std::size_t n = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  indices.resize(n);
  const std::uint8_t* p = image.rgb.data();
  std::uint32_t last = kEmpty;
  std::uint8_t last_index = 0;
  for (std::size_t i = 0; i < n; ++i, p += 3) {
    const std::uint32_t c = static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
                            static_cast<std::uint32_t>(p[2]) << 16;
    if (c != last) {
      std::uint32_t slot = (c * 2654435761u) >> 22;
      while (keys[slot] != c && keys[slot] != kEmpty) slot = (slot + 1) & (kSlots - 1);
      if (keys[slot] == kEmpty) {
        if (palette.size() == 256) return false;
        keys[slot] = c;
        values[slot] = static_cast<std::uint8_t>(palette.size());
        palette.push_back({p[0], p[1], p[2]});
      }
      last = c;
      last_index = values[slot];
    }
    indices[i] = last_index;
  }
  return true;
}

struct Rows {
  int width = 0, height = 0;
  png_bytep const* rows = nullptr;
  // Palette images: one index a byte in rows, packed by libpng to the bit depth.
  const png_color* palette = nullptr;
  int colours = 0;
  // zlib's hash table at 2^(mem_level+7) entries: 6 is 12% faster than the default 8 on the
  // plates' 1080p frames for the same size (docs/performance.md#frames).
  int mem_level = 8;
  // 0: the fewest bits a pixel that hold the palette (1, 2, 4 or 8).
  int bit_depth = 0;
};

// libpng reports errors by longjmp, which must not cross frames that own C++ objects: this
// function holds only plain pointers, and returns false with the message in err.
bool write_rows(MemorySink& sink, const Rows& image, int level, ErrorText& err) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, on_png_error, on_png_warning);
  if (!png) {
    std::snprintf(err.message, sizeof err.message, "png_create_write_struct failed");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(err.message, sizeof err.message, "png_create_info_struct failed");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &sink, on_png_write, on_png_flush);
  const auto w = static_cast<png_uint_32>(image.width), h = static_cast<png_uint_32>(image.height);
  if (image.palette) {
    const int n = image.colours;
    const int depth = image.bit_depth > 0 ? image.bit_depth : n <= 2 ? 1 : n <= 4 ? 2 : n <= 16 ? 4 : 8;
    png_set_IHDR(png, info, w, h, depth, PNG_COLOR_TYPE_PALETTE, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_set_PLTE(png, info, image.palette, n);
  } else {
    png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
  }
  png_set_compression_level(png, level);
  png_set_compression_mem_level(png, image.mem_level);
  // Measured on plate frames at level 1: no filter is both the fastest and the smallest (flat
  // discs on a flat background repeat as whole byte strings, which deflate finds unfiltered);
  // adaptive filtering takes twice as long for a larger file.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(png, info);
  if (image.palette) png_set_packing(png);
  png_write_image(png, const_cast<png_bytepp>(image.rows));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Encodes the rows into bytes (cleared first). Throws RenderError naming path (when given).
void encode(const std::filesystem::path& path, const Rows& rows, int level, std::vector<std::uint8_t>& bytes) {
  bytes.clear();
  MemorySink sink{&bytes};
  ErrorText err;
  const bool ok = write_rows(sink, rows, level, err);
  if (!ok || sink.failed)
    throw RenderError((path.empty() ? std::string() : path.string() + ": ") + "writing PNG failed: " +
                      (ok ? "out of memory" : std::string("libpng: ") + err.message));
}

}  // namespace

void encode_indexed_png(const IndexedImage& image, const Rgb* palette, int colours, int compression_level,
                        std::vector<std::uint8_t>& bytes) {
  if (image.width <= 0 || image.height <= 0 ||
      image.index.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    throw RenderError("cannot encode an empty or inconsistent frame");
  if (colours < 1 || colours > 256) throw RenderError("a PNG palette holds 1 to 256 colours");
  thread_local std::vector<png_color> colour_table;
  thread_local std::vector<png_bytep> rows;
  colour_table.resize(static_cast<std::size_t>(colours));
  for (std::size_t i = 0; i < colour_table.size(); ++i) colour_table[i] = {palette[i][0], palette[i][1], palette[i][2]};
  rows.resize(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.row(y));
  Rows out;
  out.width = image.width;
  out.height = image.height;
  out.rows = rows.data();
  out.palette = colour_table.data();
  out.colours = colours;
  out.bit_depth = 8;  // one index a byte, as drawn: nothing to pack
  out.mem_level = 6;
  encode({}, out, compression_level, bytes);  // the caller names the file
}

void write_png(const std::filesystem::path& path, const Image& image, int compression_level) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3)
    throw RenderError(path.string() + ": cannot write an empty or inconsistent image");
  // Kept between frames: a run's frames are all one size.
  thread_local std::vector<png_color> palette;
  thread_local std::vector<std::uint8_t> indices, bytes;
  thread_local std::vector<png_bytep> rows;
  Rows out;
  out.width = image.width;
  out.height = image.height;
  rows.resize(static_cast<std::size_t>(image.height));
  const auto w = static_cast<std::size_t>(image.width);
  if (index_colours(image, palette, indices)) {
    out.palette = palette.data();
    out.colours = static_cast<int>(palette.size());
    for (int y = 0; y < image.height; ++y) rows[static_cast<std::size_t>(y)] = indices.data() + static_cast<std::size_t>(y) * w;
  } else {
    for (int y = 0; y < image.height; ++y) rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.pixel(0, y));
  }
  out.rows = rows.data();
  encode(path, out, compression_level, bytes);
  write_file_atomically(path, bytes.data(), bytes.size());
}

Image read_png(const std::filesystem::path& path) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str()))
    throw RenderError(path.string() + ": reading PNG failed: " + img.message);
  img.format = PNG_FORMAT_RGB;
  Image out;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.rgb.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.rgb.data(), 0, nullptr)) {
    png_image_free(&img);
    throw RenderError(path.string() + ": reading PNG failed: " + img.message);
  }
  return out;
}

}  // namespace hlpm::render
