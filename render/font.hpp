#pragma once
/// render/font.hpp — text as an alpha bitmap through FreeType, in DejaVu Sans (Debian's
/// fonts-dejavu-core) unless GYRO_FONT names another TrueType file.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace gyro::render {

struct TextBitmap {
  int width = 0, height = 0;
  int baseline = 0;                 // rows from the top of the bitmap to the baseline
  std::vector<std::uint8_t> alpha;  // coverage 0…255, row 0 at the top
};

class Font {
 public:
  /// Opens a TrueType/OpenType file; throws core::ConfigError naming it when FreeType cannot.
  explicit Font(const std::string& file);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// The UTF-8 text on one line at `pixel_size` (the em height in pixels).
  TextBitmap render(const std::string& utf8, int pixel_size) const;

 private:
  struct Glyph {
    int left = 0, top = 0, advance = 0, width = 0, rows = 0;
    std::vector<std::uint8_t> coverage;
  };
  const Glyph& glyph(char32_t code, int pixel_size) const;

  struct FreeType;
  std::unique_ptr<FreeType> ft_;
  mutable std::map<std::pair<int, char32_t>, Glyph> cache_;
};

/// The process-wide default font, opened on first use.
const Font& default_font();

}  // namespace gyro::render
