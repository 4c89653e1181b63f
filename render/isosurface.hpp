#pragma once
/// render/isosurface.hpp — the surface f = level of a 3-D field as triangles, by marching tetrahedra
/// (the marching-cubes family: each grid cube is cut into six tetrahedra around its main diagonal,
/// which tile neighbouring cubes consistently and have no ambiguous cases, so no case table is
/// needed; Doi & Koide, IEICE Trans. E74, 1991). Vertices lie on the grid edges by linear
/// interpolation; normals come from the field's gradient, pointing towards lower values.
#include <array>
#include <cstdint>
#include <vector>

namespace gyro::render {

/// Values at (x0 + i·dx, y0 + j·dx, z0 + k·dx), i fastest; NaN where there is no value.
struct ScalarField3D {
  int nx = 0, ny = 0, nz = 0;
  double x0 = 0, y0 = 0, z0 = 0, dx = 1;
  std::vector<float> values;
  float operator()(int i, int j, int k) const { return values[(std::size_t(k) * ny + j) * nx + i]; }
};

struct Mesh {
  std::vector<std::array<float, 3>> positions;  // three per triangle (a triangle soup)
  std::vector<std::array<float, 3>> normals;    // unit, one per position
  std::size_t triangles() const { return positions.size() / 3; }
};

/// Tetrahedra with a NaN corner give no triangle.
Mesh isosurface(const ScalarField3D& f, double level);

}  // namespace gyro::render
