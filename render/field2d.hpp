#pragma once
/// render/field2d.hpp — a scalar field on a uniform 2-D grid of points, as render draws it: value (i, j)
/// sits at (x0 + i·dx, y0 + j·dx), i fastest. NaN marks a point with no flow (inside a body, the ground).
#include <algorithm>
#include <cmath>
#include <vector>

namespace gyro::render {

struct Point2 {
  double x = 0, y = 0;
};

struct ScalarField2D {
  int nx = 0, ny = 0;
  double x0 = 0, y0 = 0, dx = 1;
  std::vector<float> values;

  float operator()(int i, int j) const { return values[std::size_t(j) * nx + i]; }
  double x_max() const { return x0 + (nx - 1) * dx; }
  double y_max() const { return y0 + (ny - 1) * dx; }
  /// Bilinear value at (x, y) over the corners that hold a value (weights renormalised); NaN outside
  /// the grid or where the nearest point is NaN, so that a no-flow region ends midway between its
  /// points and the flow's, where its iso-line at ½ runs.
  double at(double x, double y) const {
    const double fi = (x - x0) / dx, fj = (y - y0) / dx;
    if (nx < 2 || ny < 2 || !(fi >= 0 && fj >= 0 && fi <= nx - 1 && fj <= ny - 1)) return NAN;
    const int i = std::min(int(fi), nx - 2), j = std::min(int(fj), ny - 2);
    const double a = fi - i, b = fj - j;
    if (std::isnan((*this)(a < 0.5 ? i : i + 1, b < 0.5 ? j : j + 1))) return NAN;
    const double w[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
    const float v[4] = {(*this)(i, j), (*this)(i + 1, j), (*this)(i, j + 1), (*this)(i + 1, j + 1)};
    double sum = 0, weight = 0;
    for (int c = 0; c < 4; ++c)
      if (!std::isnan(v[c])) sum += w[c] * v[c], weight += w[c];
    return sum / weight;
  }
};

}  // namespace gyro::render
