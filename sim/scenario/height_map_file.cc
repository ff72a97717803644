#include "sim/scenario/height_map_file.h"

#include <limits>
#include <memory>
#include <stdexcept>

#include "sim/io/text_file.h"

// Header-only decoder; static so that it cannot clash with another library's copy.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO  // the file is read by read_text_file, which sizes and checks it
#define STBI_FAILURE_USERMSG
#include <stb/stb_image.h>

namespace wmr {

HeightGrid read_height_map(const std::filesystem::path& file, double max_height) {
  const std::string bytes = read_text_file(file);
  if (bytes.empty() || bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::runtime_error("cannot decode the image (" + std::to_string(bytes.size()) +
                             " bytes)");
  }
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int size = static_cast<int>(bytes.size());
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(data, size, &width, &height, &channels)) {
    throw std::runtime_error(std::string("cannot decode the image (") + stbi_failure_reason() +
                             ")");
  }
  if (width < 2 || height < 2 || width > kMaxHeightMapSide || height > kMaxHeightMapSide) {
    throw std::runtime_error("image is " + std::to_string(width) + " x " + std::to_string(height) +
                             " px, expected 2 to " + std::to_string(kMaxHeightMapSide) +
                             " px a side");
  }
  // 16 bits for every input (8-bit grey g becomes 257 g), one grey channel.
  const std::unique_ptr<stbi_us, decltype(&stbi_image_free)> grey(
      stbi_load_16_from_memory(data, size, &width, &height, &channels, 1), &stbi_image_free);
  if (!grey) {
    throw std::runtime_error(std::string("cannot decode the image (") + stbi_failure_reason() +
                             ")");
  }
  HeightGrid grid;
  grid.columns = static_cast<std::size_t>(width);
  grid.rows = static_cast<std::size_t>(height);
  grid.height.resize(grid.columns * grid.rows);
  for (std::size_t row = 0; row < grid.rows; ++row) {
    const std::size_t image_row = grid.rows - 1 - row;  // the image's top row is north
    for (std::size_t column = 0; column < grid.columns; ++column) {
      grid.height[row * grid.columns + column] =
          max_height * grey.get()[image_row * grid.columns + column] / 65535.0;
    }
  }
  return grid;
}

}  // namespace wmr
