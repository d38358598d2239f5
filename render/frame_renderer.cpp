#include "render/frame_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "render/disc_raster.hpp"
#include "render/layout.hpp"
#include "render/overlay.hpp"
#include "render/palette.hpp"
#include "render/frame_png.hpp"

namespace hlpm::render {

namespace {

class CpuFrameRenderer final : public FrameRenderer {
 public:
  explicit CpuFrameRenderer(const RenderSettings& s) : settings_(s) {
    if (s.png_compression < 0 || s.png_compression > 9) throw RenderError("PNG compression level must be 0..9");
  }

  const IndexedImage& render(const FrameInput& in) override {
    if (!in.x || !in.y || !in.fracture_density || !in.material) throw RenderError("frame input without particle arrays");
    if (!plan_) plan_first(in);
    geometry_ = place_panels(*plan_, in.tip);
    image_.width = settings_.width;
    image_.height = settings_.height;
    image_.index.assign(static_cast<std::size_t>(settings_.width) * static_cast<std::size_t>(settings_.height),
                        kBackgroundIndex);
    for (std::size_t i = 0; i < geometry_.panels.size(); ++i) draw_panel(in, geometry_.panels[i], i);
    decorate(in);
    return image_;
  }

  const FrameGeometry& geometry() const override { return geometry_; }

  void encode_frame(const FrameInput& in, std::vector<std::uint8_t>& png) override {
    render(in);
    encode_png(image_, settings_.png_compression, png);
  }

  void write_frame(const FrameInput& in, const std::filesystem::path& png) override {
    render(in);
    write_png(png, image_, settings_.png_compression);
  }

 private:
  void plan_first(const FrameInput& in) {
    WorldRect body;
    if (in.fit_bounds) {
      body = *in.fit_bounds;
    } else {
      body = {INFINITY, INFINITY, -INFINITY, -INFINITY};
      for (std::size_t k = 0; k < in.count; ++k) {
        if (in.material[k] < 0) continue;
        body.x0 = std::min(body.x0, in.x[k]);
        body.x1 = std::max(body.x1, in.x[k]);
        body.y0 = std::min(body.y0, in.y[k]);
        body.y1 = std::max(body.y1, in.y[k]);
      }
      if (!(body.x1 >= body.x0)) throw RenderError("nothing to render: no particle is present");
      body = {body.x0 - in.particle_radius, body.y0 - in.particle_radius, body.x1 + in.particle_radius,
              body.y1 + in.particle_radius};
    }
    plan_ = plan_layout(settings_, body, in.particle_radius);
    int materials = 0;
    for (std::size_t k = 0; k < in.count; ++k) materials = std::max(materials, in.material[k] + 1);
    outlines_ = settings_.outlines == RenderSettings::Outlines::On ||
                (settings_.outlines == RenderSettings::Outlines::Auto && materials > 1);
  }

  // The panel's particles in index order, then its bonds over them; a particle whose disc
  // misses the panel is skipped, so a close-up costs only what it shows.
  void draw_panel(const FrameInput& in, const Panel& p, std::size_t panel) {
    // Below a pixel the disc would fade out; a floor keeps every particle visible.
    const double radius_px = std::max(in.particle_radius * p.scale, 0.6);
    const DiscPen pen{radius_px, outlines_ && radius_px >= 3 ? std::max(1.0, 0.2 * radius_px) : 0.0};
    // A panel's scale is the run's, so its stamps serve every frame.
    if (stamps_.size() <= panel) stamps_.resize(panel + 1);
    auto& stamps = stamps_[panel];
    if (!stamps || stamps->pen().radius != pen.radius || stamps->pen().outline != pen.outline)
      stamps = std::make_unique<DiscStamps>(pen);
    const double r = in.particle_radius + 2.0 / p.scale;
    const auto to_px = [&](std::size_t k) {
      return std::array<double, 2>{p.pixels.x + (in.x[k] - p.world.x0) * p.scale,
                                   p.pixels.y + p.pixels.h - (in.y[k] - p.world.y0) * p.scale};
    };
    const auto shown = [&](std::size_t k) {
      return in.x[k] >= p.world.x0 - r && in.x[k] <= p.world.x1 + r && in.y[k] >= p.world.y0 - r && in.y[k] <= p.world.y1 + r;
    };
    for (std::size_t k = 0; k < in.count; ++k) {
      const int m = in.material[k];
      if (m < 0 || !shown(k)) continue;
      const auto c = to_px(k);
      stamps->draw(image_, p.pixels, c[0], c[1], level_fill(colour_level(in.fracture_density[k])), tint_fill(m));
    }
    if (!settings_.bonds || !in.bond_ends || p.scale * in.particle_radius < 2) return;
    for (std::size_t b = 0; b < in.bond_count; ++b) {
      const std::uint32_t i = in.bond_ends[2 * b], j = in.bond_ends[2 * b + 1];
      if (i >= in.count || j >= in.count || in.material[i] < 0 || in.material[j] < 0) continue;
      if (!shown(i) && !shown(j)) continue;
      const auto a = to_px(i), e = to_px(j);
      draw_line(image_, p.pixels, a[0], a[1], e[0], e[1], kBondIndex);
    }
  }

