#include "lbm/bodies.hpp"

#include <cmath>

namespace gyro::lbm {

bool BoxShape::contains(const Point3& p) const {
  return p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1] && p[2] >= lo[2] && p[2] <= hi[2];
}

bool SphereShape::contains(const Point3& p) const {
  const double dx = p[0] - centre[0], dy = p[1] - centre[1], dz = p[2] - centre[2];
  return dx * dx + dy * dy + dz * dz <= radius * radius;
}

bool CylinderShape::contains(const Point3& p) const {
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const double a[3] = {axis[0] / n, axis[1] / n, axis[2] / n};
  const double d[3] = {p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]};
  const double along = d[0] * a[0] + d[1] * a[1] + d[2] * a[2];
  if (std::abs(along) > 0.5 * length) return false;
  const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - along * along;
  return r2 <= radius * radius;
}

bool EllipsoidShape::contains(const Point3& p) const {
  double s = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double t = (p[a] - centre[a]) / semi_axes[a];
    s += t * t;
  }
  return s <= 1.0;
}

}  // namespace gyro::lbm
