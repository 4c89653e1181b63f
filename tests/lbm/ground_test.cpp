// tests/lbm/ground_test.cpp ↔ lbm/links.hpp, Solver::set_ground / set_frame (the aircraft frame)
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "lbm/flags.hpp"
#include "lbm/solver.hpp"

using namespace gyro;
using namespace gyro::lbm;

namespace {

/// Steady Couette flow between the ground plane at z_g (at rest) and a lid moving at U whose
/// half-way wall sits at nz − 1.5; returns the L2 error of u_x relative to U over the fluid cells.
double couette_error(double z_g, int nz, double tau, long steps) {
  SolverConfig c;
  c.extent = {1, 1, nz};
  c.tau = tau;
  Solver<D3Q19> s(c);
  const double U = 0.05;
  s.set_solid(0, 0, nz - 1, 2);
  s.set_wall_motion(2, {U, 0, 0});
  s.set_ground(z_g, {0, 0, 0});
  s.commit_geometry();
  s.run(steps);
  const double top = nz - 1.5;
  double e2 = 0, n = 0;
  for (int k = s.ground_layers(); k < nz - 1; ++k) {
    const double exact = U * (k - z_g) / (top - z_g);
    const double u = s.macroscopic({Index(k)})[0].ux;
    e2 += (u - exact) * (u - exact), n += 1;
  }
  return std::sqrt(e2 / n) / U;
}

}  // namespace

// Interpolated bounce-back puts the wall where the plane is, at any fraction of a cell; the linear
// Couette profile is represented exactly by the linear interpolation, so the only error left is
// float32 round-off and the residual of the transient (DESIGN.md §10 target: L2 ≤ 1 % of U).
TEST(Ground, CouetteAtFractionalHeights) {
  for (double frac : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const double err = couette_error(2.0 + frac, 20, 0.8, 8000);
    EXPECT_LT(err, 1e-2) << "z_g = 2 + " << frac;
    std::printf("z_g = 2 + %.1f: L2 = %.3g\n", frac, err);
  }
}

// set_ground crossing cell centres: a rising ground covers layers, a falling one uncovers them, and
// ground_layers() follows floor(z) + 1; below z = 0 the ground has left and the z− face is far field.
TEST(Ground, LayersFollowTheHeightAndLeaveTheDomain) {
  SolverConfig c;
  c.extent = {8, 8, 12};
  c.faces.fill(FaceKind::FarField);
  Solver<D3Q19> s(c);
  s.set_ground(2.4, {0, 0, 0});
  EXPECT_EQ(s.ground_layers(), 3);
  EXPECT_TRUE(s.is_solid(3, 3, 2));
  EXPECT_FALSE(s.is_solid(3, 3, 3));
  s.run(10);
  s.set_ground(0.6, {0, 0, 0});
  EXPECT_EQ(s.ground_layers(), 1);
  EXPECT_FALSE(s.is_solid(3, 3, 1));
  s.set_ground(-0.2, {0, 0, 0});
  EXPECT_EQ(s.ground_layers(), 0);
  EXPECT_FALSE(s.is_solid(3, 3, 0));
  EXPECT_EQ(flag_type(s.host_flags()[std::size_t(s.grid().linear(3, 3, 0))]), kOpen);
  s.run(10);  // the far field took over the bottom face: still a healthy state
  EXPECT_NO_THROW(s.check_health());
}

// A fluid at rest over the ground at any height presses on it with the far-field pressure only:
// the gauge footprint is zero to round-off.
TEST(Ground, RestingFluidLeavesNoGaugeLoad) {
  SolverConfig c;
  c.extent = {6, 6, 10};
  Solver<D3Q19> s(c);
  s.set_ground(1.3, {0, 0, 0});
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) s.set_solid(i, j, 9, 2);  // a lid: z is periodic (see the next test)
  s.commit_geometry();
  s.run(20);
  const auto loads = s.ground_loads();
  ASSERT_EQ(loads.pressure.size(), 36u);
  for (float p : loads.pressure) EXPECT_NEAR(p, 0.0f, 1e-6f);
  EXPECT_NEAR(loads.force[2], 0.0, 1e-5);
}

// The ground's wall fraction k − z_g assumes its links come from above. With a periodic z axis and
// nothing on top, the top layer's upward links wrap into the ground: the solver refuses that, naming
// the cell, instead of running with q clamped to 1 there. A solid lid on top is accepted.
TEST(Ground, LinksIntoTheGroundThroughAPeriodicZAxisAreRefused) {
  SolverConfig c;
  c.extent = {4, 4, 8};
  Solver<D3Q19> periodic(c);
  try {
    periodic.set_ground(1.3, {0, 0, 0});
    periodic.commit_geometry();
    periodic.run(1);
    FAIL() << "no error for links into the ground through the z wrap";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(", 7) reaches the ground through the periodic z axis"),
              std::string::npos)
        << e.what();
  }
  Solver<D3Q19> lid(c);
  lid.set_ground(1.3, {0, 0, 0});
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) lid.set_solid(i, j, 7, 2);
  lid.commit_geometry();
  EXPECT_NO_THROW(lid.run(1));
}

