#include "render/frame_png.hpp"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <string>

#include "render/atomic_file.hpp"
#include "render/palette.hpp"

namespace hlpm::render {

namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  const std::uint8_t b[4] = {static_cast<std::uint8_t>(v >> 24), static_cast<std::uint8_t>(v >> 16),
                             static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)};
  out.insert(out.end(), b, b + 4);
}

// Opens a chunk: its length (filled in by close_chunk) and type; returns where the type starts.
std::size_t open_chunk(std::vector<std::uint8_t>& out, const char (&type)[5]) {
  put_u32(out, 0);
  out.insert(out.end(), type, type + 4);
  return out.size() - 4;
}

// Writes the chunk's length and appends its CRC (over the type and the data).
void close_chunk(std::vector<std::uint8_t>& out, std::size_t type_at) {
  const std::size_t length = out.size() - type_at - 4;
  for (int i = 0; i < 4; ++i) out[type_at - 4 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(length >> (24 - 8 * i));
  const auto crc = crc32(0, out.data() + type_at, static_cast<uInt>(length + 4));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

// zlib's hash table at 2^(6+7) entries rather than the default 2^(8+7): on the plates' 1080p
// frames 12% faster for the same size (docs/performance.md#frames).
constexpr int kMemLevel = 6;

// zlib's deflate state, kept by each thread between frames (a reset instead of a new one).
class Deflater {
 public:
  ~Deflater() {
    if (level_ >= 0) deflateEnd(&z_);
  }
  z_stream& at_level(int level) {
    if (level_ != level) {
      if (level_ >= 0) deflateEnd(&z_);
      level_ = -1;
      z_ = z_stream{};
      // Raw deflate: the zlib header and the Adler-32 are written here (adler32_of is faster).
      if (deflateInit2(&z_, level, Z_DEFLATED, -15, kMemLevel, Z_DEFAULT_STRATEGY) != Z_OK)
        throw RenderError("zlib: deflateInit2 failed");
      level_ = level;
    } else if (deflateReset(&z_) != Z_OK) {
      throw RenderError("zlib: deflateReset failed");
    }
    return z_;
  }

 private:
  z_stream z_{};
  int level_ = -1;
};

}  // namespace

std::uint32_t adler32_of(std::uint32_t adler, const std::uint8_t* data, std::size_t n) {
  constexpr std::uint64_t kMod = 65521;
  // The longest block whose sums cannot pass 2^32: 255 * 5552 * 5553 / 2 < 2^32.
  constexpr std::size_t kBlock = 5552;
  std::uint64_t a = adler & 0xffff, b = adler >> 16;
  while (n > 0) {
    const std::size_t len = std::min(n, kBlock);
    // Over a block, a grows by the bytes' sum and b by len * a + sum_k (len - k) d[k]: a sum
    // and a dot product with falling weights, which the compiler turns into vector code.
    std::uint32_t sum = 0, weighted = 0;
    for (std::size_t k = 0; k < len; ++k) {
      sum += data[k];
      weighted += static_cast<std::uint32_t>(len - k) * data[k];
    }
    b = (b + len * a + weighted) % kMod;
    a = (a + sum) % kMod;
    data += len;
    n -= len;
  }
  return static_cast<std::uint32_t>(b << 16 | a);
}

void encode_png(const IndexedImage& image, int level, std::vector<std::uint8_t>& bytes) {
  const auto w = static_cast<std::size_t>(image.width), h = static_cast<std::size_t>(image.height);
  if (w == 0 || h == 0 || image.index.size() != w * h) throw RenderError("cannot encode an empty or inconsistent frame");
  if (level < 0 || level > 9) throw RenderError("PNG compression level must be 0..9");
  // The image data as PNG filters it: each row led by its filter type, 0 (none).
  thread_local std::vector<std::uint8_t> raw;
  raw.resize((w + 1) * h);
  for (std::size_t y = 0; y < h; ++y) {
    raw[y * (w + 1)] = 0;
    std::memcpy(raw.data() + y * (w + 1) + 1, image.row(static_cast<int>(y)), w);
  }

  bytes.assign({0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
  std::size_t chunk = open_chunk(bytes, "IHDR");
  put_u32(bytes, static_cast<std::uint32_t>(w));
  put_u32(bytes, static_cast<std::uint32_t>(h));
  bytes.insert(bytes.end(), {8, 3, 0, 0, 0});  // 8 bits, palette, deflate, adaptive filters, no interlace
  close_chunk(bytes, chunk);
  chunk = open_chunk(bytes, "PLTE");
  for (int i = 0; i < kPaletteSize; ++i) {
    const Rgb& c = frame_palette()[static_cast<std::size_t>(i)];
    bytes.insert(bytes.end(), c.begin(), c.end());
  }
  close_chunk(bytes, chunk);

  chunk = open_chunk(bytes, "IDAT");
  bytes.insert(bytes.end(), {0x78, 0x01});  // zlib: deflate, 32 KiB window, no dictionary
  thread_local Deflater deflater;
  z_stream& z = deflater.at_level(level);
  // Deflated into a buffer of the worst case's size, kept by the thread (so not zeroed again
  // for every frame), then appended: a frame deflates to a twentieth of its bytes.
  thread_local std::vector<std::uint8_t> deflated;
  const std::size_t bound = deflateBound(&z, static_cast<uLong>(raw.size()));
  if (deflated.size() < bound) deflated.resize(bound);
  z.next_in = raw.data();
  z.avail_in = static_cast<uInt>(raw.size());
  z.next_out = deflated.data();
  z.avail_out = static_cast<uInt>(deflated.size());
  if (deflate(&z, Z_FINISH) != Z_STREAM_END) throw RenderError("zlib: deflate did not finish the frame");
  bytes.insert(bytes.end(), deflated.begin(), deflated.begin() + static_cast<std::ptrdiff_t>(z.total_out));
  put_u32(bytes, adler32_of(1, raw.data(), raw.size()));
  close_chunk(bytes, chunk);
  chunk = open_chunk(bytes, "IEND");
  close_chunk(bytes, chunk);
}

void write_png(const std::filesystem::path& path, const IndexedImage& frame, int compression_level) {
  thread_local std::vector<std::uint8_t> bytes;
  encode_png(frame, compression_level, bytes);
  write_file_atomically(path, bytes.data(), bytes.size());
}

}  // namespace hlpm::render
