#include "render/view3d.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gyro::render {

Camera3D view_camera(const ViewStyle& st) {
  const double az = st.azimuth_deg * std::numbers::pi / 180.0,
               el = st.elevation_deg * std::numbers::pi / 180.0;
  Camera3D c;
  c.target = st.target;
  c.eye = {st.target[0] + st.distance_m * std::cos(el) * std::cos(az),
           st.target[1] + st.distance_m * std::cos(el) * std::sin(az),
           st.target[2] + st.distance_m * std::sin(el)};
  c.fov_y_deg = st.fov_y_deg;
  c.near_m = std::max(1e-3, 0.02 * st.distance_m);
  c.far_m = 20.0 * st.distance_m;
  return c;
}

Image render_view(const std::vector<ViewObject>& objects, const std::vector<ViewLines>& lines,
                  const ViewStyle& st) {
  Canvas c(st.width, st.height, st.background);
  c.begin_3d(view_camera(st));
  for (const ViewObject& o : objects) c.mesh(o.mesh, o.colour);
  for (const ViewLines& l : lines) c.lines_3d(l.endpoints, l.colour, l.width);
  c.end_3d();
  const int fp = std::max(10, int(std::lround(st.height / 40.0)));
  const Rgba ink{30, 30, 30, 255};
  c.text(0.5 * st.width, 1.6 * fp, st.title, int(1.15 * fp), ink, Align::Centre);
  if (!st.caption.empty()) c.text(0.8 * fp, st.height - 0.8 * fp, st.caption, fp, ink);
  return c.image();
}

}  // namespace gyro::render
