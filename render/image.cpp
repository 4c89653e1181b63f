#include "render/image.hpp"

#include <png.h>

#include <cstdio>
#include <memory>

#include "core/error.hpp"

namespace gyro::render {

Image::Image(int w, int h, Rgba fill) : width(w), height(h), rgba(std::size_t(w) * h * 4) {
  for (std::size_t p = 0; p < std::size_t(w) * h; ++p) {
    rgba[4 * p] = fill.r;
    rgba[4 * p + 1] = fill.g;
    rgba[4 * p + 2] = fill.b;
    rgba[4 * p + 3] = fill.a;
  }
}

Rgba Image::at(int x, int y) const {
  const std::uint8_t* p = &rgba[4 * (std::size_t(y) * width + x)];
  return {p[0], p[1], p[2], p[3]};
}

void Image::set(int x, int y, Rgba c) {
  std::uint8_t* p = &rgba[4 * (std::size_t(y) * width + x)];
  p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = c.a;
}

namespace {
struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

[[noreturn]] void png_failure(const std::filesystem::path& file, const char* what) {
  throw core::ConfigError("PNG " + file.string() + ": " + what);
}
}  // namespace

void write_png(const std::filesystem::path& file, const Image& img) {
  if (img.width <= 0 || img.height <= 0) png_failure(file, "empty image");
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    File fp(std::fopen(tmp.c_str(), "wb"));
    if (!fp) png_failure(file, "cannot open for writing");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
      png_destroy_write_struct(&png, nullptr);
      png_failure(file, "libpng could not start");
    }
    if (setjmp(png_jmpbuf(png))) {  // libpng reports errors by longjmp
      png_destroy_write_struct(&png, &info);
      png_failure(file, "libpng write error");
    }
    png_init_io(png, fp.get());
    png_set_IHDR(png, info, png_uint_32(img.width), png_uint_32(img.height), 8, PNG_COLOR_TYPE_RGB_ALPHA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 3);  // ~3x faster than the default 6 for ~10 % larger files
    png_write_info(png, info);
    for (int y = 0; y < img.height; ++y)
      png_write_row(png, const_cast<png_bytep>(&img.rgba[std::size_t(y) * img.width * 4]));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fflush(fp.get()) != 0) png_failure(file, "write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) png_failure(file, "cannot rename the temporary file into place");
}

Image read_png(const std::filesystem::path& file) {
  File fp(std::fopen(file.c_str(), "rb"));
  if (!fp) png_failure(file, "cannot open");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    png_failure(file, "libpng could not start");
  }
  Image img;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    png_failure(file, "not a readable PNG");
  }
  png_init_io(png, fp.get());
  png_read_info(png, info);
  const int w = int(png_get_image_width(png, info)), h = int(png_get_image_height(png, info));
  const int type = png_get_color_type(png, info);
  if (png_get_bit_depth(png, info) != 8 || (type != PNG_COLOR_TYPE_RGB && type != PNG_COLOR_TYPE_RGB_ALPHA)) {
    png_destroy_read_struct(&png, &info, nullptr);
    png_failure(file, "only 8-bit RGB/RGBA PNG files are read");
  }
  if (type == PNG_COLOR_TYPE_RGB) png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  img = Image(w, h);
  for (int y = 0; y < h; ++y) png_read_row(png, &img.rgba[std::size_t(y) * w * 4], nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return img;
}

}  // namespace gyro::render
