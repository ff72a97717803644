#include "render/png_writer.h"

#include <png.h>

#include <cstring>

#include "render/render_error.h"
#include "sim/io/atomic_file.h"

namespace wmr {

std::string encode_png(const RgbImage& image) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  png.flags = PNG_IMAGE_FLAG_FAST;
  png_alloc_size_t size = 0;
  const png_int_32 stride = image.width * 3;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.pixels.data(), stride, nullptr)) {
    throw RenderError(std::string("libpng: cannot encode a frame (") + png.message + ")");
  }
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.pixels.data(), stride,
                                 nullptr)) {
    throw RenderError(std::string("libpng: cannot encode a frame (") + png.message + ")");
  }
  bytes.resize(size);
  return bytes;
}

void write_png_atomically(const std::filesystem::path& path, const RgbImage& image) {
  write_file_atomically(path, encode_png(image));
}

RgbImage read_png(const std::filesystem::path& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.string().c_str())) {
    throw RenderError(path.string() + ": cannot read the PNG (" + png.message + ")");
  }
  png.format = PNG_FORMAT_RGB;
  RgbImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.pixels.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr)) {
    throw RenderError(path.string() + ": cannot read the PNG (" + png.message + ")");
  }
  return image;
}

}  // namespace wmr
