#pragma once

#include <memory>

#include "render/rgb_image.h"

namespace wmr {

/// An off-screen OpenGL context (compatibility profile, GL 1.5 calls at least) with an
/// RGBA colour buffer and a depth buffer of a fixed size. Everything the renderer
/// needs from a platform goes through this interface, so that an EGL surfaceless
/// backend can replace OSMesa (removed from Mesa in 25.1) without touching the scene.
///
/// Thread safety: a context is current on at most one thread at a time; call
/// make_current() on the thread that issues GL calls, release() before another
/// thread takes it over.
class OffscreenGlContext {
 public:
  virtual ~OffscreenGlContext() = default;

  virtual int width() const = 0;   // [px]
  virtual int height() const = 0;  // [px]

  /// Makes the context current on the calling thread. Throws RenderError on failure.
  virtual void make_current() = 0;
  /// Detaches the context from the calling thread.
  virtual void release() = 0;

  /// Waits for the GL commands issued so far and copies the colour buffer into
  /// `image` (resized as needed), top row first. REQUIRES: current on this thread.
  virtual void read_rgb(RgbImage& image) = 0;
};

/// The default backend (OSMesa), current on the calling thread. Throws RenderError
/// when no context of `width` x `height` pixels can be created.
std::unique_ptr<OffscreenGlContext> make_offscreen_gl_context(int width, int height);

}  // namespace wmr
