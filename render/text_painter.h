#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string_view>

#include "render/rgb_image.h"

namespace wmr {

using Rgb8 = std::array<std::uint8_t, 3>;

/// Draws anti-aliased text and translucent panels into an RgbImage on the CPU, with
/// DejaVu Sans Mono (Debian fonts-dejavu-core) found through fontconfig and rendered
/// by FreeType. Glyphs are cached; drawing is deterministic for one font file.
/// Not thread safe: one painter per thread.
class TextPainter {
 public:
  /// Throws RenderError when no monospace font can be found or opened.
  explicit TextPainter(int pixel_height);
  ~TextPainter();
  TextPainter(const TextPainter&) = delete;
  TextPainter& operator=(const TextPainter&) = delete;

  /// Draws `text` (ASCII) with its top-left corner at (x, y) [px]; clipped to the image.
  void draw(RgbImage& image, int x, int y, std::string_view text, Rgb8 colour);
  int text_width(std::string_view text) const;  // [px]
  int line_height() const;                      // [px]

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Blends `colour` over the rectangle [x, x + w) x [y, y + h) with opacity `alpha`
/// in [0, 1]; clipped to the image.
void fill_rect(RgbImage& image, int x, int y, int w, int h, Rgb8 colour, double alpha);

}  // namespace wmr
