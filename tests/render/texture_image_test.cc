// Tests render/texture_image.h: PNG and JPEG files decode to RGBA texels in file order,
// and files that cannot be opened or decoded are RenderErrors naming them.
#include "render/texture_image.h"

#include <gtest/gtest.h>

#include <regex>

#include "render/render_error.h"
#include "tests/render/render_test_files.h"

namespace wmr {
namespace {

using testing::quadrant_image;
using testing::TestImage;

class TextureImageTest : public testing::ScratchFolderTest {};

// The texel at column x, row y (0, 0 at the top left).
const std::uint8_t* texel(const TextureImage& image, int x, int y) {
  return image.rgba.data() +
         4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
              static_cast<std::size_t>(x));
}

TEST_F(TextureImageTest, RgbPngDecodesToOpaqueTexelsTopRowFirst) {
  testing::write_png_file(
      dir_ / "quadrants.png",
      quadrant_image(4, {{{200, 30, 40}, {20, 190, 50}, {10, 60, 210}, {230, 220, 0}}}));
  const TextureImage image = load_texture_image(dir_ / "quadrants.png");
  ASSERT_EQ(image.width, 4);
  ASSERT_EQ(image.height, 4);
  ASSERT_EQ(image.rgba.size(), 4u * 4u * 4u);
  // PNG is lossless: every texel exact, alpha 255.
  const std::uint8_t* top_left = texel(image, 0, 0);
  const std::uint8_t* bottom_right = texel(image, 3, 3);
  EXPECT_EQ((std::array<int, 4>{top_left[0], top_left[1], top_left[2], top_left[3]}),
            (std::array<int, 4>{200, 30, 40, 255}));
  EXPECT_EQ(
      (std::array<int, 4>{bottom_right[0], bottom_right[1], bottom_right[2], bottom_right[3]}),
      (std::array<int, 4>{230, 220, 0, 255}));
  EXPECT_EQ(texel(image, 3, 0)[1], 190);  // top right
  EXPECT_EQ(texel(image, 0, 3)[2], 210);  // bottom left
}

TEST_F(TextureImageTest, GreyAndRgbaPngsKeepTheirValuesAndAlpha) {
  testing::write_png_file(dir_ / "grey.png", TestImage{2, 1, 1, {17, 240}});
  const TextureImage grey = load_texture_image(dir_ / "grey.png");
  EXPECT_EQ(std::vector<int>(grey.rgba.begin(), grey.rgba.end()),
            (std::vector<int>{17, 17, 17, 255, 240, 240, 240, 255}));
  testing::write_png_file(dir_ / "rgba.png", TestImage{1, 1, 4, {1, 2, 3, 128}});
  const TextureImage rgba = load_texture_image(dir_ / "rgba.png");
  EXPECT_EQ(std::vector<int>(rgba.rgba.begin(), rgba.rgba.end()), (std::vector<int>{1, 2, 3, 128}));
}

TEST_F(TextureImageTest, JpegDecodesWithinItsCompressionError) {
  // Quality 95 on flat 8 x 8 blocks: measured at most 1 off per channel away from the
  // block edges; 12 allows for another libjpeg-compatible encoder.
  testing::write_jpeg_file(
      dir_ / "quadrants.jpg",
      quadrant_image(32, {{{200, 30, 40}, {20, 190, 50}, {10, 60, 210}, {230, 220, 0}}}));
  const TextureImage image = load_texture_image(dir_ / "quadrants.jpg");
  ASSERT_EQ(image.width, 32);
  ASSERT_EQ(image.height, 32);
  const auto expect_near = [&](int x, int y, std::array<int, 3> colour) {
    const std::uint8_t* t = texel(image, x, y);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(t[k], colour[static_cast<std::size_t>(k)], 12) << "texel " << x << ", " << y;
    }
    EXPECT_EQ(t[3], 255);
  };
  expect_near(4, 4, {200, 30, 40});
  expect_near(27, 4, {20, 190, 50});
  expect_near(4, 27, {10, 60, 210});
  expect_near(27, 27, {230, 220, 0});
}

TEST_F(TextureImageTest, MissingFileIsARenderErrorNamingIt) {
  const std::string file = (dir_ / "missing.png").string();
  try {
    load_texture_image(file);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ": cannot open the texture image (No such file or directory)");
  }
}

TEST_F(TextureImageTest, BytesThatAreNoImageAreARenderErrorNamingTheFile) {
  testing::write_text(dir_ / "notes.png", "not an image at all");
  const std::string file = (dir_ / "notes.png").string();
  try {
    load_texture_image(file);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_TRUE(std::regex_match(
        e.what(), std::regex(".*/notes\\.png: cannot decode the texture image \\(.+\\)")))
        << e.what();
  }
}

}  // namespace
}  // namespace wmr
