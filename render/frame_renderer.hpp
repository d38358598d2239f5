#pragma once
#include <filesystem>
#include <memory>

#include "render/frame.hpp"

namespace hlpm::render {

// Draws states into frames in an offscreen OpenGL context (OSMesa: no display, no X server).
// The first render fixes the layout and the scales for every later one, so the frames of a
// run line up. Equal inputs give equal bytes.
class FrameRenderer {
 public:
  virtual ~FrameRenderer() = default;
  virtual const Image& render(const FrameInput& input) = 0;
  // The panels and the colour bar of the last render.
  virtual const FrameGeometry& geometry() const = 0;
  // Renders and writes a PNG.
  virtual void write_frame(const FrameInput& input, const std::filesystem::path& png) = 0;
};

// Creates the GL context and compiles the shaders. Throws RenderError.
std::unique_ptr<FrameRenderer> create_frame_renderer(const RenderSettings& settings);

}  // namespace hlpm::render
