#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace wmr {

/// A decoded texture: 8-bit RGBA, four bytes per texel, rows top to bottom (the order
/// of image files; texture coordinate t = 0 is the top row).
struct TextureImage {
  int width{0};                    // [texels]
  int height{0};                   // [texels]
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes
};

/// Reads a PNG, JPEG, BMP, TGA or GIF file (stb_image: every PNG colour type and bit
/// depth, baseline and progressive JPEG) and converts it to RGBA. Throws RenderError
/// naming the file when it cannot be opened or decoded.
TextureImage load_texture_image(const std::filesystem::path& file);

/// The same from the bytes of such a file (a mesh's embedded texture); `name` says
/// where they came from in the error message.
TextureImage decode_texture_image(const std::uint8_t* bytes, std::size_t size,
                                  const std::string& name);

}  // namespace wmr
