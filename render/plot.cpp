#include "render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/error.hpp"
#include "render/canvas.hpp"

namespace gyro::render {
namespace {
constexpr Rgba kGrid{225, 225, 225, 255};

int font_size(const PlotStyle& st) { return std::max(10, int(std::lround(st.height / 42.0))); }

void finite_range(const std::vector<double>& v, double& lo, double& hi) {
  for (double a : v)
    if (std::isfinite(a)) lo = std::min(lo, a), hi = std::max(hi, a);
}

void widen(double& lo, double& hi, double pad) {
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (!(hi > lo)) {
    const double m = std::max(std::abs(lo) * 0.05, 0.5);
    lo -= m, hi += m;
    return;
  }
  const double d = (hi - lo) * pad;
  lo -= d, hi += d;
}
}  // namespace

Rgba palette(std::size_t k) {
  static constexpr Rgba p[] = {{31, 119, 180, 255},  {255, 127, 14, 255},  {44, 160, 44, 255},
                               {214, 39, 40, 255},   {148, 103, 189, 255}, {140, 86, 75, 255},
                               {227, 119, 194, 255}, {127, 127, 127, 255}, {188, 189, 34, 255},
                               {23, 190, 207, 255}};
  return p[k % std::size(p)];
}

std::vector<PanelLayout> plot_layout(const std::vector<Panel>& panels, const PlotStyle& st) {
  if (panels.empty()) throw core::ConfigError("plot: no panel to draw");
  const int fp = font_size(st);
  const int cols = std::clamp(st.columns, 1, int(panels.size()));
  const int rows = (int(panels.size()) + cols - 1) / cols;
  double x_lo = INFINITY, x_hi = -INFINITY;
  bool markers = false;
  for (const Panel& p : panels)
    for (const Series& s : p.series) finite_range(s.x, x_lo, x_hi), markers = markers || s.markers;
  if (!std::isfinite(x_lo)) x_lo = 0, x_hi = 1;
  if (!(x_hi > x_lo))
    widen(x_lo, x_hi, 0.0);
  else if (markers)
    widen(x_lo, x_hi, 0.03);  // a marker at the data's end would sit half outside the frame
  if (x_lo > 0 && x_lo < 0.05 * (x_hi - x_lo)) x_lo = 0;  // a history starting one step after 0

  const int top = int(3.0 * fp), bottom = int(1.2 * fp);
  const double cell_w = double(st.width) / cols, cell_h = double(st.height - top - bottom) / rows;
  std::vector<PanelLayout> out;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    PanelLayout L;
    const int r = int(k) / cols, c = int(k) % cols;
    double lo = INFINITY, hi = -INFINITY;
    for (const Series& s : panels[k].series) finite_range(s.y, lo, hi);
    widen(lo, hi, 0.05);
    L.y_min = panels[k].y_min.value_or(lo);
    L.y_max = panels[k].y_max.value_or(hi);
    if (!(L.y_max > L.y_min)) L.y_max = L.y_min + 1;
    L.x_min = x_lo, L.x_max = x_hi;
    const int left = int(4.2 * fp), right = int(1.0 * fp), ptop = int(0.6 * fp), pbottom = int(3.2 * fp);
    L.x0 = int(c * cell_w) + left;
    L.y0 = top + int(r * cell_h) + ptop;
    L.w = int(cell_w) - left - right;
    L.h = int(cell_h) - ptop - pbottom;
    if (L.w < 20 || L.h < 20) throw core::ConfigError("plot: the picture is too small for its panels");
    L.x_ticks = nice_ticks(L.x_min, L.x_max, std::clamp(L.w / (4 * fp), 4, 10));
    L.y_ticks = nice_ticks(L.y_min, L.y_max, std::clamp(L.h / (3 * fp), 3, 8));
    out.push_back(L);
  }
  return out;
}

