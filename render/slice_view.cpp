#include "render/slice_view.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "render/canvas.hpp"

namespace gyro::render {
namespace {

int widest_label(const Ticks& t, int px) {
  int w = 0;
  for (double v : t.values) w = std::max(w, Canvas::text_width(tick_label(v, t.step), px));
  return w;
}
}  // namespace

Point2 SliceLayout::to_pixel(Point2 w) const {
  return {plot_x0 + (w.x - x_min) * pixels_per_unit, plot_y0 + (y_max - w.y) * pixels_per_unit};
}

Point2 SliceLayout::to_world(Point2 p) const {
  return {x_min + (p.x - plot_x0) / pixels_per_unit, y_max - (p.y - plot_y0) / pixels_per_unit};
}

double SliceLayout::bar_pixel_y(double value) const {
  return bar_y0 + (vmax - value) / (vmax - vmin) * bar_h;
}

SliceLayout slice_layout(const ScalarField2D& f, const SliceStyle& st) {
  if (f.nx < 2 || f.ny < 2 || f.values.size() != std::size_t(f.nx) * f.ny || !(f.dx > 0))
    throw core::ConfigError("slice picture: the field needs at least 2 x 2 points and dx > 0");
  SliceLayout L;
  L.font_px = std::max(10, int(std::lround(st.height / 40.0)));
  const int fp = L.font_px;
  L.x_min = f.x0, L.x_max = f.x_max(), L.y_min = f.y0, L.y_max = f.y_max();

  // value range
  double lo = INFINITY, hi = -INFINITY;
  for (float v : f.values)
    if (std::isfinite(v)) lo = std::min(lo, double(v)), hi = std::max(hi, double(v));
  if (!std::isfinite(lo)) lo = 0, hi = 1;  // no fluid point at all
  if (st.colormap == ColorMapKind::CoolWarm && !st.min && !st.max) {
    const double m = std::max(std::abs(lo), std::abs(hi));
    lo = -m, hi = m;
  }
  L.vmin = st.min.value_or(lo);
  L.vmax = st.max.value_or(hi);
  if (!(L.vmax > L.vmin)) {  // a constant field: a unit-wide range around it
    L.vmin -= 0.5;
    L.vmax = L.vmin + 1.0;
  }
  L.bar_ticks = nice_ticks(L.vmin, L.vmax, 6);
  for (int k = 1; k <= st.contour_levels; ++k)
    L.contour_levels.push_back(L.vmin + k * (L.vmax - L.vmin) / (st.contour_levels + 1));

  // margins: title above; x ticks and label below; y ticks and label left; the colour bar right
  const int top = int(3.4 * fp), bottom = int(3.4 * fp);
  L.y_ticks = nice_ticks(L.y_min, L.y_max, std::clamp((st.height - top - bottom) / (3 * fp), 3, 10));
  const int left = widest_label(L.y_ticks, fp) + int(3.0 * fp);
  const int bar_w = int(1.2 * fp);
  const int right = int(1.5 * fp) + bar_w + widest_label(L.bar_ticks, fp) + int(1.6 * fp);
  const double avail_w = st.width - left - right, avail_h = st.height - top - bottom;
  if (avail_w < 20 || avail_h < 20)
    throw core::ConfigError("slice picture: " + std::to_string(st.width) + "x" + std::to_string(st.height) +
                            " pixels leave no room for the plot");
  const double lx = L.x_max - L.x_min, ly = L.y_max - L.y_min;
  L.pixels_per_unit = std::min(avail_w / lx, avail_h / ly);
  L.plot_w = int(std::floor(lx * L.pixels_per_unit));
  L.plot_h = int(std::floor(ly * L.pixels_per_unit));
  L.plot_x0 = left + int((avail_w - L.plot_w) / 2);
  L.plot_y0 = top + int((avail_h - L.plot_h) / 2);
  L.bar_x0 = L.plot_x0 + L.plot_w + int(1.5 * fp);
  L.bar_y0 = L.plot_y0;
  L.bar_w = bar_w;
  L.bar_h = L.plot_h;
  L.x_ticks = nice_ticks(L.x_min, L.x_max, std::clamp(L.plot_w / (5 * fp), 3, 12));
  return L;
}

Image render_slice(const ScalarField2D& f, const SliceStyle& st, const std::vector<Overlay>& overlays,
                   const ArrowField* arrows) {
  const SliceLayout L = slice_layout(f, st);
  const int fp = L.font_px;
  Canvas c(st.width, st.height);

  // the field, one bilinear sample per pixel centre
  Image field(L.plot_w, L.plot_h);
  const double span = L.vmax - L.vmin;
#pragma omp parallel for schedule(static)
  for (int j = 0; j < L.plot_h; ++j)
    for (int i = 0; i < L.plot_w; ++i) {
      const Point2 w = L.to_world({L.plot_x0 + i + 0.5, L.plot_y0 + j + 0.5});
      const double v = f.at(w.x, w.y);
      field.set(i, j, std::isnan(v) ? st.no_flow : map_color(st.colormap, (v - L.vmin) / span));
    }
  c.blit(L.plot_x0, L.plot_y0, field);

  c.clip(L.plot_x0, L.plot_y0, L.plot_x0 + L.plot_w, L.plot_y0 + L.plot_h);
  std::vector<Point2> pts;
  for (double level : L.contour_levels)
    for (const Segment& s : contour_segments(f, level)) {
      pts.push_back(L.to_pixel(s.first));
      pts.push_back(L.to_pixel(s.second));
    }
  if (!pts.empty()) c.lines(pts, st.contour_colour, 1.0);

  if (arrows) {
    const double step = std::max(L.x_max - L.x_min, L.y_max - L.y_min) / std::max(arrows->arrows_across, 2);
    struct A {
      Point2 base;
      double u, v;
    };
    std::vector<A> as;
    double umax = 0;
    for (double y = L.y_min + 0.5 * step; y < L.y_max; y += step)
      for (double x = L.x_min + 0.5 * step; x < L.x_max; x += step) {
        const double u = arrows->u.at(x, y), v = arrows->v.at(x, y);
        if (std::isnan(u) || std::isnan(v)) continue;
        as.push_back({{x, y}, u, v});
        umax = std::max(umax, std::hypot(u, v));
      }
    if (umax > 0) {
      std::vector<Point2> shafts;
      const Rgba ink{0, 0, 0, 190};
      for (const A& a : as) {
        const double len = 0.9 * step * std::hypot(a.u, a.v) / umax;  // the fastest arrow spans 0.9 step
        if (len < 0.05 * step) continue;
        const Point2 p0 = L.to_pixel(a.base);
        const Point2 p1 =
            L.to_pixel({a.base.x + 0.9 * step * a.u / umax, a.base.y + 0.9 * step * a.v / umax});
        shafts.push_back(p0);
        shafts.push_back(p1);
        const double dxp = p1.x - p0.x, dyp = p1.y - p0.y, n = std::hypot(dxp, dyp);
        const double hx = dxp / n, hy = dyp / n, h = std::min(0.35 * n, 0.45 * fp);
        c.fill_polygon({p1,
                        {p1.x - h * hx - 0.5 * h * hy, p1.y - h * hy + 0.5 * h * hx},
                        {p1.x - h * hx + 0.5 * h * hy, p1.y - h * hy - 0.5 * h * hx}},
                       ink);
      }
      c.lines(shafts, ink, 1.2);
    }
  }

  for (const Overlay& o : overlays) {
    std::vector<Point2> p;
    for (const Point2& w : o.points) p.push_back(L.to_pixel(w));
    if (o.segments)
      c.lines(p, o.colour, o.width);
    else
      c.polyline(p, o.colour, o.width, o.closed);
  }
  c.unclip();

  // axes
  c.rect_outline(L.plot_x0, L.plot_y0, L.plot_x0 + L.plot_w, L.plot_y0 + L.plot_h, kInk, 1.0);
  std::vector<Point2> ticks;
  const double tl = 0.4 * fp;
  for (double v : L.x_ticks.values) {
    const double px = L.to_pixel({v, L.y_min}).x;
    ticks.push_back({px, double(L.plot_y0 + L.plot_h)});
    ticks.push_back({px, L.plot_y0 + L.plot_h + tl});
    c.text(px, L.plot_y0 + L.plot_h + tl + 1.05 * fp, tick_label(v, L.x_ticks.step), fp, kInk, Align::Centre);
  }
  int y_label_w = 0;
  for (double v : L.y_ticks.values) {
    const double py = L.to_pixel({L.x_min, v}).y;
    ticks.push_back({double(L.plot_x0), py});
    ticks.push_back({L.plot_x0 - tl, py});
    const std::string s = tick_label(v, L.y_ticks.step);
    y_label_w = std::max(y_label_w, Canvas::text_width(s, fp));
    c.text(L.plot_x0 - tl - 0.3 * fp, py + 0.35 * fp, s, fp, kInk, Align::Right);
  }
  c.text(L.plot_x0 + 0.5 * L.plot_w, L.plot_y0 + L.plot_h + tl + 2.4 * fp, st.x_label, fp, kInk,
         Align::Centre);
  c.text_vertical(L.plot_x0 - tl - 0.3 * fp - y_label_w - 0.9 * fp, L.plot_y0 + 0.5 * L.plot_h, st.y_label,
                  fp, kInk);

  // colour bar: one row per pixel at the value of its centre
  Image bar(L.bar_w, L.bar_h);
  for (int r = 0; r < L.bar_h; ++r) {
    const Rgba col = map_color(st.colormap, 1.0 - (r + 0.5) / L.bar_h);
    for (int i = 0; i < L.bar_w; ++i) bar.set(i, r, col);
  }
  c.blit(L.bar_x0, L.bar_y0, bar);
  c.rect_outline(L.bar_x0, L.bar_y0, L.bar_x0 + L.bar_w, L.bar_y0 + L.bar_h, kInk, 1.0);
  for (double v : L.bar_ticks.values) {
    const double py = L.bar_pixel_y(v);
    ticks.push_back({double(L.bar_x0 + L.bar_w), py});
    ticks.push_back({L.bar_x0 + L.bar_w + tl, py});
    c.text(L.bar_x0 + L.bar_w + tl + 0.3 * fp, py + 0.35 * fp, tick_label(v, L.bar_ticks.step), fp, kInk);
  }
  c.lines(ticks, kInk, 1.0);
  c.text(L.bar_x0 + 0.5 * L.bar_w, L.bar_y0 - 0.7 * fp, st.quantity, fp, kInk, Align::Centre);
  c.text(0.5 * st.width, 1.6 * fp, st.title, int(1.15 * fp), kInk, Align::Centre);
  return c.image();
}

}  // namespace gyro::render
