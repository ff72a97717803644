#include "render/png_writer.h"

#include <png.h>

#include <csetjmp>
#include <cstring>

#include "render/render_error.h"
#include "sim/io/atomic_file.h"

namespace wmr {
namespace {

// zlib level 1 with the Sub filter alone (each byte minus the one three bytes left):
// a frame's flat colours and smooth shading become runs of zeros that level 1 packs
// nearly as tight as libpng's default, at a fraction of the time of its adaptive
// filter choice, which tries all five filters on every row.
constexpr int kCompressionLevel = 1;
constexpr int kFilters = PNG_FILTER_SUB;

void append_to_string(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))
      ->append(reinterpret_cast<const char*>(data), length);
}

void flush_nothing(png_structp) {}

[[noreturn]] void throw_png_error(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

void ignore_png_warning(png_structp, png_const_charp) {}

}  // namespace

std::string encode_png(const RgbImage& image) {
  std::string error;
  std::string bytes;
  bytes.reserve(image.pixels.size() / 4);
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, throw_png_error, ignore_png_warning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw RenderError("libpng: cannot encode a frame (out of memory)");
  }
  if (setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_write_struct(&png, &info);
    throw RenderError("libpng: cannot encode a frame (" + error + ")");
  }
  png_set_write_fn(png, &bytes, append_to_string, flush_nothing);
  png_set_compression_level(png, kCompressionLevel);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, kFilters);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::size_t stride = static_cast<std::size_t>(image.width) * 3;
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, image.pixels.data() + static_cast<std::size_t>(y) * stride);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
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
