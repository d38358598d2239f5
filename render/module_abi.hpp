#pragma once
#include <cstddef>
#include <memory>
#include <string>

#include "render/frame_renderer.hpp"

// The renderer is a separately loaded module (libhlpm_render.so) so that a run without frames
// never maps it or libpng. Both sides are built from this one header; the entry's version and
// the sizes guard against a stale module from an older build.
namespace hlpm::render {

struct ModuleRequest {
  std::size_t input_size = sizeof(FrameInput);
  std::size_t settings_size = sizeof(RenderSettings);
  std::size_t geometry_size = sizeof(FrameGeometry);
  const RenderSettings* settings = nullptr;
  std::unique_ptr<FrameRenderer>* renderer = nullptr;  // filled on success
  std::string* error = nullptr;                        // set on failure
};

inline constexpr const char* kModuleEntry = "hlpm_render_create_v2";
inline constexpr const char* kModuleFile = "libhlpm_render.so";
using ModuleEntry = bool (*)(ModuleRequest*);

}  // namespace hlpm::render
