#include "render/layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hlpm::render {

namespace {

constexpr int kMinWidth = 200, kMinHeight = 150;

// A world region of the panel's pixel size at `scale`, centred on (cx, cy).
WorldRect centred(const PixelRect& px, double scale, double cx, double cy) {
  const double hw = 0.5 * px.w / scale, hh = 0.5 * px.h / scale;
  return {cx - hw, cy - hh, cx + hw, cy + hh};
}

// Largest scale at which `world` fits into `px`, the region centred in the panel.
Panel fit_into(const PixelRect& px, const WorldRect& world) {
  Panel p;
  p.pixels = px;
  p.scale = std::min(px.w / world.width(), px.h / world.height());
  p.world = centred(px, p.scale, 0.5 * (world.x0 + world.x1), 0.5 * (world.y0 + world.y1));
  return p;
}

double clamp_centre(double c, double half, double lo, double hi) {
  if (hi - lo <= 2 * half) return 0.5 * (lo + hi);
  return std::clamp(c, lo + half, hi - half);
}

}  // namespace

LayoutPlan plan_layout(const RenderSettings& s, const WorldRect& body, double radius) {
  if (s.width < kMinWidth || s.height < kMinHeight)
    throw RenderError("frame size " + std::to_string(s.width) + "x" + std::to_string(s.height) + " is below the " +
                      std::to_string(kMinWidth) + "x" + std::to_string(kMinHeight) + " a frame needs");
  if (!(body.width() >= 0 && body.height() >= 0)) throw RenderError("the body to frame has no extent");
  LayoutPlan p;
  p.width = s.width;
  p.height = s.height;
  p.text_scale = std::max(1, static_cast<int>(std::lround(s.height / 540.0)));
  const int ts = p.text_scale;
  const int line = 8 * ts;  // a line of text: 8-pixel font cells
  p.pad = 6 * ts;

  // The margin holds the discs' edges and leaves air between the body and the panel border.
  const double size = std::max(std::min(body.width(), body.height()), 4 * radius);
  const double margin = s.margin_cm >= 0 ? s.margin_cm : 0.05 * size + 2 * radius;
  p.fit = {body.x0 - margin, body.y0 - margin, body.x1 + margin, body.y1 + margin};
  if (p.fit.width() <= 0 || p.fit.height() <= 0) throw RenderError("the body to frame has no extent");

  p.header_at = {p.pad, p.pad};
  const int content_top = p.pad + line + p.pad;
  const int bar_h = 10 * ts;
  const int footer_h = p.pad + bar_h + 2 * ts + line + p.pad;
  const int content_bottom = s.height - footer_h;
  const int label_h = line + 2 * ts;
  const int content_w = s.width - 2 * p.pad;
  const int content_h = content_bottom - content_top;
  if (content_h < 4 * label_h) throw RenderError("frame height " + std::to_string(s.height) + " leaves no room for the body");

  const int bar_w = std::clamp(s.width / 4, 64, 600);
  p.colour_bar = {s.width - p.pad - bar_w, content_bottom + p.pad, bar_w, bar_h};
  const std::string bar_label = "fracture density";
  p.colour_bar_label_at = {p.colour_bar.x - 2 * p.pad - static_cast<int>(bar_label.size()) * 6 * ts,
                           p.colour_bar.y + (bar_h - 7 * ts) / 2};

  const double single_scale = std::min(content_w / p.fit.width(), (content_h - label_h) / p.fit.height());
  const bool sliver = p.fit.height() * single_scale < 0.4 * (content_h - label_h);
  p.layout = s.layout == Layout::Auto ? (sliver ? Layout::BandAndCloseup : Layout::Single) : s.layout;
  p.view = s.view;
  if (p.view == ViewMode::Auto) p.view = p.layout == Layout::Single ? ViewMode::Fit : ViewMode::FollowTip;
  if (p.layout == Layout::BandAndCloseup && p.view == ViewMode::Fit)
    throw RenderError("the close-up of a band-and-close-up layout needs view = window or follow_tip, not fit");
  if (p.view == ViewMode::Window) {
    if (!s.window || !(s.window->width() > 0) || !(s.window->height() > 0))
      throw RenderError("view = window needs a window of positive width and height");
  }
  if (s.closeup_width_cm < 0) throw RenderError("closeup_width_cm must not be negative");

  if (p.layout == Layout::Single) {
    const PixelRect px{p.pad, content_top + label_h, content_w, content_h - label_h};
    p.overview_label_at = {p.pad, content_top};
    if (p.view == ViewMode::Fit) {
      p.overview = fit_into(px, p.fit);
    } else if (p.view == ViewMode::Window) {
      p.overview = fit_into(px, *s.window);
      p.overview.closeup = true;
    } else {
      p.overview.pixels = px;
      p.overview.scale = s.closeup_width_cm > 0 ? px.w / s.closeup_width_cm : std::min(px.h / p.fit.height(), px.w / p.fit.width() * 4);
      p.overview.world = centred(px, p.overview.scale, 0.5 * (p.fit.x0 + p.fit.x1), 0.5 * (p.fit.y0 + p.fit.y1));
      p.overview.closeup = true;
    }
    return p;
  }

  // The band: the whole body across the frame's width, at most 30% of the height.
  const double band_scale = std::min(content_w / p.fit.width(), 0.3 * content_h / p.fit.height());
  const int band_w = std::min(content_w, static_cast<int>(std::ceil(p.fit.width() * band_scale)));
  const int band_h = std::max(1, static_cast<int>(std::ceil(p.fit.height() * band_scale)));
  p.overview_label_at = {p.pad, content_top};
  const PixelRect band_px{p.pad + (content_w - band_w) / 2, content_top + label_h, band_w, band_h};
  p.overview = fit_into(band_px, p.fit);

  const int close_top = band_px.y + band_h + p.pad;
  p.closeup_label_at = {p.pad, close_top};
  const PixelRect close_px{p.pad, close_top + label_h, content_w, content_bottom - close_top - label_h};
  if (close_px.h < label_h) throw RenderError("frame height " + std::to_string(s.height) + " leaves no room for the close-up");
  Panel c;
  c.closeup = true;
  if (p.view == ViewMode::Window) {
    c = fit_into(close_px, *s.window);
    c.closeup = true;
  } else {
    c.pixels = close_px;
    // By default the followed region is as tall as the fitted body, so the close-up shows
    // the crack across the whole section.
    c.scale = s.closeup_width_cm > 0 ? close_px.w / s.closeup_width_cm : close_px.h / p.fit.height();
    c.world = centred(close_px, c.scale, 0.5 * (p.fit.x0 + p.fit.x1), 0.5 * (p.fit.y0 + p.fit.y1));
  }
  p.closeup = c;
  return p;
}

