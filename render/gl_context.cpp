#include "render/gl_context.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/glext.h>

#include <string>

#include "render/frame.hpp"

namespace hlpm::render {

namespace {

const char* gl_error_name(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
  }
}

}  // namespace

void check_gl(const char* what) {
  std::string errors;
  // glGetError returns one flag per call; a broken context can keep returning errors.
  for (int i = 0; i < 16; ++i) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    if (!errors.empty()) errors += ", ";
    errors += gl_error_name(e);
  }
  if (!errors.empty()) throw RenderError(std::string("OpenGL: ") + what + ": " + errors);
}

GlContext::GlContext(int width, int height) : width_(width), height_(height) {
  GLint max_w = 0, max_h = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
  if (max_w > 0 && max_h > 0 && (width > max_w || height > max_h))
    throw RenderError("frame size " + std::to_string(width) + "x" + std::to_string(height) + " exceeds OSMesa's limit " +
                      std::to_string(max_w) + "x" + std::to_string(max_h));
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx)
    throw RenderError("OSMesa could not create an OpenGL 3.3 core context (is Mesa's libosmesa6 with llvmpipe installed?)");
  context_ = ctx;
  buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  make_current();
}

GlContext::~GlContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void GlContext::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw RenderError("OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" + std::to_string(height_) + " buffer");
  OSMesaPixelStore(OSMESA_Y_UP, 1);
  check_gl("OSMesaMakeCurrent");
}

}  // namespace hlpm::render
