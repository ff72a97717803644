#include "render/texture_image.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>

#include "render/render_error.h"

// Header-only decoder; static so that it cannot clash with a copy another library
// (assimp ships one) links in.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO  // files are read here, so that open errors carry errno
#define STBI_FAILURE_USERMSG
#include <stb/stb_image.h>

namespace wmr {

TextureImage decode_texture_image(const std::uint8_t* bytes, std::size_t size,
                                  const std::string& name) {
  if (size == 0 || size > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw RenderError(name + ": cannot decode the texture image (" + std::to_string(size) +
                      " bytes)");
  }
  int width = 0, height = 0, channels = 0;
  const std::unique_ptr<stbi_uc, decltype(&stbi_image_free)> texels(
      stbi_load_from_memory(bytes, static_cast<int>(size), &width, &height, &channels, 4),
      &stbi_image_free);
  if (!texels) {
    throw RenderError(name + ": cannot decode the texture image (" + stbi_failure_reason() + ")");
  }
  TextureImage image;
  image.width = width;
  image.height = height;
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
  image.rgba.assign(texels.get(), texels.get() + count);
  return image;
}

TextureImage load_texture_image(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file)) {
    if (in) errno = EISDIR;
    throw RenderError(file.string() + ": cannot open the texture image (" + std::strerror(errno) +
                      ")");
  }
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  return decode_texture_image(bytes.data(), bytes.size(), file.string());
}

}  // namespace wmr