FrameGeometry place_panels(const LayoutPlan& plan, const std::optional<std::array<double, 2>>& tip) {
  FrameGeometry g;
  g.colour_bar = plan.colour_bar;
  auto follow = [&](Panel panel) {
    const double hw = 0.5 * panel.world.width(), hh = 0.5 * panel.world.height();
    const double tx = tip ? (*tip)[0] : 0.5 * (plan.fit.x0 + plan.fit.x1);
    const double ty = tip ? (*tip)[1] : 0.5 * (plan.fit.y0 + plan.fit.y1);
    const double cx = clamp_centre(tx, hw, plan.fit.x0, plan.fit.x1);
    const double cy = clamp_centre(ty, hh, plan.fit.y0, plan.fit.y1);
    panel.world = {cx - hw, cy - hh, cx + hw, cy + hh};
    return panel;
  };
  const bool follows = plan.view == ViewMode::FollowTip;
  if (plan.layout == Layout::Single) {
    g.panels.push_back(follows ? follow(plan.overview) : plan.overview);
  } else {
    g.panels.push_back(plan.overview);
    g.panels.push_back(follows ? follow(*plan.closeup) : *plan.closeup);
  }
  return g;
}

std::string closeup_label(const LayoutPlan& plan) {
  const Panel& c = plan.layout == Layout::Single ? plan.overview : *plan.closeup;
  char text[160];
  const char* what = plan.view == ViewMode::FollowTip ? "close-up following the crack tip" : "close-up window";
  if (plan.layout == Layout::Single) {
    std::snprintf(text, sizeof text, "%s, %.3g cm wide", what, c.world.width());
  } else {
    std::snprintf(text, sizeof text, "%s, %.3g cm wide, magnified x%.1f", what, c.world.width(), c.scale / plan.overview.scale);
  }
  return text;
}

}  // namespace hlpm::render
