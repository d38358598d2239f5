#pragma once
#include <cstdint>
#include <vector>

namespace hlpm::render {

// An OSMesa context rendering into memory, OpenGL 3.3 core. OSMesa's first row is the
// bottom row of the image.
class GlContext {
 public:
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Binds this context and its buffer to the calling thread (several contexts may coexist).
  void make_current();
  const std::uint8_t* rgba() const { return buffer_.data(); }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void* context_ = nullptr;  // OSMesaContext
  int width_, height_;
  std::vector<std::uint8_t> buffer_;
};

// Throws RenderError naming `what` and every pending GL error.
void check_gl(const char* what);

}  // namespace hlpm::render
