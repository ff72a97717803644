#pragma once

#include <filesystem>
#include <string>

#include "sim/world/terrain_config.h"

namespace wmr {

/// The heights of a grey-level image (PNG, 8 or 16 bits; a colour image counts by its
/// luminance): black is 0, white `max_height` [m], linearly between. One sample per pixel;
/// the image's top row is the grid's largest y (north up, as a map is drawn), its left
/// column the smallest x. Throws std::runtime_error with the reason for a file that cannot
/// be decoded, an image smaller than 2 x 2 or larger than kMaxHeightMapSide on a side.
HeightGrid read_height_map(const std::filesystem::path& file, double max_height);

inline constexpr int kMaxHeightMapSide = 4096;  // [px]

}  // namespace wmr