// An open face's cell links only to what lies inside the lattice: a link that leaves through the face
// it lies on wraps to the far side, where no wall is (Solver::is_wall_link). Over the ground, with
// every face far field, the top face's cells would otherwise reach the ground's bottom layer through
// the z wrap (five links each), and the x and y faces' cells at the ground's height the far face's
// ground cells. So: no cell of the top face is near-solid (each was, before), and the cells at the
// ground's height are, by their links straight into the ground below, open cells of the side faces
// included. With the wrapped links counted (the fault planted) all 56 top cells were near-solid.
TEST(Ground, OpenFacesHaveNoWallLinksThroughTheWrap) {
  SolverConfig c;
  c.extent = {8, 7, 9};
  c.faces.fill(FaceKind::FarField);
  c.u_inf = {-0.03, 0, 0};
  Solver<D3Q19> s(c);
  s.set_ground(2.4, {-0.03, 0, 0});
  s.commit_geometry();
  const Grid& g = s.grid();
  ASSERT_EQ(s.ground_layers(), 3);
  int top = 0, first = 0, open_first = 0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const Flag up = s.host_flags()[std::size_t(g.linear(i, j, g.nz - 1))];
      const Flag low = s.host_flags()[std::size_t(g.linear(i, j, 3))];
      top += (up & kNearSolid) != 0;
      first += (low & kNearSolid) != 0;
      open_first += flag_type(low) == kOpen && (low & kNearSolid);
    }
  EXPECT_EQ(top, 0);
  EXPECT_EQ(first, g.nx * g.ny);
  EXPECT_EQ(open_first, 2 * (g.nx + g.ny) - 4);  // the side faces' cells of that layer
}

// The ground's links that fill whole rows are updated by rows (GroundRowPrepass), the rest from the
// link table (LinkPrepass); both must return the same populations. The same ground as a voxel body
// of another material, its wall fraction found from a surface function and every link in the
// table, is the reference: after 30 steps from a sheared, swirling start with a sliding ground, both
// solvers' populations agree to float round-off (the surface's q comes from a bisection in double,
// the plane's from k − z_g in float: they differ by ~1e-7, and the populations by less than 1e-6).
// A small box standing on the ground sends the rows through its foot back to the table, and the
// periodic x ends' links (which wrap) are in the table too, so both paths run in one solver.
TEST(Ground, LinkRowsMatchTheLinkTable) {
  SolverConfig c;
  c.extent = {12, 6, 9};
  c.tau = 0.56;
  const double z_g = 2.3;
  const std::array<double, 3> u_g{-0.04, 0.01, 0.0};
  auto start = [](int i, int j, int k, double& rho, std::array<double, 3>& u) {
    rho = 1.0 + 0.01 * std::sin(0.7 * i + 0.3 * k);
    u = {0.03 * std::cos(0.5 * j + 0.2 * k), 0.02 * std::sin(0.4 * i), 0.01 * std::cos(0.9 * i + 0.6 * j)};
  };
  // a foot on the ground, and a lid on top so that no link reaches the ground through the
  // periodic z wrap (the plane's q assumes its links come from above)
  auto bodies = [&](Solver<D3Q19>& s) {
    for (int k = 3; k < 5; ++k) s.set_solid(5, 2, k, 2);
    for (int j = 0; j < c.extent.ny; ++j)
      for (int i = 0; i < c.extent.nx; ++i) s.set_solid(i, j, c.extent.nz - 1, 3);
  };
  Solver<D3Q19> plane(c), voxels(c), still(c);
  plane.set_ground(z_g, u_g);
  still.set_ground(z_g, {0, 0, 0});
  bodies(plane);
  bodies(still);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < c.extent.ny; ++j)
      for (int i = 0; i < c.extent.nx; ++i) voxels.set_solid(i, j, k, 1);
  voxels.set_surface(1, [&](const std::array<double, 3>& x) { return x[2] < z_g; });
  voxels.set_wall_motion(1, u_g);
  bodies(voxels);
  for (Solver<D3Q19>* s : {&plane, &voxels, &still}) {
    s->commit_geometry();
    s->initialize(start);
    s->run(30);
  }
  const std::vector<float> a = plane.populations_host(), b = voxels.populations_host(),
                           r = still.populations_host();
  ASSERT_EQ(a.size(), b.size());
  double worst = 0.0, sliding = 0.0;
  const Grid& g = plane.grid();
  for (int k = 3; k < c.extent.nz; ++k)  // the fluid cells' populations (the solids' slots differ by design)
    for (int j = 0; j < c.extent.ny; ++j)
      for (int i = 0; i < c.extent.nx; ++i) {
        if (plane.is_solid(i, j, k)) continue;
        for (int q = 0; q < D3Q19::Q; ++q) {
          const std::size_t at = std::size_t(q) * std::size_t(g.slot) + std::size_t(g.linear(i, j, k));
          worst = std::max(worst, double(std::abs(a[at] - b[at])));
          sliding = std::max(sliding, double(std::abs(a[at] - r[at])));
        }
      }
  EXPECT_LT(worst, 1e-6);
  // the links matter here: the sliding ground's wall term (6 w c·u_g, up to 7e-3 a link and step)
  // moves the populations by far more than the tolerance against a ground at rest
  EXPECT_GT(sliding, 1e-4);
}
