#pragma once
/// lbm/bodies.hpp — voxelized solid bodies: a cell is solid when its centre lies inside the shape
/// (the wall itself sits on the true surface by interpolated bounce-back, or half-way, see WallPlacement).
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

/// How the wall of a voxelized body is placed: on its true surface (interpolated bounce-back, second
/// order on curved walls) or half a link outside the solid cells (staircase, first order).
enum class WallPlacement { Surface, HalfWay };

/// Mark the cells inside `inside` solid with `material`; returns the number of cells marked.
/// Commit the geometry afterwards (Solver::commit_geometry, or the next step does it).
template <class S>
long voxelize(S& solver, const std::function<bool(const Point3&)>& inside, int material,
              WallPlacement wall = WallPlacement::Surface) {
  const auto& g = solver.grid();
  long count = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        if (inside({double(i), double(j), double(k)})) {
          solver.set_solid(i, j, k, material);
          ++count;
        }
  if (wall == WallPlacement::Surface) solver.set_surface(material, inside);
  return count;
}

template <class S, class Shape>
long voxelize(S& solver, const Shape& shape, int material, WallPlacement wall = WallPlacement::Surface) {
  return voxelize(solver,
                  std::function<bool(const Point3&)>([shape](const Point3& p) { return shape.contains(p); }),
                  material, wall);
}

}  // namespace gyro::lbm
