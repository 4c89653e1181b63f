#pragma once
/// render/image.hpp — an 8-bit RGBA image, rows top to bottom, and its PNG file (libpng).
#include <cstdint>
#include <filesystem>
#include <vector>

namespace gyro::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // 4 bytes per pixel, row 0 at the top

  Image() = default;
  Image(int w, int h, Rgba fill = {255, 255, 255, 255});
  Rgba at(int x, int y) const;
  void set(int x, int y, Rgba c);
};

/// Writes `img` as an 8-bit RGBA PNG, through a temporary file renamed into place (a reader never
/// sees half a picture). Throws core::ConfigError naming the file on failure.
void write_png(const std::filesystem::path& file, const Image& img);
/// Reads an 8-bit RGB or RGBA PNG (tests, golden images). Throws core::ConfigError on failure.
Image read_png(const std::filesystem::path& file);

}  // namespace gyro::render
