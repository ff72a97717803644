#include "render/osmesa_context.h"

#include <GL/osmesa.h>

#include <string>

#include "render/render_error.h"

namespace wmr {

OsMesaContext::OsMesaContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw RenderError("OSMesa: invalid frame size " + std::to_string(width) + "x" +
                      std::to_string(height));
  }
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (context_ == nullptr) throw RenderError("OSMesa: cannot create a context");
  buffer_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  make_current();
  // Row 0 at the top, as in PNG and video frames: read_rgb() then needs no flip.
  OSMesaPixelStore(OSMESA_Y_UP, 0);
}

OsMesaContext::~OsMesaContext() { OSMesaDestroyContext(static_cast<OSMesaContext>(context_)); }

void OsMesaContext::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width_, height_)) {
    throw RenderError("OSMesa: cannot make the " + std::to_string(width_) + "x" +
                      std::to_string(height_) + " context current");
  }
}

void OsMesaContext::release() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

void OsMesaContext::read_rgb(RgbImage& image) {
  glFinish();
  image.width = width_;
  image.height = height_;
  const std::size_t count = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  image.pixels.resize(count * 3);
  const std::uint8_t* from = buffer_.data();
  std::uint8_t* to = image.pixels.data();
  for (std::size_t i = 0; i < count; ++i, from += 4, to += 3) {
    to[0] = from[0];
    to[1] = from[1];
    to[2] = from[2];
  }
}

std::unique_ptr<OffscreenGlContext> make_offscreen_gl_context(int width, int height) {
  return std::make_unique<OsMesaContext>(width, height);
}

}  // namespace wmr
