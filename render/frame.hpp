#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

// The renderer's input is plain arrays, so render/ knows nothing of the solver's types and
// the solver nothing of rendering.
namespace hlpm::render {

// Any failure of the layout, the PNG writer, a frame's file or the video tool.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An axis-aligned rectangle in the body's coordinates, cm.
struct WorldRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

// One state to draw. Arrays have `count` entries, one per grid point.
struct FrameInput {
  std::size_t count = 0;
  const double* x = nullptr;                 // cm
  const double* y = nullptr;                 // cm
  const double* fracture_density = nullptr;  // [0, 1] (Eq. 22)
  const std::int16_t* material = nullptr;    // material index; -1: absent grid point (not drawn)
  double particle_radius = 0;                // cm; discs of radius r0/2 touch their neighbours
  double time = 0;                           // s, written in the frame
  // Intact bonds as pairs of grid indices (bond_count pairs), drawn when settings.bonds is set.
  std::size_t bond_count = 0;
  const std::uint32_t* bond_ends = nullptr;
  // The main crack's tip, cm; the follow-tip view centres on it.
  std::optional<std::array<double, 2>> tip;
  std::string title;    // top left, e.g. the scene's name
  std::string caption;  // after the time, e.g. crack length and broken bonds
  // The region the fitted view must hold for the whole run (the body plus the grips' travel);
  // read on the first frame only. Without it, the first frame's particles.
  std::optional<WorldRect> fit_bounds;
};

enum class Layout : std::uint8_t {
  Auto,            // BandAndCloseup when the body fitted whole would be a thin sliver, else Single
  Single,          // one view
  BandAndCloseup,  // the whole body as a band above a large close-up
};

enum class ViewMode : std::uint8_t {
  Auto,       // Fit in a single view, FollowTip in the close-up
  Fit,        // the whole body, at one scale for the whole run
  Window,     // a fixed region (settings.window)
  FollowTip,  // a region of fixed size centred on the crack tip, kept inside the body
};

struct RenderSettings {
  int width = 1920, height = 1080;  // px
  Layout layout = Layout::Auto;
  ViewMode view = ViewMode::Auto;   // of the single view, or of the close-up
  std::optional<WorldRect> window;  // ViewMode::Window
  double closeup_width_cm = 0;      // FollowTip: width of the followed region; 0: the body's height decides
  double margin_cm = -1;            // around the fitted body; < 0: automatic
  bool bonds = false;               // intact bonds as thin lines
  // Each material's particles ringed in its own tint; Auto: when the body has several materials.
  enum class Outlines : std::uint8_t { Auto, On, Off } outlines = Outlines::Auto;
  int png_compression = 1;  // libpng's (zlib's) level 0..9 (docs/performance.md#frames: why 1)
};

// Where things are in a rendered frame, px from the top-left corner.
struct PixelRect {
  int x = 0, y = 0, w = 0, h = 0;
  bool contains(int px, int py) const { return px >= x && px < x + w && py >= y && py < y + h; }
};

struct Panel {
  PixelRect pixels;
  WorldRect world;     // the region shown; maps onto pixels at `scale`
  double scale = 0;    // px per cm
  bool closeup = false;
};

struct FrameGeometry {
  std::vector<Panel> panels;  // the band first, then the close-up
  PixelRect colour_bar;       // the gradient, f = 0 at the left column, 1 at the right
  std::array<std::uint8_t, 3> background{255, 255, 255};
};

// An 8-bit indexed image, top row first: a frame, one frame_palette() entry (render/palette.hpp)
// a pixel.
struct IndexedImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> index;
  std::uint8_t* row(int y) { return index.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width); }
  const std::uint8_t* row(int y) const {
    return index.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
  }
};

// An 8-bit RGB image, top row first.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  const std::uint8_t* pixel(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  }
  std::uint8_t* pixel(int x, int y) {
    return rgb.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  }
};

}  // namespace hlpm::render
