#include "render/frame_renderer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "render/colormap.hpp"
#include "render/gl_context.hpp"
#include "render/layout.hpp"
#include "render/overlay.hpp"
#include "render/png_io.hpp"

namespace hlpm::render {

namespace {

constexpr Rgb kBackground{255, 255, 255};
constexpr Rgb kInk{0, 0, 0};
constexpr Rgb kFrameLine{170, 170, 170};
constexpr Rgb kWindowMark{200, 30, 30};
// Outline tints, one per material (Okabe-Ito: distinguishable by colour-blind viewers).
constexpr Rgb kTints[] = {{0, 0, 0}, {230, 159, 0}, {0, 114, 178}, {204, 121, 167}, {0, 158, 115}, {213, 94, 0}, {86, 180, 233}};

// Each particle is a quad that covers its disc plus a pixel of fringe; the fragment shader
// computes the disc's coverage of the pixel from the distance to the centre, which
// anti-aliases the edge and keeps the centre exactly the particle's colour. The quads of a
// panel go in one indexed draw whose index list holds only the particles the panel shows, so a
// close-up does not pay for the whole body (instancing cannot skip instances without copying
// their data).
constexpr const char* kDiscVertex = R"(#version 330 core
layout(location = 0) in vec2 centre;
layout(location = 1) in vec4 colour;
layout(location = 2) in vec4 tint;
uniform vec2 u_origin;
uniform float u_scale;
uniform vec2 u_viewport;
uniform float u_radius;
out vec2 v_local;
flat out vec4 v_colour;
flat out vec4 v_tint;
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  v_local = corner * (u_radius + 1.0);
  vec2 px = (centre - u_origin) * u_scale + v_local;
  gl_Position = vec4(px / u_viewport * 2.0 - 1.0, 0.0, 1.0);
  v_colour = colour;
  v_tint = tint;
}
)";

constexpr const char* kDiscFragment = R"(#version 330 core
in vec2 v_local;
flat in vec4 v_colour;
flat in vec4 v_tint;
uniform float u_radius;
uniform float u_outline;
out vec4 frag;
void main() {
  float d = length(v_local);
  float cover = clamp(u_radius - d + 0.5, 0.0, 1.0);
  if (cover <= 0.0) discard;
  vec3 c = v_colour.rgb;
  if (u_outline > 0.0 && v_tint.a > 0.0)
    c = mix(c, v_tint.rgb, clamp(d - (u_radius - u_outline) + 0.5, 0.0, 1.0));
  frag = vec4(c, cover);
}
)";

constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec2 centre;
uniform vec2 u_origin;
uniform float u_scale;
uniform vec2 u_viewport;
void main() {
  vec2 px = (centre - u_origin) * u_scale;
  gl_Position = vec4(px / u_viewport * 2.0 - 1.0, 0.0, 1.0);
}
)";

constexpr const char* kLineFragment = R"(#version 330 core
out vec4 frag;
void main() { frag = vec4(0.12, 0.12, 0.12, 0.55); }
)";

GLuint compile(GLenum type, const char* source, const char* name) {
  const GLuint s = glCreateShader(type);
  if (!s) throw RenderError(std::string("OpenGL: glCreateShader failed for ") + name);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw RenderError(std::string("OpenGL: compiling ") + name + " failed: " + log);
  }
  return s;
}

GLuint link(const char* vertex, const char* fragment, const char* name) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex, name);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, name);
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    glDeleteProgram(p);
    throw RenderError(std::string("OpenGL: linking ") + name + " failed: " + log);
  }
  check_gl(name);
  return p;
}

GLint uniform(GLuint program, const char* name) {
  const GLint u = glGetUniformLocation(program, name);
  if (u < 0) throw RenderError(std::string("OpenGL: shader uniform ") + name + " not found");
  return u;
}

