#pragma once

#include <cstdint>
#include <vector>

#include "render/gl_context.h"

namespace wmr {

/// OffscreenGlContext on Mesa's OSMesa (software llvmpipe, no display needed). The
/// colour buffer is client memory, so read_rgb() is a copy, not a GPU readback.
/// llvmpipe's thread count follows the LP_NUM_THREADS environment variable.
class OsMesaContext final : public OffscreenGlContext {
 public:
  /// Creates a 24-bit-depth RGBA context and makes it current. Throws RenderError
  /// naming the size when OSMesa refuses (REQUIRES: width, height > 0).
  OsMesaContext(int width, int height);
  ~OsMesaContext() override;
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }
  void make_current() override;
  void release() override;
  void read_rgb(RgbImage& image) override;

 private:
  int width_;
  int height_;
  void* context_{nullptr};            // OSMesaContext, kept opaque to keep GL headers out
  std::vector<std::uint8_t> buffer_;  // RGBA colour buffer, top row first
};

}  // namespace wmr
