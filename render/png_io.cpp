#include "render/png_io.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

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

// libpng reports errors by longjmp, which must not cross frames that own C++ objects: this
// function holds only plain pointers, and returns false with the message in err.
bool write_rows(std::FILE* file, int width, int height, png_bytep const* rows, int level, ErrorText& err) {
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
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, level);
  // Measured on plate frames at level 1: no filter is both the fastest and the smallest (flat
  // discs on a flat background repeat as whole byte strings, which deflate finds unfiltered);
  // adaptive filtering takes twice as long for a larger file.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(png, info);
  png_write_image(png, const_cast<png_bytepp>(rows));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void write_png(const std::filesystem::path& path, const Image& image, int compression_level) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3)
    throw RenderError(path.string() + ": cannot write an empty or inconsistent image");
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.pixel(0, y));

  const std::filesystem::path partial = path.string() + ".partial";
  std::FILE* file = std::fopen(partial.c_str(), "wb");
  if (!file) throw RenderError(partial.string() + ": " + std::strerror(errno));
  ErrorText err;
  const bool ok = write_rows(file, image.width, image.height, rows.data(), compression_level, err);
  const bool io_error = std::ferror(file) != 0;
  const bool close_failed = std::fclose(file) != 0;
  if (!ok || io_error || close_failed) {
    const std::string why = !ok ? std::string("libpng: ") + err.message : std::string(std::strerror(errno));
    std::remove(partial.c_str());
    throw RenderError(path.string() + ": writing PNG failed: " + why);
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) throw RenderError(path.string() + ": " + ec.message());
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
