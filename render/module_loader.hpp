#pragma once
#include <filesystem>
#include <memory>

#include "render/frame_renderer.hpp"

namespace hlpm::render {

// Loads libhlpm_render.so on first use and creates a renderer through it. The module is looked
// for in $HLPM_RENDER_MODULE (a file), then beside the running executable, then in
// ../lib/hlpm/ from it. Throws RenderError saying where it looked and why loading failed.
std::unique_ptr<FrameRenderer> load_frame_renderer(const RenderSettings& settings);

// The module file that load_frame_renderer would load (empty when none is found).
std::filesystem::path find_render_module();

}  // namespace hlpm::render