Image render_plot(const std::vector<Panel>& panels, const PlotStyle& st) {
  const auto layout = plot_layout(panels, st);
  const int fp = font_size(st);
  Canvas c(st.width, st.height);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const PanelLayout& L = layout[k];
    const Panel& p = panels[k];
    std::vector<Point2> grid, ticks;
    for (double v : L.x_ticks.values) {
      const double px = L.to_pixel(v, L.y_min).x;
      grid.push_back({px, double(L.y0)});
      grid.push_back({px, double(L.y0 + L.h)});
      ticks.push_back({px, double(L.y0 + L.h)});
      ticks.push_back({px, L.y0 + L.h + 0.35 * fp});
      c.text(px, L.y0 + L.h + 1.45 * fp, tick_label(v, L.x_ticks.step), fp, kInk, Align::Centre);
    }
    for (double v : L.y_ticks.values) {
      const double py = L.to_pixel(L.x_min, v).y;
      grid.push_back({double(L.x0), py});
      grid.push_back({double(L.x0 + L.w), py});
      ticks.push_back({double(L.x0), py});
      ticks.push_back({L.x0 - 0.35 * fp, py});
      c.text(L.x0 - 0.55 * fp, py + 0.35 * fp, tick_label(v, L.y_ticks.step), fp, kInk, Align::Right);
    }
    c.lines(grid, kGrid, 1.0);
    c.clip(L.x0, L.y0, L.x0 + L.w + 1, L.y0 + L.h + 1);
    for (std::size_t s = 0; s < p.series.size(); ++s) {
      const Series& se = p.series[s];
      const Rgba col = se.colour.value_or(palette(s));
      std::vector<Point2> pts;
      for (std::size_t i = 0; i < std::min(se.x.size(), se.y.size()); ++i) {
        if (!std::isfinite(se.x[i]) || !std::isfinite(se.y[i])) {  // a gap
          if (pts.size() > 1) c.polyline(pts, col, 2.0);
          pts.clear();
          continue;
        }
        pts.push_back(L.to_pixel(se.x[i], se.y[i]));
        if (se.markers) {
          const Point2 q = pts.back();
          const double m = 0.3 * fp;
          c.fill_rect(q.x - m, q.y - m, q.x + m, q.y + m, col);
        }
      }
      if (pts.size() > 1) c.polyline(pts, col, 2.0);
    }
    c.unclip();
    c.rect_outline(L.x0, L.y0, L.x0 + L.w, L.y0 + L.h, kInk, 1.0);
    c.lines(ticks, kInk, 1.0);
    c.text(L.x0 + 0.5 * L.w, L.y0 + L.h + 2.75 * fp, st.x_label, fp, kInk, Align::Centre);
    c.text_vertical(L.x0 - 3.5 * fp, L.y0 + 0.5 * L.h, p.y_label, fp, kInk);
    if (p.series.size() > 1) {  // legend, in the corner of the panel that covers the fewest data points
      int wmax = 0;
      for (const Series& se : p.series) wmax = std::max(wmax, Canvas::text_width(se.name, fp));
      const double bw = wmax + 2.8 * fp, bh = (0.5 + 1.3 * double(p.series.size())) * fp, m = 0.3 * fp;
      double bx = 0, by = 0;
      std::size_t fewest = SIZE_MAX;
      for (int corner = 0; corner < 4; ++corner) {
        const double x = corner % 2 ? L.x0 + m : L.x0 + L.w - m - bw;
        const double y = corner / 2 ? L.y0 + L.h - m - bh : L.y0 + m;
        std::size_t covered = 0;
        for (const Series& se : p.series)
          for (std::size_t i = 0; i < std::min(se.x.size(), se.y.size()); ++i) {
            const Point2 q = L.to_pixel(se.x[i], se.y[i]);
            covered += q.x >= x && q.x <= x + bw && q.y >= y && q.y <= y + bh;
          }
        if (covered < fewest) fewest = covered, bx = x, by = y;
      }
      c.fill_rect(bx, by, bx + bw, by + bh, {255, 255, 255, 210});
      double y = by + 1.3 * fp;
      for (std::size_t s = 0; s < p.series.size(); ++s, y += 1.3 * fp) {
        c.lines({{bx + 0.4 * fp, y - 0.35 * fp}, {bx + 2.0 * fp, y - 0.35 * fp}},
                p.series[s].colour.value_or(palette(s)), 2.5);
        c.text(bx + 2.4 * fp, y, p.series[s].name, fp, kInk);
      }
    }
  }
  c.text(0.5 * st.width, 1.8 * fp, st.title, int(1.15 * fp), kInk, Align::Centre);
  return c.image();
}

}  // namespace gyro::render
