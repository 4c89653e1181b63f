// tests/lbm/bodies_test.cpp ↔ lbm/bodies.hpp, momentum exchange in lbm/readout.hpp
#include "lbm/bodies.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "test_support.hpp"

using namespace gyro;
using namespace gyro::lbm;

namespace {
SolverConfig box(int n) {
  SolverConfig c;
  c.extent = {n, n, n};
  c.tau = 0.8;
  return c;
}
}  // namespace

// Voxel counts approach the shape volumes (staircase error ∝ surface/volume, a few % at r = 8).
TEST(Voxelize, ShapeVolumes) {
  {
    Solver<D3Q19> s(box(24));
    const long n = voxelize(s, SphereShape{{11.5, 11.5, 11.5}, 8.0}, 1);
    EXPECT_NEAR(double(n) / (4.0 / 3.0 * std::numbers::pi * 512.0), 1.0, 0.03);
  }
  {
    Solver<D3Q19> s(box(24));
    const long n = voxelize(s, CylinderShape{{11.5, 11.5, 11.5}, {0, 0, 1}, 6.0, 10.0}, 1);
    EXPECT_NEAR(double(n) / (std::numbers::pi * 36.0 * 10.0), 1.0, 0.04);
  }
  {
    Solver<D3Q19> s(box(24));
    EXPECT_EQ(voxelize(s, BoxShape{{2, 3, 4}, {5, 9, 6}}, 1), 4L * 7L * 3L);  // cell centres inclusive
  }
  {
    Solver<D3Q19> s(box(24));
    const long n = voxelize(s, EllipsoidShape{{11.5, 11.5, 11.5}, {9, 6, 4}}, 1);
    EXPECT_NEAR(double(n) / (4.0 / 3.0 * std::numbers::pi * 9 * 6 * 4), 1.0, 0.04);
  }
}

// Momentum balance: in a periodic box driven by a uniform force density g, at steady state the only
// thing holding the fluid back is the body, so the body's drag equals g times the fluid cell count
// (the global momentum equation; exact for momentum exchange at steady state).
TEST(MomentumExchange, DragBalancesTheDrivingForce) {
  SolverConfig c = box(20);
  Solver<D3Q19> s(c);
  const long solid = voxelize(s, SphereShape{{9.5, 9.5, 9.5}, 4.5}, 1);
  s.commit_geometry();
  const double g = 2e-6;
  s.set_uniform_force({g, 0, 0});
  s.run(6000);
  const auto loads = s.body_loads(1, {9.5, 9.5, 9.5});
  const double expect = g * double(s.grid().n_cells - solid);
  EXPECT_NEAR(loads.force[0] / expect, 1.0, 0.01);
  EXPECT_NEAR(loads.force[1] / expect, 0.0, 0.01);  // symmetric body: no side force
  EXPECT_NEAR(loads.force[2] / expect, 0.0, 0.01);
  // and no moment about the centre of a symmetric body
  EXPECT_NEAR(loads.moment[1] / (expect * 4.5), 0.0, 0.01);
}

// A body at rest in fluid at rest feels nothing.
TEST(MomentumExchange, NoFlowNoForce) {
  Solver<D3Q27> s(box(12));
  voxelize(s, BoxShape{{4, 4, 4}, {7, 7, 7}}, 2);
  s.commit_geometry();
  s.run(10);
  const auto l = s.body_loads(2);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(l.force[a], 0.0, 1e-6);
}
