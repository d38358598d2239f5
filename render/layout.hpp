#pragma once
#include <array>
#include <optional>
#include <string>

#include "render/frame.hpp"

namespace hlpm::render {

// Where the parts of a frame go. Planned once per run from the body's extent, so every frame
// of a run has the same panels and scales; only a follow-tip close-up moves, by translation.
struct LayoutPlan {
  int width = 0, height = 0;
  int text_scale = 1;  // font pixels are text_scale x text_scale blocks
  int pad = 0;
  Layout layout = Layout::Single;  // resolved: Single or BandAndCloseup
  ViewMode view = ViewMode::Fit;   // resolved: Fit, Window or FollowTip
  WorldRect fit;                   // the body's extent plus the margin
  std::array<int, 2> header_at{0, 0};
  Panel overview;                  // Single: the only panel; BandAndCloseup: the band
  std::optional<Panel> closeup;    // BandAndCloseup; its world rect is set per frame for FollowTip
  std::array<int, 2> overview_label_at{0, 0}, closeup_label_at{0, 0};
  PixelRect colour_bar;
  std::array<int, 2> colour_bar_label_at{0, 0};
};

// Throws RenderError for a frame too small to lay out or an inconsistent view.
LayoutPlan plan_layout(const RenderSettings& settings, const WorldRect& body, double particle_radius);

// The panels of one frame: the plan, with a follow-tip view centred on the tip (clamped so the
// window stays inside the fitted region; without a tip, at its centre).
FrameGeometry place_panels(const LayoutPlan& plan, const std::optional<std::array<double, 2>>& tip);

// The close-up's magnification over the band, for its label.
std::string closeup_label(const LayoutPlan& plan);

}  // namespace hlpm::render