class GlFrameRenderer final : public FrameRenderer {
 public:
  explicit GlFrameRenderer(const RenderSettings& s) : settings_(s), gl_(s.width, s.height) {
    if (s.png_compression < 0 || s.png_compression > 9) throw RenderError("PNG compression level must be 0..9");
    disc_ = link(kDiscVertex, kDiscFragment, "the particle shader");
    line_ = link(kLineVertex, kLineFragment, "the bond shader");
    disc_u_ = {uniform(disc_, "u_origin"), uniform(disc_, "u_scale"), uniform(disc_, "u_viewport"),
               uniform(disc_, "u_radius"), uniform(disc_, "u_outline")};
    line_u_ = {uniform(line_, "u_origin"), uniform(line_, "u_scale"), uniform(line_, "u_viewport"), -1, -1};
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &centres_vbo_);
    glGenBuffers(1, &colours_vbo_);
    glGenBuffers(1, &tints_vbo_);
    glGenBuffers(1, &bonds_ebo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, centres_vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, colours_vbo_);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, tints_vbo_);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, bonds_ebo_);
    check_gl("creating the vertex buffers");
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("OpenGL: the OSMesa framebuffer is incomplete");
  }

  ~GlFrameRenderer() override {
    try {
      gl_.make_current();
    } catch (...) {
      return;  // the context dies with gl_ anyway
    }
    const GLuint buffers[] = {centres_vbo_, colours_vbo_, tints_vbo_, bonds_ebo_};
    glDeleteBuffers(4, buffers);
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgram(disc_);
    glDeleteProgram(line_);
  }

  const Image& render(const FrameInput& in) override {
    gl_.make_current();
    if (!plan_) plan_first(in);
    geometry_ = place_panels(*plan_, in.tip);
    upload(in);
    draw(in);
    read_back();
    decorate(in);
    return image_;
  }

  const FrameGeometry& geometry() const override { return geometry_; }

  void write_frame(const FrameInput& in, const std::filesystem::path& png) override {
    render(in);
    write_png(png, image_, settings_.png_compression);
  }

 private:
  struct Uniforms {
    GLint origin, scale, viewport, radius, outline;
  };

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
    origin_ = {plan_->fit.x0, plan_->fit.y0};
  }

  void upload(const FrameInput& in) {
    if (!in.x || !in.y || !in.fracture_density || !in.material) throw RenderError("frame input without particle arrays");
    centres_.clear();
    colours_.clear();
    tints_.clear();
    instance_of_.assign(in.count, -1);
    // Coordinates relative to the fitted region's corner keep full float precision in the
    // shader for bodies far from the origin.
    for (std::size_t k = 0; k < in.count; ++k) {
      const int m = in.material[k];
      if (m < 0) continue;
      instance_of_[k] = static_cast<std::int32_t>(centres_.size() / 8);
      const float cx = static_cast<float>(in.x[k] - origin_[0]), cy = static_cast<float>(in.y[k] - origin_[1]);
      const Rgb c = viridis(in.fracture_density[k]);
      const Rgb t = kTints[static_cast<std::size_t>(m) % std::size(kTints)];
      const std::uint8_t ta = outlines_ ? 255 : 0;
      for (int v = 0; v < 4; ++v) {
        centres_.insert(centres_.end(), {cx, cy});
        colours_.insert(colours_.end(), {c[0], c[1], c[2], 255});
        tints_.insert(tints_.end(), {t[0], t[1], t[2], ta});
      }
    }
    bond_indices_.clear();
    if (settings_.bonds && in.bond_ends) {
      for (std::size_t b = 0; b < in.bond_count; ++b) {
        const std::uint32_t a = in.bond_ends[2 * b], c = in.bond_ends[2 * b + 1];
        if (a >= in.count || c >= in.count || instance_of_[a] < 0 || instance_of_[c] < 0) continue;
        bond_indices_.push_back(4 * static_cast<std::uint32_t>(instance_of_[a]));
        bond_indices_.push_back(4 * static_cast<std::uint32_t>(instance_of_[c]));
      }
    }
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, centres_vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(centres_.size() * sizeof(float)), centres_.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, colours_vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(colours_.size()), colours_.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, tints_vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(tints_.size()), tints_.data(), GL_STREAM_DRAW);
    check_gl("uploading the particles");
  }

  // Two triangles per visible particle; a particle whose disc misses the panel is left out, so
  // a close-up costs only what it shows.
  void build_indices(const FrameInput& in, const Panel& p, std::vector<std::uint32_t>& out) const {
    out.clear();
    const double r = in.particle_radius + 2.0 / p.scale;
    for (std::size_t k = 0; k < in.count; ++k) {
      if (instance_of_[k] < 0) continue;
      if (in.x[k] < p.world.x0 - r || in.x[k] > p.world.x1 + r || in.y[k] < p.world.y0 - r || in.y[k] > p.world.y1 + r)
        continue;
      const std::uint32_t v = 4 * static_cast<std::uint32_t>(instance_of_[k]);
      out.insert(out.end(), {v, v + 1, v + 2, v + 2, v + 1, v + 3});
    }
  }

  void set_view(const Uniforms& u, const Panel& p) {
    glUniform2f(u.origin, static_cast<float>(p.world.x0 - origin_[0]), static_cast<float>(p.world.y0 - origin_[1]));
    glUniform1f(u.scale, static_cast<float>(p.scale));
    glUniform2f(u.viewport, static_cast<float>(p.pixels.w), static_cast<float>(p.pixels.h));
  }

  void draw(const FrameInput& in) {
    const int H = settings_.height;
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, settings_.width, H);
    glClearColor(kBackground[0] / 255.0f, kBackground[1] / 255.0f, kBackground[2] / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_SCISSOR_TEST);
    for (const Panel& p : geometry_.panels) {
      // GL counts rows from the bottom, the frame's geometry from the top.
      const GLint y = H - p.pixels.y - p.pixels.h;
      glViewport(p.pixels.x, y, p.pixels.w, p.pixels.h);
      glScissor(p.pixels.x, y, p.pixels.w, p.pixels.h);
      // Below a pixel the disc would fade out; a floor keeps every particle visible.
      const double radius_px = std::max(in.particle_radius * p.scale, 0.6);
      glUseProgram(disc_);
      set_view(disc_u_, p);
      glUniform1f(disc_u_.radius, static_cast<float>(radius_px));
      glUniform1f(disc_u_.outline, static_cast<float>(radius_px >= 3 ? std::max(1.0, 0.2 * radius_px) : 0.0));
      build_indices(in, p, quad_indices_);
      if (!quad_indices_.empty()) {
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(quad_indices_.size() * sizeof(std::uint32_t)),
                     quad_indices_.data(), GL_STREAM_DRAW);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(quad_indices_.size()), GL_UNSIGNED_INT, nullptr);
      }
      if (!bond_indices_.empty() && p.scale * in.particle_radius >= 2) {
        glUseProgram(line_);
        set_view(line_u_, p);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(bond_indices_.size() * sizeof(std::uint32_t)),
                     bond_indices_.data(), GL_STREAM_DRAW);
        glDrawElements(GL_LINES, static_cast<GLsizei>(bond_indices_.size()), GL_UNSIGNED_INT, nullptr);
      }
      check_gl("drawing the particles");
    }
    glFinish();
    check_gl("glFinish");
  }

  void read_back() {
    const int W = settings_.width, H = settings_.height;
    image_.width = W;
    image_.height = H;
    image_.rgb.resize(static_cast<std::size_t>(W) * static_cast<std::size_t>(H) * 3);
    const std::uint8_t* src = gl_.rgba();
    for (int y = 0; y < H; ++y) {
      const std::uint8_t* row = src + static_cast<std::size_t>(H - 1 - y) * static_cast<std::size_t>(W) * 4;
      std::uint8_t* out = image_.pixel(0, y);
      for (int x = 0; x < W; ++x) {
        out[3 * x] = row[4 * x];
        out[3 * x + 1] = row[4 * x + 1];
        out[3 * x + 2] = row[4 * x + 2];
      }
    }
    // The corner lies outside every panel; if the clear did not reach memory, nothing did.
    const std::uint8_t* corner = image_.pixel(0, 0);
    if (corner[0] != kBackground[0] || corner[1] != kBackground[1] || corner[2] != kBackground[2] || src[3] != 255)
      throw RenderError("OpenGL produced no image: the frame's corner is not the background colour");
  }

  void decorate(const FrameInput& in) {
    const LayoutPlan& plan = *plan_;
    const int ts = plan.text_scale;
    char header[512];
    std::snprintf(header, sizeof header, "%s   t = %.4f ms%s%s", in.title.c_str(), in.time * 1e3,
                  in.caption.empty() ? "" : "   ", in.caption.c_str());
    draw_text(image_, plan.header_at[0], plan.header_at[1], header, ts, kInk);

    const Panel& first = geometry_.panels.front();
    std::string first_label = plan.layout == Layout::BandAndCloseup || plan.view == ViewMode::Fit
                                  ? "whole body" : closeup_label(plan);
    draw_text(image_, plan.overview_label_at[0], plan.overview_label_at[1], first_label, ts, kInk);
    stroke_rect(image_, outset(first.pixels, 1), 1, kFrameLine);
    if (plan.layout == Layout::BandAndCloseup) {
      const Panel& close = geometry_.panels[1];
      draw_text(image_, plan.closeup_label_at[0], plan.closeup_label_at[1], closeup_label(plan), ts, kInk);
      stroke_rect(image_, outset(close.pixels, 1), 1, kFrameLine);
      // Marks the close-up's region on the band.
      const auto to_px = [&](double x, double y) {
        return std::array<int, 2>{first.pixels.x + static_cast<int>(std::lround((x - first.world.x0) * first.scale)),
                                  first.pixels.y + first.pixels.h - static_cast<int>(std::lround((y - first.world.y0) * first.scale))};
      };
      auto a = to_px(std::max(close.world.x0, first.world.x0), std::min(close.world.y1, first.world.y1));
      auto b = to_px(std::min(close.world.x1, first.world.x1), std::max(close.world.y0, first.world.y0));
      stroke_rect(image_, {a[0], a[1], std::max(2, b[0] - a[0]), std::max(2, b[1] - a[1])}, std::max(1, ts), kWindowMark);
    }

    const PixelRect& bar = plan.colour_bar;
    stroke_rect(image_, outset(bar, 1), 1, kInk);
    for (int i = 0; i < bar.w; ++i)
      fill_rect(image_, {bar.x + i, bar.y, 1, bar.h}, viridis(bar.w > 1 ? static_cast<double>(i) / (bar.w - 1) : 0.0));
    draw_text(image_, plan.colour_bar_label_at[0], plan.colour_bar_label_at[1], "fracture density", ts, kInk);
    const int tick_y = bar.y + bar.h + 1;
    const char* ticks[] = {"0", "0.25", "0.5", "0.75", "1"};
    for (int t = 0; t < 5; ++t) {
      const int x = bar.x + (bar.w - 1) * t / 4;
      fill_rect(image_, {x, tick_y, 1, 2 * ts}, kInk);
      const int w = text_width(ticks[t], ts);
      const int tx = std::clamp(x - w / 2, bar.x - w / 2, bar.x + bar.w - w / 2);
      draw_text(image_, tx, tick_y + 2 * ts + 1, ticks[t], ts, kInk);
    }
  }

  static PixelRect outset(const PixelRect& r, int d) { return {r.x - d, r.y - d, r.w + 2 * d, r.h + 2 * d}; }

  RenderSettings settings_;
  GlContext gl_;
  GLuint disc_ = 0, line_ = 0, vao_ = 0, centres_vbo_ = 0, colours_vbo_ = 0, tints_vbo_ = 0, bonds_ebo_ = 0;
  Uniforms disc_u_{}, line_u_{};
  std::optional<LayoutPlan> plan_;
  bool outlines_ = false;
  std::array<double, 2> origin_{0, 0};
  FrameGeometry geometry_;
  Image image_;
  std::vector<float> centres_;
  std::vector<std::uint8_t> colours_, tints_;
  std::vector<std::int32_t> instance_of_;
  std::vector<std::uint32_t> bond_indices_, quad_indices_;
};

}  // namespace

std::unique_ptr<FrameRenderer> create_frame_renderer(const RenderSettings& settings) {
  return std::make_unique<GlFrameRenderer>(settings);
}

}  // namespace hlpm::render
