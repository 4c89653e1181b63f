// tests/lbm/bodies_test.cpp ↔ lbm/bodies.hpp, momentum exchange in lbm/readout.hpp
#include "lbm/bodies.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include "core/constants.hpp"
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

namespace {
/// A prolate ellipsoid (semi-axes a, b, b) centred at c with its rear quarter cut off (x_body < −a/2:
/// no central symmetry, so even in Stokes flow a stream gives it a moment), its long axis turned by
/// `angle` from x towards z (about y), as a lattice-coordinate inside test.
std::function<bool(const Point3&)> turned_ellipsoid(Point3 c, double a, double b, double angle) {
  const double ca = std::cos(angle), sa = std::sin(angle);
  return [=](const Point3& p) {
    const double x = p[0] - c[0], y = p[1] - c[1], z = p[2] - c[2];
    const double xb = ca * x + sa * z, zb = -sa * x + ca * z;  // into the body's axes
    return xb >= -0.5 * a && (xb * xb) / (a * a) + (y * y + zb * zb) / (b * b) <= 1.0;
  };
}
using gyro::core::kDeg;
}  // namespace

// Turning a body cell by cell and back: the cells it ends on are those it started on (move_body keeps
// no memory of the path), every move's mass budget closes (the domain's mass changes by exactly the
// refilled cells' mass minus the covered cells', to the float sums' rounding over ~6000 cells: 1e-6
// of the domain's mass, 6e-3, against 1 for one refilled cell left out), and each turn of 2° covers and
// uncovers cells.
TEST(MoveBody, TurningAndBackRestoresTheCellsAndClosesTheMassBudget) {
  SolverConfig c;
  c.extent = {24, 16, 16};
  c.tau = 1.0;
  Solver<D3Q19> s(c);
  const Point3 centre{11.3, 7.6, 7.4};
  voxelize(s, turned_ellipsoid(centre, 7.0, 2.6, 0.0), 1);
  s.commit_geometry();
  const std::vector<Flag> start = s.host_flags();
  s.set_uniform_force({1e-5, 0, 0});
  s.run(100);
  long moved = 0;
  for (int n = 1; n <= 20; ++n) {
    const double angle = (n <= 10 ? n : 20 - n) * 2.0 * kDeg;
    const auto m = s.move_body(1, turned_ellipsoid(centre, 7.0, 2.6, angle), {0, 0, 0}, {23, 15, 15});
    EXPECT_GT(m.covered + m.uncovered, 0) << "turn " << n;
    EXPECT_NEAR(m.measured, m.expected, 1e-6 * s.total_mass()) << "turn " << n;
    moved += m.covered + m.uncovered;
    s.run(10);
  }
  EXPECT_GT(moved, 100);
  ASSERT_EQ(s.host_flags().size(), start.size());
  long differ = 0;
  for (std::size_t k = 0; k < start.size(); ++k)
    differ += (flag_type(s.host_flags()[k]) == kSolid) != (flag_type(start[k]) == kSolid);
  EXPECT_EQ(differ, 0);
  s.check_health();
}

// Path independence: a body voxelised at 0° and turned to 12° in steps, in a periodic box driven by a
// uniform force (Re ~ 1, a unique steady flow), ends with the loads of the same body voxelised at 12°
// from the start. The two runs share the final cells and wall, so what could differ is what the turn
// left behind (a refill that adds momentum or mass, a stale wall fraction — the wall left at 0° fails
// the moment check): after ~11 viscous decay times (16²/(π² ν) ≈ 160 steps at ν = 1/6) it must be
// gone, to 0.5 % of the drag and of the moment (measured 2e-5 and 0.23 %). The side force is no test:
// in a periodic box at steady state nothing but the body pushes the fluid sideways, so it is zero at
// any incidence; the cut body's pitching moment is not. While turning, the drag changes by less than
// 8 % from one step to the next (measured 4.4 %; cells uncovered at their neighbours' mean velocity
// gave 13 %): the uncovered cells start from a linear profile between the wall and their neighbours,
// and a staircase pocket the turn leaves rings at a period of two steps for ~20 steps.
TEST(MoveBody, TurnedBodyEndsWithTheLoadsOfOneVoxelisedThere) {
  SolverConfig c;
  c.extent = {32, 16, 16};
  c.tau = 1.0;
  const Point3 centre{15.2, 7.5, 7.3};
  const double force = 2e-5, final_angle = 12.0 * kDeg;
  auto run = [&](bool turn) {
    Solver<D3Q19> s(c);
    voxelize(s, turned_ellipsoid(centre, 6.5, 2.5, turn ? 0.0 : final_angle), 1);
    s.commit_geometry();
    s.set_uniform_force({force, 0, 0});
    s.run(800);
    double worst_jump = 0.0, last = s.body_loads(1).force[0];
    for (int n = 1; n <= 12; ++n) {
      if (turn) s.move_body(1, turned_ellipsoid(centre, 6.5, 2.5, n * kDeg), {0, 0, 0}, {31, 15, 15});
      for (int k = 0; k < 20; ++k) {
        s.step();
        const double d = s.body_loads(1).force[0];
        worst_jump = std::max(worst_jump, std::abs(d - last) / std::abs(last));
        last = d;
      }
    }
    s.run(1800);
    return std::make_tuple(s.body_loads(1, centre), worst_jump);
  };
  const auto [fixed, fixed_jump] = run(false);
  const auto [turned, turned_jump] = run(true);
  const double drag = fixed.force[0];
  ASSERT_GT(drag, 0.0);
  EXPECT_GT(std::abs(fixed.moment[1]), 0.02 * drag * 6.5);  // the cut body has a moment to compare
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(turned.force[a], fixed.force[a], 5e-3 * drag) << "axis " << a;
  EXPECT_NEAR(turned.moment[1], fixed.moment[1], 5e-3 * std::abs(fixed.moment[1]));

  EXPECT_LT(turned_jump, 0.08);
  EXPECT_LT(fixed_jump, 0.01);
}