  void decorate(const FrameInput& in) {
    const LayoutPlan& plan = *plan_;
    const int ts = plan.text_scale;
    char header[512];
    std::snprintf(header, sizeof header, "%s   t = %.4f ms%s%s", in.title.c_str(), in.time * 1e3,
                  in.caption.empty() ? "" : "   ", in.caption.c_str());
    draw_text(image_, plan.header_at[0], plan.header_at[1], header, ts, kInkIndex);

    const Panel& first = geometry_.panels.front();
    std::string first_label = plan.layout == Layout::BandAndCloseup || plan.view == ViewMode::Fit
                                  ? "whole body" : closeup_label(plan);
    draw_text(image_, plan.overview_label_at[0], plan.overview_label_at[1], first_label, ts, kInkIndex);
    stroke_rect(image_, outset(first.pixels, 1), 1, kFrameLineIndex);
    if (plan.layout == Layout::BandAndCloseup) {
      const Panel& close = geometry_.panels[1];
      draw_text(image_, plan.closeup_label_at[0], plan.closeup_label_at[1], closeup_label(plan), ts, kInkIndex);
      stroke_rect(image_, outset(close.pixels, 1), 1, kFrameLineIndex);
      // Marks the close-up's region on the band.
      const auto to_px = [&](double x, double y) {
        return std::array<int, 2>{first.pixels.x + static_cast<int>(std::lround((x - first.world.x0) * first.scale)),
                                  first.pixels.y + first.pixels.h - static_cast<int>(std::lround((y - first.world.y0) * first.scale))};
      };
      auto a = to_px(std::max(close.world.x0, first.world.x0), std::min(close.world.y1, first.world.y1));
      auto b = to_px(std::min(close.world.x1, first.world.x1), std::max(close.world.y0, first.world.y0));
      stroke_rect(image_, {a[0], a[1], std::max(2, b[0] - a[0]), std::max(2, b[1] - a[1])}, std::max(1, ts), kWindowMarkIndex);
    }

    const PixelRect& bar = plan.colour_bar;
    stroke_rect(image_, outset(bar, 1), 1, kInkIndex);
    for (int i = 0; i < bar.w; ++i) {
      const int level = colour_level(bar.w > 1 ? static_cast<double>(i) / (bar.w - 1) : 0.0);
      fill_rect(image_, {bar.x + i, bar.y, 1, bar.h}, covered(level_fill(level), kCoverageLevels));
    }
    draw_text(image_, plan.colour_bar_label_at[0], plan.colour_bar_label_at[1], "fracture density", ts, kInkIndex);
    const int tick_y = bar.y + bar.h + 1;
    const char* ticks[] = {"0", "0.25", "0.5", "0.75", "1"};
    for (int t = 0; t < 5; ++t) {
      const int x = bar.x + (bar.w - 1) * t / 4;
      fill_rect(image_, {x, tick_y, 1, 2 * ts}, kInkIndex);
      const int w = text_width(ticks[t], ts);
      const int tx = std::clamp(x - w / 2, bar.x - w / 2, bar.x + bar.w - w / 2);
      draw_text(image_, tx, tick_y + 2 * ts + 1, ticks[t], ts, kInkIndex);
    }
  }

  static PixelRect outset(const PixelRect& r, int d) { return {r.x - d, r.y - d, r.w + 2 * d, r.h + 2 * d}; }

  RenderSettings settings_;
  std::optional<LayoutPlan> plan_;
  bool outlines_ = false;
  FrameGeometry geometry_;
  IndexedImage image_;
  std::vector<std::unique_ptr<DiscStamps>> stamps_;  // by panel
};

}  // namespace

std::unique_ptr<FrameRenderer> create_frame_renderer(const RenderSettings& settings) {
  return std::make_unique<CpuFrameRenderer>(settings);
}

}  // namespace hlpm::render
