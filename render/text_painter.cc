#include "render/text_painter.h"

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <string>
#include <vector>

#include "render/render_error.h"

namespace wmr {
namespace {

struct Glyph {
  int left{0};     // bitmap offset from the pen [px]
  int top{0};      // bitmap top above the baseline [px]
  int width{0};    // [px]
  int rows{0};     // [px]
  int advance{0};  // [px]
  std::vector<std::uint8_t> coverage;
};

std::string find_font_file() {
  FcConfig* config = FcInitLoadConfigAndFonts();
  FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>("DejaVu Sans Mono:style=Book"));
  FcConfigSubstitute(config, pattern, FcMatchPattern);
  FcDefaultSubstitute(pattern);
  FcResult result = FcResultNoMatch;
  FcPattern* match = FcFontMatch(config, pattern, &result);
  std::string file;
  FcChar8* name = nullptr;
  if (match != nullptr && FcPatternGetString(match, FC_FILE, 0, &name) == FcResultMatch) {
    file = reinterpret_cast<const char*>(name);
  }
  if (match != nullptr) FcPatternDestroy(match);
  FcPatternDestroy(pattern);
  FcConfigDestroy(config);
  return file;
}

}  // namespace

struct TextPainter::Impl {
  FT_Library library{nullptr};
  FT_Face face{nullptr};
  int ascender{0};  // [px]
  int line_height{0};
  std::array<Glyph, 128> glyphs;
};

TextPainter::TextPainter(int pixel_height) : impl_(std::make_unique<Impl>()) {
  const std::string file = find_font_file();
  if (file.empty()) throw RenderError("no font found (install fonts-dejavu-core)");
  if (FT_Init_FreeType(&impl_->library) != 0) throw RenderError("FreeType: cannot initialise");
  if (FT_New_Face(impl_->library, file.c_str(), 0, &impl_->face) != 0) {
    FT_Done_FreeType(impl_->library);
    throw RenderError(file + ": FreeType cannot open the font");
  }
  FT_Set_Pixel_Sizes(impl_->face, 0, static_cast<FT_UInt>(pixel_height));
  impl_->ascender = static_cast<int>(impl_->face->size->metrics.ascender >> 6);
  impl_->line_height = static_cast<int>(impl_->face->size->metrics.height >> 6);
  for (unsigned c = 32; c < 127; ++c) {
    if (FT_Load_Char(impl_->face, c, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot slot = impl_->face->glyph;
    Glyph& g = impl_->glyphs[c];
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.width = static_cast<int>(slot->bitmap.width);
    g.rows = static_cast<int>(slot->bitmap.rows);
    g.advance = static_cast<int>(slot->advance.x >> 6);
    g.coverage.resize(static_cast<std::size_t>(g.width * g.rows));
    for (int r = 0; r < g.rows; ++r) {
      const unsigned char* row = slot->bitmap.buffer + r * slot->bitmap.pitch;
      std::copy(row, row + g.width, g.coverage.begin() + r * g.width);
    }
  }
}

TextPainter::~TextPainter() {
  FT_Done_Face(impl_->face);
  FT_Done_FreeType(impl_->library);
}

int TextPainter::line_height() const { return impl_->line_height; }

int TextPainter::text_width(std::string_view text) const {
  int width = 0;
  for (const char c : text) {
    const auto code = static_cast<unsigned char>(c);
    width += impl_->glyphs[code < 128 ? code : '?'].advance;
  }
  return width;
}

void TextPainter::draw(RgbImage& image, int x, int y, std::string_view text, Rgb8 colour) {
  int pen = x;
  const int baseline = y + impl_->ascender;
  for (const char c : text) {
    const auto code = static_cast<unsigned char>(c);
    const Glyph& g = impl_->glyphs[code < 128 ? code : '?'];
    for (int r = 0; r < g.rows; ++r) {
      const int py = baseline - g.top + r;
      if (py < 0 || py >= image.height) continue;
      for (int col = 0; col < g.width; ++col) {
        const int px = pen + g.left + col;
        if (px < 0 || px >= image.width) continue;
        const int a = g.coverage[static_cast<std::size_t>(r * g.width + col)];
        if (a == 0) continue;
        std::uint8_t* p = image.at(px, py);
        for (int k = 0; k < 3; ++k) {
          p[k] = static_cast<std::uint8_t>(
              (colour[static_cast<std::size_t>(k)] * a + p[k] * (255 - a) + 127) / 255);
        }
      }
    }
    pen += g.advance;
  }
}

void fill_rect(RgbImage& image, int x, int y, int w, int h, Rgb8 colour, double alpha) {
  const int a = static_cast<int>(alpha * 255 + 0.5);
  for (int py = std::max(y, 0); py < std::min(y + h, image.height); ++py) {
    for (int px = std::max(x, 0); px < std::min(x + w, image.width); ++px) {
      std::uint8_t* p = image.at(px, py);
      for (int k = 0; k < 3; ++k) {
        p[k] = static_cast<std::uint8_t>(
            (colour[static_cast<std::size_t>(k)] * a + p[k] * (255 - a) + 127) / 255);
      }
    }
  }
}

}  // namespace wmr
