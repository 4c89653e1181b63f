#include "scenarios/flight_frames.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/format.hpp"
#include "render/slice_view.hpp"
#include "render/view3d.hpp"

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
  if (field == "q") return {"Q (1/s²)", render::ColorMapKind::CoolWarm};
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
        else if (field == "q")
          f.values[p] = fp.q[p];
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
      if (const auto r = spec.ranges.find(field); r != spec.ranges.end())
        st.min = r->second.first, st.max = r->second.second;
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

namespace {
std::vector<float> field_values(const FlowVolume& v, const std::string& field) {
  if (field == "vorticity") return v.vorticity;
  if (field == "q") return v.q;
  if (field == "cp") return v.cp;
  if (field == "ux" || field == "uy" || field == "uz") return v.u[std::size_t(field[1] - 'x')];
  std::vector<float> out(v.u[0].size());
  for (std::size_t p = 0; p < out.size(); ++p)
    out[p] = std::sqrt(v.u[0][p] * v.u[0][p] + v.u[1][p] * v.u[1][p] + v.u[2][p] * v.u[2][p]);
  return out;
}

/// ½ of the 99.5th percentile of the finite values (of |f| for signed fields but Q, whose vortex cores
/// are its positive values): a level that shows the strong structures whatever the flow's scale.
double automatic_level(std::vector<float> values, const std::string& field) {
  const bool absolute = field == "ux" || field == "uy" || field == "uz" || field == "cp";
  std::vector<float> finite;
  for (float x : values)
    if (std::isfinite(x)) finite.push_back(absolute ? std::abs(x) : x);
  if (finite.empty()) return 0.0;
  const std::size_t at = std::min(finite.size() - 1, std::size_t(0.995 * double(finite.size())));
  std::nth_element(finite.begin(), finite.begin() + std::ptrdiff_t(at), finite.end());
  return 0.5 * double(finite[at]);
}

render::Mesh quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  render::Mesh m;
  const Vec3 n = (b - a).cross(d - a).normalized();
  for (const Vec3* p : {&a, &b, &c, &a, &c, &d}) {
    m.positions.push_back({float(p->x()), float(p->y()), float(p->z())});
    m.normals.push_back({float(n.x()), float(n.y()), float(n.z())});
  }
  return m;
}
}  // namespace

std::map<std::string, double> write_views(const FrameSpec& spec, const FlowVolume& v, const FrameScene& scene,
                                          double requested_t, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const render::ScalarField3D& g = v.shape;
  const double x1 = g.x0 + (g.nx - 1) * g.dx, y1 = g.y0 + (g.ny - 1) * g.dx;

  // the fuselage, the runway with a 5 m grid, the discs' rims
  render::ScalarField3D body = g;
  body.values = v.body;
  std::vector<render::ViewObject> fixed{{render::isosurface(body, 0.5), {110, 110, 115, 255}}};
  fixed.push_back({quad(Vec3(g.x0, g.y0, 0), Vec3(x1, g.y0, 0), Vec3(x1, y1, 0), Vec3(g.x0, y1, 0)),
                   {196, 186, 166, 255}});
  render::ViewLines grid{{}, {150, 140, 125, 255}, 1.0};
  const float lift = float(0.01 * g.dx);  // just above the runway, against depth fighting
  for (double x = std::ceil(g.x0 / 5) * 5; x <= x1; x += 5)
    grid.endpoints.insert(grid.endpoints.end(), {{float(x), float(g.y0), lift}, {float(x), float(y1), lift}});
  for (double y = std::ceil(g.y0 / 5) * 5; y <= y1; y += 5)
    grid.endpoints.insert(grid.endpoints.end(), {{float(g.x0), float(y), lift}, {float(x1), float(y), lift}});
  render::ViewLines rims{{}, {20, 20, 20, 255}, 2.0};
  for (const DiscOutline& d : scene.discs)
    for (int k = 0; k < 72; ++k) {
      const double t0 = 2 * std::numbers::pi * k / 72, t1 = 2 * std::numbers::pi * (k + 1) / 72;
      for (double t : {t0, t1}) {
        const Vec3 p = d.centre + std::cos(t) * d.e1 + std::sin(t) * d.e2;
        rims.endpoints.push_back({float(p.x()), float(p.y()), float(p.z())});
      }
    }

  render::ViewStyle st;
  st.width = spec.width_px, st.height = spec.height_px;
  st.target = {scene.hub_m.x(), scene.hub_m.y(), scene.hub_m.z()};
  st.azimuth_deg = spec.view_azimuth_deg, st.elevation_deg = spec.view_elevation_deg;
  st.distance_m = spec.view_distance_r * scene.rotor_radius_m;
  std::map<std::string, double> levels;
  for (const std::string& field : spec.view_fields) {
    render::ScalarField3D f = g;
    f.values = field_values(v, field);
    const auto it = spec.iso_levels.find(field);
    const double level = it != spec.iso_levels.end() ? it->second : automatic_level(f.values, field);
    levels[field] = level;
    std::vector<render::ViewObject> objects = fixed;
    objects.push_back({render::isosurface(f, level), {70, 150, 200, 255}});
    const std::string unit = field == "vorticity" ? " 1/s"
                             : field == "q"       ? " 1/s²"
                             : field == "cp"      ? ""
                                                  : " m/s";
    const std::string symbol = field == "speed"       ? "|u|"
                               : field == "vorticity" ? "|ω|"
                               : field == "q"         ? "Q"
                               : field == "cp"        ? "C_p"
                                                      : std::string("u_") + field[1];
    st.title = core::fmt("{} — t = {:.2f} s", scene.scenario, scene.time_s);
    st.caption = core::fmt("iso-surface {} = {:.4g}{} ({} triangles); runway grid 5 m", symbol, level, unit,
                           objects.back().mesh.triangles());
    render::write_png(dir / core::fmt("{}_3d_t{:.2f}.png", field, requested_t),
                      render::render_view(objects, {grid, rims}, st));
  }
  return levels;
}

}  // namespace gyro::scenarios
