#include "render/png_writer.h"

#include <libdeflate.h>
#include <png.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "render/render_error.h"
#include "sim/io/atomic_file.h"

namespace wmr {
namespace {

// The Sub filter alone (each byte minus the one three bytes left) turns a frame's flat
// colours and smooth shading into runs of zeros; libdeflate's level 2 packs them about
// 10 % tighter than zlib's level 1 in a little over half its time, and nothing spends
// time on an adaptive filter choice (libpng's default tries all five filters a row).
constexpr int kCompressionLevel = 2;
constexpr unsigned char kFilterSub = 1;

void append_u32(std::string& out, std::uint32_t value) {
  const unsigned char bytes[4] = {
      static_cast<unsigned char>(value >> 24), static_cast<unsigned char>(value >> 16),
      static_cast<unsigned char>(value >> 8), static_cast<unsigned char>(value)};
  out.append(reinterpret_cast<const char*>(bytes), 4);
}

// A chunk (PNG, ISO/IEC 15948 5.3): length, type, data, CRC-32 of type and data. The data
// is already in `out` after an 8-byte gap left for the length and type.
void close_chunk(std::string& out, std::size_t chunk_start, const char (&type)[5]) {
  const std::size_t length = out.size() - chunk_start - 8;
  std::string header;
  append_u32(header, static_cast<std::uint32_t>(length));
  header.append(type, 4);
  out.replace(chunk_start, 8, header);
  const std::uint32_t crc = libdeflate_crc32(0, out.data() + chunk_start + 4, length + 4);
  append_u32(out, crc);
}

struct CompressorDeleter {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

}  // namespace

void encode_png(const RgbImage& image, std::string& bytes) {
  // Per thread, reused from frame to frame: the compressor (~1 MB of tables) and the
  // filtered and packed rows (a fresh megabyte a frame would cost its page faults).
  thread_local std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor(
      libdeflate_alloc_compressor(kCompressionLevel));
  thread_local std::vector<unsigned char> filtered;
  thread_local std::vector<unsigned char> packed;
  if (compressor == nullptr) throw RenderError("libdeflate: cannot encode a frame (out of memory)");

  const std::size_t stride = static_cast<std::size_t>(image.width) * 3;
  filtered.resize((stride + 1) * static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    const unsigned char* row = image.pixels.data() + static_cast<std::size_t>(y) * stride;
    unsigned char* out = filtered.data() + static_cast<std::size_t>(y) * (stride + 1);
    out[0] = kFilterSub;
    std::memcpy(out + 1, row, 3);
    for (std::size_t i = 3; i < stride; ++i) {
      out[1 + i] = static_cast<unsigned char>(row[i] - row[i - 3]);
    }
  }
  const std::size_t bound = libdeflate_zlib_compress_bound(compressor.get(), filtered.size());
  if (packed.size() < bound) packed.resize(bound);
  const std::size_t packed_size = libdeflate_zlib_compress(compressor.get(), filtered.data(),
                                                           filtered.size(), packed.data(), bound);
  if (packed_size == 0) throw RenderError("libdeflate: cannot encode a frame (output too large)");

  static const char kSignature[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
  bytes.assign(kSignature, sizeof kSignature);
  std::size_t chunk = bytes.size();
  bytes.append(8, '\0');
  append_u32(bytes, static_cast<std::uint32_t>(image.width));
  append_u32(bytes, static_cast<std::uint32_t>(image.height));
  // 8-bit RGB, deflate, adaptive filtering (a filter byte per row), no interlace.
  const char kFormat[5] = {8, 2, 0, 0, 0};
  bytes.append(kFormat, sizeof kFormat);
  close_chunk(bytes, chunk, "IHDR");

  chunk = bytes.size();
  bytes.append(8, '\0');
  bytes.append(reinterpret_cast<const char*>(packed.data()), packed_size);
  close_chunk(bytes, chunk, "IDAT");

  chunk = bytes.size();
  bytes.append(8, '\0');
  close_chunk(bytes, chunk, "IEND");
}

std::string encode_png(const RgbImage& image) {
  std::string bytes;
  encode_png(image, bytes);
  return bytes;
}

void write_png_atomically(const std::filesystem::path& path, const RgbImage& image) {
  thread_local std::string bytes;  // its capacity kept from frame to frame
  encode_png(image, bytes);
  write_file_atomically(path, bytes);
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
