#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "render/frame.hpp"

namespace hlpm::render {

// Draws states into frames in memory, on the CPU (no display, no GPU): particles as
// anti-aliased discs, text and the colour bar, all as indices into the frames' palette
// (render/palette.hpp). The first render fixes the layout and the scales for every later one,
// so the frames of a run line up. Equal inputs give equal bytes, on any machine.
class FrameRenderer {
 public:
  virtual ~FrameRenderer() = default;
  virtual const IndexedImage& render(const FrameInput& input) = 0;
  // The panels and the colour bar of the last render.
  virtual const FrameGeometry& geometry() const = 0;
  // Renders and encodes a PNG into bytes (cleared first).
  virtual void encode_frame(const FrameInput& input, std::vector<std::uint8_t>& png) = 0;
  // Renders and writes a PNG.
  virtual void write_frame(const FrameInput& input, const std::filesystem::path& png) = 0;
};

// Throws RenderError for settings it cannot draw.
std::unique_ptr<FrameRenderer> create_frame_renderer(const RenderSettings& settings);

}  // namespace hlpm::render
