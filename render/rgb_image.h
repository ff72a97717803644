#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wmr {

/// An 8-bit sRGB image, three bytes per pixel, rows top to bottom (the order of PNG
/// files and video frames, the opposite of OpenGL's).
struct RgbImage {
  int width{0};                      // [px]
  int height{0};                     // [px]
  std::vector<std::uint8_t> pixels;  // width * height * 3 bytes

  /// The pixel at column x, row y (0, 0 is the top-left corner). REQUIRES: inside.
  std::uint8_t* at(int x, int y) {
    return pixels.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                            static_cast<std::size_t>(x)) *
                               3;
  }
  const std::uint8_t* at(int x, int y) const { return const_cast<RgbImage*>(this)->at(x, y); }
};

}  // namespace wmr
