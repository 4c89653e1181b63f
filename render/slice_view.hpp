#pragma once
/// render/slice_view.hpp — one contour picture of a plane of the flow (the seed's Figures 13–15): the
/// field in a colour map, iso-lines, overlays (the body's cut outline, discs as lines, the ground),
/// optional velocity arrows, axes in metres, a labelled colour bar and a title.
#include <optional>
#include <string>
#include <vector>

#include "render/colormap.hpp"
#include "render/contours.hpp"
#include "render/field2d.hpp"
#include "render/image.hpp"
#include "render/ticks.hpp"

namespace gyro::render {

struct SliceStyle {
  int width = 1280, height = 720;
  std::string title;     // e.g. "classic_takeoff — t = 2.00 s"
  std::string quantity;  // colour-bar label with its unit, e.g. "|u| (m/s)"
  std::string x_label = "x (m)", y_label = "z (m)";
  ColorMapKind colormap = ColorMapKind::Viridis;
  std::optional<double> min, max;  // fixed range; unset: the data's (symmetric about 0 for CoolWarm)
  int contour_levels = 8;          // iso-lines equally spaced inside the range; 0: none
  Rgba contour_colour{255, 255, 255, 150};
  Rgba no_flow{150, 150, 150, 255};  // points with no fluid (NaN)
};

struct Overlay {
  std::vector<Point2> points;  // world coordinates (the field's)
  Rgba colour{0, 0, 0, 255};
  double width = 2.0;
  bool closed = false;
  bool segments = false;  // points in pairs, each pair a separate segment (e.g. an iso-line's pieces)
};

/// In-plane velocity for arrows: u along x, v along y, at the field's points.
struct ArrowField {
  ScalarField2D u, v;
  int arrows_across = 32;  // about this many arrows along the longer side
};

/// Where everything sits in the picture, so that callers and tests can map world points to pixels.
struct SliceLayout {
  int plot_x0 = 0, plot_y0 = 0, plot_w = 0, plot_h = 0;  // the field's rectangle in pixels
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;     // its world extent
  double pixels_per_unit = 1;
  int bar_x0 = 0, bar_y0 = 0, bar_w = 0, bar_h = 0;  // the colour bar (top = bar_y0 = vmax)
  double vmin = 0, vmax = 1;
  Ticks bar_ticks, x_ticks, y_ticks;
  std::vector<double> contour_levels;
  int font_px = 16;

  Point2 to_pixel(Point2 world) const;
  Point2 to_world(Point2 pixel) const;
  double bar_pixel_y(double value) const;  // the colour bar's row (continuous) for a value
};

SliceLayout slice_layout(const ScalarField2D& f, const SliceStyle& style);

Image render_slice(const ScalarField2D& f, const SliceStyle& style, const std::vector<Overlay>& overlays = {},
                   const ArrowField* arrows = nullptr);

}  // namespace gyro::render
