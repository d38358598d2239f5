// libhlpm_png.so: the PNG reader and writer as a module, so that `hlpm compare` can read
// frames while the hlpm executable itself maps no libpng (a run without frames must not).
#include <string>

#include "render/png_io.hpp"
#include "render/png_module_abi.hpp"

extern "C" __attribute__((visibility("default"))) bool hlpm_png_v1(hlpm::render::PngRequest* request) {
  try {
    if (request->write) {
      hlpm::render::write_png(request->path, *request->image);
    } else {
      *request->image = hlpm::render::read_png(request->path);
    }
    return true;
  } catch (const std::exception& e) {
    *request->error = e.what();
    return false;
  }
}
