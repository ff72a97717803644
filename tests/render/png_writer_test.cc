// Tests render/png_writer.h: what encode_png writes, libpng (an independent decoder,
// which checks every chunk's CRC-32 and the zlib stream's Adler-32) reads back to the
// same pixels, for sizes and contents that stress the Sub filter and the compressor.
#include "render/png_writer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace wmr {
namespace {

RgbImage image_of(int width, int height, std::uint32_t seed, bool noise) {
  RgbImage image;
  image.width = width;
  image.height = height;
  const auto w = static_cast<std::size_t>(width);
  image.pixels.resize(w * static_cast<std::size_t>(height) * 3);
  std::mt19937 random(seed);  // the bytes only need to differ, not to match elsewhere
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    // Noise does not compress (the packed stream is at its bound); a gradient with a
    // few flat runs is what frames look like.
    image.pixels[i] =
        noise ? static_cast<unsigned char>(random())
              : static_cast<unsigned char>((i / 3 % w) * 255 / w + (i % 3) * 40 + (i / 3 / w) % 7);
  }
  return image;
}

RgbImage round_trip(const RgbImage& image, const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("wmrsim_png_writer_" + name + "_" +
                     std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".png");
  {
    std::ofstream file(path, std::ios::binary);
    file << encode_png(image);
  }
  RgbImage decoded = read_png(path);
  std::filesystem::remove(path);
  return decoded;
}

TEST(PngWriter, DecodesToTheSamePixelsAtEverySizeAndContent) {
  const struct {
    int width, height;
    bool noise;
  } cases[] = {{1, 1, false},  {1, 1, true},      {2, 3, true},     {3, 2, false},
               {641, 7, true}, {640, 480, false}, {640, 480, true}, {1920, 2, true}};
  for (const auto& c : cases) {
    const std::string name = std::to_string(c.width) + "x" + std::to_string(c.height) +
                             (c.noise ? "_noise" : "_gradient");
    const RgbImage image =
        image_of(c.width, c.height, 7u + static_cast<std::uint32_t>(c.width), c.noise);
    const RgbImage decoded = round_trip(image, name);
    EXPECT_EQ(decoded.width, c.width) << name;
    EXPECT_EQ(decoded.height, c.height) << name;
    EXPECT_TRUE(decoded.pixels == image.pixels) << name;
  }
}

TEST(PngWriter, AReusedBufferGivesTheBytesOfAFreshOne) {
  // The frames loop encodes into one string: what a larger, earlier frame left there
  // must not reach the next file.
  std::string reused;
  encode_png(image_of(640, 480, 1, true), reused);
  const RgbImage small = image_of(5, 4, 2, false);
  encode_png(small, reused);
  EXPECT_EQ(reused, encode_png(small));
}

TEST(PngWriter, WritesTheHeaderOfAn8BitRgbImage) {
  const std::string png = encode_png(image_of(300, 200, 3, false));
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(8, 8), std::string("\0\0\0\x0dIHDR", 8));  // 13 bytes of IHDR
  // Width 300 = 0x12c, height 200 = 0xc8, big-endian; bit depth 8, colour type 2 (RGB).
  EXPECT_EQ(png.substr(16, 10), std::string("\0\0\x01\x2c\0\0\0\xc8\x08\x02", 10));
  EXPECT_EQ(png.substr(png.size() - 12), std::string("\0\0\0\0IEND\xae\x42\x60\x82", 12));
}

}  // namespace
}  // namespace wmr
