#pragma once
/// render/view3d.hpp — a shaded 3-D picture (the seed 001 Figure 3 kind): iso-surfaces, the aircraft
/// and the ground from a camera placed by azimuth, elevation and distance around a target point, with
/// a title and a caption.
#include <array>
#include <string>
#include <vector>

#include "render/canvas.hpp"
#include "render/image.hpp"
#include "render/isosurface.hpp"

namespace gyro::render {

struct ViewObject {
  Mesh mesh;
  Rgba colour{200, 200, 200, 255};
};

struct ViewLines {
  std::vector<std::array<float, 3>> endpoints;  // pairs
  Rgba colour{0, 0, 0, 255};
  double width = 1.0;
};

struct ViewStyle {
  int width = 1280, height = 720;
  std::string title, caption;
  std::array<double, 3> target{0, 0, 0};
  double azimuth_deg = 225.0;   // direction from the target to the eye, from +x towards +y
  double elevation_deg = 25.0;  // above the horizontal
  double distance_m = 30.0;
  double fov_y_deg = 35.0;
  Rgba background{245, 247, 250, 255};
};

/// The camera the style describes (the eye on a sphere around the target, z up).
Camera3D view_camera(const ViewStyle& style);

Image render_view(const std::vector<ViewObject>& objects, const std::vector<ViewLines>& lines,
                  const ViewStyle& style);

}  // namespace gyro::render
