#pragma once
/// render/canvas.hpp — a 2-D drawing surface in OpenGL on Mesa's off-screen renderer (OSMesa: no
/// display, no X server). Coordinates are pixels from the top-left corner, x right, y down; a pixel's
/// centre is at (i + ½, j + ½). One process-wide GL context is bound to whichever canvas draws (single
/// thread).
#include <string>
#include <vector>

#include "render/field2d.hpp"
#include "render/image.hpp"
#include "render/isosurface.hpp"

namespace gyro::render {

/// The ink of axes, ticks and labels on plots and slice views (near-black, softer on screen).
inline constexpr Rgba kInk{30, 30, 30, 255};

enum class Align { Left, Centre, Right };

/// A perspective camera (world coordinates, metres).
struct Camera3D {
  std::array<double, 3> eye{10, 10, 10}, target{0, 0, 0}, up{0, 0, 1};
  double fov_y_deg = 35.0;
  double near_m = 0.1, far_m = 1000.0;
};

class Canvas {
 public:
  /// Throws core::ConfigError when OSMesa cannot make a context (the message says which library).
  Canvas(int width, int height, Rgba background = {255, 255, 255, 255});
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  /// `img` with its top-left pixel at (x, y), pixel for pixel (no filtering), alpha-blended.
  void blit(int x, int y, const Image& img);
  void fill_rect(double x0, double y0, double x1, double y1, Rgba c);
  void fill_polygon(const std::vector<Point2>& pts, Rgba c);               // convex
  void lines(const std::vector<Point2>& endpoints, Rgba c, double width);  // pairs of points
  void polyline(const std::vector<Point2>& pts, Rgba c, double width, bool closed = false);
  void rect_outline(double x0, double y0, double x1, double y1, Rgba c, double width);
  /// Later drawing only inside the rectangle (until unclip).
  void clip(int x0, int y0, int x1, int y1);
  void unclip();
  /// Text with its baseline at y; `align` places x at its left end, centre or right end.
  void text(double x, double y, const std::string& utf8, int pixel_size, Rgba c, Align align = Align::Left);
  /// Text turned 90° anticlockwise (reading upwards), centred on (x, y) — vertical axis labels.
  void text_vertical(double x, double y, const std::string& utf8, int pixel_size, Rgba c);
  /// Width in pixels the text takes.
  static int text_width(const std::string& utf8, int pixel_size);

  /// 3-D drawing from here until end_3d(): perspective from `camera`, depth test, one white light
  /// from over the camera's left shoulder plus ambient light, both faces lit.
  void begin_3d(const Camera3D& camera);
  void mesh(const Mesh& m, Rgba colour);
  void lines_3d(const std::vector<std::array<float, 3>>& endpoints, Rgba colour, double width);
  /// Back to pixel coordinates (text, 2-D overlays drawn on top).
  void end_3d();

  /// What has been drawn (waits for GL to finish).
  Image image() const;

 private:
  void activate() const;  // binds the shared context to this canvas's buffer and pixel projection
  void textured_quad(double x, double y, int w, int h, const std::vector<std::uint8_t>& rgba);
  int width_, height_;
  mutable std::vector<std::uint8_t> buffer_;  // GL's colour buffer, bottom row first
};

}  // namespace gyro::render
