#include "scenarios/flight_frames.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/format.hpp"
#include "render/slice_view.hpp"

namespace gyro::scenarios {

PlaneAxes plane_axes(const std::string& plane) {
  if (plane == "xz") return {1, 0, 2};
  if (plane == "xy") return {2, 0, 1};
  if (plane == "yz") return {0, 1, 2};
  throw core::ConfigError("frame plane '" + plane + "': allowed xz, xy, yz");
}

namespace {
const char* axis_name(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }

std::string axis_label(int a) {
  return a == 0   ? "x ahead of the c.g. (m)"
         : a == 1 ? "y left of the c.g. (m)"
                  : "height above the runway (m)";
}

struct FieldLook {
  std::string quantity;
  render::ColorMapKind map;
};

FieldLook look(const std::string& field, bool ground) {
  const std::string rel = ground ? "" : ", aircraft frame";
  if (field == "speed") return {"|u| (m/s" + rel + ")", render::ColorMapKind::Viridis};
  if (field == "vorticity") return {"|ω| (1/s)", render::ColorMapKind::Viridis};
  if (field == "cp") return {"C_p (on tip speed)", render::ColorMapKind::CoolWarm};
  const int axis = field == "ux" ? 0 : field == "uy" ? 1 : 2;
  return {std::string("u_") + axis_name(axis) + " (m/s" + rel + ")", render::ColorMapKind::CoolWarm};
}
/// The plane without the rows under the runway (no flow, no body), but the top one of them: the
/// lattice keeps solid ground layers that would fill a third of the picture.
FlowPlane crop_ground(const FlowPlane& fp) {
  const int na = fp.shape.nx, nb = fp.shape.ny;
  int first = 0;
  for (; first < nb - 2; ++first) {
    bool any = false;
    for (int ia = 0; ia < na && !any; ++ia) {
      const std::size_t p = std::size_t(first) * na + ia;
      any = !std::isnan(fp.u[p]) || fp.body[p] > 0;
    }
    if (any) break;
  }
  first = std::max(0, first - 1);
  if (first == 0) return fp;
  FlowPlane c = fp;
  c.shape.ny = nb - first;
  c.shape.y0 += first * fp.shape.dx;
  const auto drop = std::ptrdiff_t(first) * na;
  for (auto* v : {&c.u, &c.v, &c.w, &c.vorticity, &c.cp, &c.body}) v->erase(v->begin(), v->begin() + drop);
  return c;
}
}  // namespace

double write_frames(const FrameSpec& spec, const std::vector<FlowPlane>& planes, const FrameScene& scene,
                    double requested_t, const std::filesystem::path& dir) {
  const auto t0 = std::chrono::steady_clock::now();
  std::filesystem::create_directories(dir);
  for (const FlowPlane& full : planes) {
    const PlaneAxes pa = plane_axes(full.plane);
    const FlowPlane fp = pa.b == 2 ? crop_ground(full) : full;
    const std::size_t count = fp.u.size();

    // overlays: the fuselage's cut outline, the discs, the runway
    std::vector<render::Overlay> overlays;
    {
      render::ScalarField2D body = fp.shape;
      body.values = fp.body;
      render::Overlay o;
      o.colour = {0, 0, 0, 255};
      o.width = 2.0;
      o.segments = true;
      for (const auto& [p, q] : render::contour_segments(body, 0.5)) o.points.insert(o.points.end(), {p, q});
      if (!o.points.empty()) overlays.push_back(std::move(o));
    }
    const std::size_t first_disc = overlays.size();
    for (const DiscOutline& d : scene.discs) {
      render::Overlay o;
      o.width = 2.5;
      o.closed = true;
      for (int k = 0; k < 72; ++k) {
        const double th = 2 * std::numbers::pi * k / 72;
        const Vec3 p = d.centre + std::cos(th) * d.e1 + std::sin(th) * d.e2;
        o.points.push_back({p[pa.a], p[pa.b]});
      }
      overlays.push_back(std::move(o));
    }
    if (pa.b == 2)
      overlays.push_back(
          {{{fp.shape.x0, 0.0}, {fp.shape.x_max(), 0.0}}, {110, 70, 30, 255}, 3.0, false, false});

    for (const std::string& field : spec.fields) {
      render::ScalarField2D f = fp.shape;
      f.values.resize(count);
      for (std::size_t p = 0; p < count; ++p) {
        if (field == "speed")
          f.values[p] = std::sqrt(fp.u[p] * fp.u[p] + fp.v[p] * fp.v[p] + fp.w[p] * fp.w[p]);
        else if (field == "vorticity")
          f.values[p] = fp.vorticity[p];
        else if (field == "cp")
          f.values[p] = fp.cp[p];
        else {
          const int axis = field == "ux" ? 0 : field == "uy" ? 1 : 2;
          f.values[p] = axis == pa.a ? fp.u[p] : axis == pa.b ? fp.v[p] : fp.w[p];
        }
      }
      const FieldLook lk = look(field, spec.ground_velocity);
      render::SliceStyle st;
      st.width = spec.width_px, st.height = spec.height_px;
      st.title = core::fmt("{} — t = {:.2f} s — plane {} through the rotor hub", scene.scenario, scene.time_s,
                           fp.plane);
      st.quantity = lk.quantity;
      st.colormap = lk.map;
      st.x_label = axis_label(pa.a);
      st.y_label = axis_label(pa.b);
      st.contour_levels = spec.contour_levels;
      // light lines on the dark sequential map, dark ones on the diverging map's light centre
      const bool dark_map = lk.map == render::ColorMapKind::Viridis;
      st.contour_colour = dark_map ? render::Rgba{255, 255, 255, 150} : render::Rgba{40, 40, 40, 120};
      for (std::size_t k = first_disc; k < first_disc + scene.discs.size(); ++k)
        overlays[k].colour = dark_map ? render::Rgba{255, 255, 255, 230} : render::Rgba{20, 20, 20, 230};
      if (field == "speed" && spec.speed_max_m_s) st.min = 0.0, st.max = *spec.speed_max_m_s;
      render::ArrowField arrows;
      if (spec.arrows) {
        arrows.u = fp.shape, arrows.v = fp.shape;
        arrows.u.values = fp.u, arrows.v.values = fp.v;
      }
      const render::Image img = render::render_slice(f, st, overlays, spec.arrows ? &arrows : nullptr);
      render::write_png(dir / core::fmt("{}_{}_t{:.2f}.png", field, fp.plane, requested_t), img);
    }
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace gyro::scenarios
