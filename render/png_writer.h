#pragma once

#include <filesystem>
#include <string>

#include "render/rgb_image.h"

namespace wmr {

/// `image` as PNG bytes (8-bit RGB) in `bytes` (replaced; its capacity reused). Fast
/// compression (libdeflate level 2, Sub filter): frames are written at video rates.
/// Throws RenderError when libdeflate fails.
void encode_png(const RgbImage& image, std::string& bytes);
std::string encode_png(const RgbImage& image);

/// Writes `image` as a PNG file atomically (temporary name, then rename). Throws
/// OutputError naming the path when it cannot be written.
void write_png_atomically(const std::filesystem::path& path, const RgbImage& image);

/// Reads an 8-bit RGB or RGBA PNG into an RgbImage (alpha dropped), for tests and
/// tools. Throws RenderError naming the file when it cannot be read.
RgbImage read_png(const std::filesystem::path& path);

}  // namespace wmr
