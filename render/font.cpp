#include "render/font.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstdlib>

#include "core/error.hpp"

namespace gyro::render {

struct Font::FreeType {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
};

Font::Font(const std::string& file) : ft_(std::make_unique<FreeType>()) {
  if (FT_Init_FreeType(&ft_->library) != 0) throw core::ConfigError("FreeType could not start");
  if (FT_New_Face(ft_->library, file.c_str(), 0, &ft_->face) != 0) {
    FT_Done_FreeType(ft_->library);
    throw core::ConfigError(
        "font " + file +
        ": FreeType cannot open it (install fonts-dejavu-core, or set GYRO_FONT to a .ttf file)");
  }
}

Font::~Font() {
  FT_Done_Face(ft_->face);
  FT_Done_FreeType(ft_->library);
}

namespace {
/// UTF-8 to code points; a malformed byte reads as U+FFFD.
std::u32string decode_utf8(const std::string& s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (extra < 0 || (extra > 0 && i + std::size_t(extra) >= s.size())) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    out.push_back(cp);
    i += std::size_t(extra) + 1;
  }
  return out;
}
}  // namespace

const Font::Glyph& Font::glyph(char32_t code, int pixel_size) const {
  const auto key = std::make_pair(pixel_size, code);
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  Glyph g;
  FT_Set_Pixel_Sizes(ft_->face, 0, FT_UInt(pixel_size));
  if (FT_Load_Char(ft_->face, code, FT_LOAD_RENDER) == 0) {
    const FT_GlyphSlot s = ft_->face->glyph;
    g.left = s->bitmap_left;
    g.top = s->bitmap_top;
    g.advance = int(s->advance.x >> 6);
    g.width = int(s->bitmap.width);
    g.rows = int(s->bitmap.rows);
    g.coverage.resize(std::size_t(g.width) * g.rows);
    for (int r = 0; r < g.rows; ++r)
      std::copy_n(s->bitmap.buffer + r * s->bitmap.pitch, g.width,
                  g.coverage.begin() + std::ptrdiff_t(r) * g.width);
  }
  return cache_.emplace(key, std::move(g)).first->second;
}

TextBitmap Font::render(const std::string& utf8, int pixel_size) const {
  const std::u32string text = decode_utf8(utf8);
  FT_Set_Pixel_Sizes(ft_->face, 0, FT_UInt(pixel_size));
  const int ascender = int(ft_->face->size->metrics.ascender >> 6);
  const int descender = int(-(ft_->face->size->metrics.descender >> 6));
  TextBitmap b;
  b.baseline = ascender;
  b.height = ascender + descender;
  int pen = 0, right = 0;
  for (char32_t c : text) {
    const Glyph& g = glyph(c, pixel_size);
    right = std::max(right, pen + g.left + g.width);
    pen += g.advance;
  }
  b.width = std::max(pen, right);
  b.alpha.assign(std::size_t(b.width) * b.height, 0);
  pen = 0;
  for (char32_t c : text) {
    const Glyph& g = glyph(c, pixel_size);
    for (int r = 0; r < g.rows; ++r) {
      const int y = b.baseline - g.top + r;
      if (y < 0 || y >= b.height) continue;
      for (int col = 0; col < g.width; ++col) {
        const int x = pen + g.left + col;
        if (x < 0 || x >= b.width) continue;
        std::uint8_t& a = b.alpha[std::size_t(y) * b.width + x];
        a = std::max(a, g.coverage[std::size_t(r) * g.width + col]);
      }
    }
    pen += g.advance;
  }
  return b;
}

const Font& default_font() {
  static const Font font([] {
    const char* env = std::getenv("GYRO_FONT");
    return std::string(env && *env ? env : "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
  }());
  return font;
}

}  // namespace gyro::render
