#include "cli/frame_options.hpp"

#include <sstream>
#include <stdexcept>

namespace hlpm::cli {

std::optional<render::FrameOptions> frame_options(const Scene& scene, const RunOptions& options,
                                                  const std::filesystem::path& run_dir, const Assembly& assembly) {
  const OutputSpec& out = scene.output;
  const RenderSpec& f = scene.render;
  const bool asked =
      options.frames_every_ms || out.frames_every_ms || options.video || options.frame_size || options.closeup_frames;
  if (!asked) return std::nullopt;

  const double every_ms = options.frames_every_ms.value_or(out.frames_every_ms.value_or(render::kDefaultFrameIntervalMs));
  if (every_ms < out.sample_interval_ms * (1 - 1e-9)) {
    std::ostringstream s;
    s << "--frames-every " << every_ms << ": at least the scene's output.sample_interval_ms = " << out.sample_interval_ms
      << " (frames are drawn at samples)";
    throw std::invalid_argument(s.str());
  }

  render::FrameOptions o;
  o.run_dir = run_dir;
  o.interval = every_ms * 1e-3;
  o.title = scene.name;
  o.end_time = assembly.control.end_time;
  o.closeup_frames = options.closeup_frames || f.closeup_frames;
  o.threads = options.frame_threads.value_or(0);
  render::RenderSettings& r = o.settings;
  const auto size = options.frame_size ? options.frame_size : out.frame_size_px;
  if (size) {
    r.width = (*size)[0];
    r.height = (*size)[1];
  }
  using render::Layout;
  using render::ViewMode;
  switch (f.layout) {
    case FrameLayout::Auto: r.layout = Layout::Auto; break;
    case FrameLayout::Single: r.layout = Layout::Single; break;
    case FrameLayout::BandAndCloseup: r.layout = Layout::BandAndCloseup; break;
  }
  switch (f.view) {
    case FrameView::Auto: r.view = ViewMode::Auto; break;
    case FrameView::Fit: r.view = ViewMode::Fit; break;
    case FrameView::Window: r.view = ViewMode::Window; break;
    case FrameView::FollowTip: r.view = ViewMode::FollowTip; break;
  }
  if (f.window_x_cm && f.window_y_cm)
    r.window = render::WorldRect{(*f.window_x_cm)[0], (*f.window_y_cm)[0], (*f.window_x_cm)[1], (*f.window_y_cm)[1]};
  r.closeup_width_cm = f.closeup_width_cm;
  r.margin_cm = f.margin_cm.value_or(-1.0);
  r.bonds = f.bonds;
  using Outlines = render::RenderSettings::Outlines;
  switch (f.material_outlines) {
    case MaterialOutlines::Auto: r.outlines = Outlines::Auto; break;
    case MaterialOutlines::On: r.outlines = Outlines::On; break;
    case MaterialOutlines::Off: r.outlines = Outlines::Off; break;
  }
  return o;
}

}  // namespace hlpm::cli
