#pragma once
#include <string>

#include "render/frame.hpp"

// Both sides of libhlpm_png.so are built from this header.
namespace hlpm::render {

struct PngRequest {
  bool write = false;       // false: read path into *image
  std::string path;
  Image* image = nullptr;
  std::string* error = nullptr;  // set on failure
};

inline constexpr const char* kPngModuleEntry = "hlpm_png_v1";
inline constexpr const char* kPngModuleFile = "libhlpm_png.so";
using PngModuleEntry = bool (*)(PngRequest*);

}  // namespace hlpm::render
