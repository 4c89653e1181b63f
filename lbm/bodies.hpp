#pragma once
/// lbm/bodies.hpp — voxelized solid bodies: a cell is solid when its centre lies inside the shape
/// (staircase geometry; the half-way bounce-back wall sits half a link outside the solid cells).
/// Coordinates are lattice units, cell centres at integers.
#include <array>
#include <functional>

#include "lbm/solver.hpp"

namespace gyro::lbm {

using Point3 = std::array<double, 3>;

struct BoxShape {
  Point3 lo, hi;  // axis-aligned
  bool contains(const Point3& p) const;
};
struct SphereShape {
  Point3 centre;
  double radius;
  bool contains(const Point3& p) const;
};
struct CylinderShape {
  Point3 centre;
  Point3 axis;  // need not be unit
  double radius;
  double length;  // total, centred on `centre`
  bool contains(const Point3& p) const;
};
struct EllipsoidShape {
  Point3 centre;
  Point3 semi_axes;  // along x, y, z
  bool contains(const Point3& p) const;
};

/// Mark the cells inside `inside` solid with `material`; returns the number of cells marked.
/// Commit the geometry afterwards (Solver::commit_geometry, or the next step does it).
template <class S>
long voxelize(S& solver, const std::function<bool(const Point3&)>& inside, int material) {
  const auto& g = solver.grid();
  long count = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        if (inside({double(i), double(j), double(k)})) {
          solver.set_solid(i, j, k, material);
          ++count;
        }
  return count;
}

template <class S, class Shape>
long voxelize(S& solver, const Shape& shape, int material) {
  return voxelize(solver,
                  std::function<bool(const Point3&)>([&](const Point3& p) { return shape.contains(p); }),
                  material);
}

}  // namespace gyro::lbm
