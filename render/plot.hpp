#pragma once
/// render/plot.hpp — line plots as PNG: panels of time histories (height, speeds, rotor rpm, thrusts)
/// sharing one x axis, and sweep results (ground run against the swept control).
#include <optional>
#include <string>
#include <vector>

#include "render/field2d.hpp"
#include "render/image.hpp"
#include "render/ticks.hpp"

namespace gyro::render {

struct Series {
  std::string name;  // in the legend (panels with more than one series)
  std::vector<double> x, y;
  std::optional<Rgba> colour;  // unset: the next of the palette
  bool markers = false;        // a dot at every point (sweeps: few points)
};

struct Panel {
  std::string y_label;
  std::vector<Series> series;
  std::optional<double> y_min, y_max;  // unset: the data's, padded 5 %
};

struct PlotStyle {
  int width = 1280, height = 720;
  std::string title, x_label;
  int columns = 2;
};

/// Where panel k sits and how it maps data to pixels.
struct PanelLayout {
  int x0 = 0, y0 = 0, w = 0, h = 0;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  Ticks x_ticks, y_ticks;
  Point2 to_pixel(double x, double y) const {
    return {x0 + (x - x_min) / (x_max - x_min) * w, y0 + (y_max - y) / (y_max - y_min) * h};
  }
};

std::vector<PanelLayout> plot_layout(const std::vector<Panel>& panels, const PlotStyle& style);
Image render_plot(const std::vector<Panel>& panels, const PlotStyle& style);

/// The palette's k-th colour (matplotlib's "tab10" order).
Rgba palette(std::size_t k);

}  // namespace gyro::render
