// tests/scenarios/frames_test.cpp ↔ scenarios/flight_frames.hpp: a lattice plane read into picture
// axes and SI fields, checked against a flow whose velocity, vorticity and pressure are known.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "lbm/bodies.hpp"
#include "render/image.hpp"
#include "scenarios/flight_frames.hpp"

using namespace gyro;
using namespace gyro::scenarios;

namespace {
// u_x = γ k (lattice), ρ = 1 + δ: a linear shear whose vorticity is ∂u_x/∂z = γ·(dx/dt)/dx. The solver
// reads the state a cell receives next step (streamed from its neighbours), which is exact for a
// linear field inside, so the checks skip the rows next to the periodic wrap in z (k = 0, 11: the shear
// jumps there) and the cells next to the box (bounce-back); vorticity one cell further in.
TEST(FramePlane, ShearFlowReadsBackInSi) {
  lbm::SolverConfig cfg;
  cfg.extent = {16, 5, 12};
  lbm::Solver<lbm::D3Q19> s(cfg);
  const long body = lbm::voxelize(s, lbm::BoxShape{{6, 0, 4}, {8, 4, 6}}, 1);  // across the plane j = 2
  ASSERT_EQ(body, 3L * 5L * 3L);
  s.commit_geometry();
  const double gamma = 0.004, delta = 0.002;
  s.initialize([&](int, int, int k, double& rho, std::array<double, 3>& u) {
    rho = 1.0 + delta;
    u = {gamma * k, 0.0, 0.0};
  });
  const auto units = core::LatticeUnits::from_speed(0.5, 30.0, 0.1, 1.225);  // dx 0.5 m
  const PictureAxes axes{Vec3(8, 2, 3), 0.5, 1.2};
  const Vec3 frame_v(12.0, 0, 0);  // added to every velocity (the aircraft's, for runway-relative pictures)
  const double tip = 150.0;
  const FlowPlane p = read_plane(s, "xz", Vec3(7.6, 2.2, 5.0), axes, units, frame_v, tip, 1);

  ASSERT_EQ(p.shape.nx, 16);
  ASSERT_EQ(p.shape.ny, 12);
  EXPECT_DOUBLE_EQ(p.shape.x0, -4.0);  // (0 − 8)·0.5
  EXPECT_DOUBLE_EQ(p.shape.y0, -0.3);  // (0 − 3)·0.5 + 1.2
  const double to_si = units.dx_m / units.dt_s;
  const double cp = units.to_si_pressure(delta) / (0.5 * 1.225 * tip * tip);
  int solid = 0;
  for (int k = 0; k < 12; ++k)
    for (int i = 0; i < 16; ++i) {
      const std::size_t q = std::size_t(k) * 16 + i;
      const bool in_body = i >= 6 && i <= 8 && k >= 4 && k <= 6;
      EXPECT_EQ(p.body[q], in_body ? 1.0f : 0.0f);
      if (in_body) {
        EXPECT_TRUE(std::isnan(p.u[q]) && std::isnan(p.vorticity[q]));
        ++solid;
        continue;
      }
      const bool next_to_body = i >= 5 && i <= 9 && k >= 3 && k <= 7;
      const bool two_from_body = i >= 4 && i <= 10 && k >= 2 && k <= 8;
      if (k == 0 || k == 11 || next_to_body) continue;
      EXPECT_NEAR(p.cp[q], cp, 1e-3 * std::abs(cp) + 1e-7);
      // float32 populations: relative 1e-5 of the velocity, 1e-3 on the small pressure difference
      EXPECT_NEAR(p.u[q], gamma * k * to_si + 12.0, 1e-4 * to_si) << i << "," << k;
      EXPECT_NEAR(p.v[q], 0.0, 1e-4 * to_si);
      EXPECT_NEAR(p.w[q], 0.0, 1e-4 * to_si);
      if (k == 1 || k == 10 || two_from_body) continue;
      EXPECT_NEAR(p.vorticity[q], gamma * to_si / units.dx_m, 1e-3 * gamma * to_si / units.dx_m)
          << i << "," << k;
    }
  EXPECT_EQ(solid, 9);
  EXPECT_THROW(read_plane(s, "zx", Vec3(0, 0, 0), axes, units, frame_v, tip, 1), std::exception);
}
}  // namespace

namespace {
// Golden image: a small flow past a box (48 x 3 x 24 cells, 300 steps) drawn through the frame path and
// compared with tests/scenarios/data/golden_box_speed.png. Tolerances: mean channel difference 1/255,
// at most 0.5 % of the pixels off by more than 40/255 — float rounding of the flow between builds (host,
// offload) moves values by ~1e-6 and leaves the picture unchanged; a change in layout, colour map,
// contouring, overlays or the flow does not. To refresh after an intended change, run
//   GYRO_UPDATE_GOLDEN=1 build/release/tests/scenarios_test --gtest_filter=FramePlane.GoldenImage
// and look at the new picture before committing it.
TEST(FramePlane, GoldenImage) {
  lbm::SolverConfig cfg;
  cfg.extent = {48, 3, 24};
  cfg.tau = 0.56;
  cfg.faces = {lbm::FaceKind::FarField, lbm::FaceKind::FarField, lbm::FaceKind::Periodic,
               lbm::FaceKind::Periodic, lbm::FaceKind::FarField, lbm::FaceKind::FarField};
  cfg.u_inf = {0.05, 0, 0};
  lbm::Solver<lbm::D3Q19> s(cfg);
  lbm::voxelize(s, lbm::BoxShape{{12, 0, 9}, {17, 2, 14}}, 1);
  s.commit_geometry();
  s.initialize_uniform(1.0, cfg.u_inf);
  s.run(300);
  const auto units = core::LatticeUnits::from_speed(0.1, 10.0, 0.05, 1.225);  // u_lat 0.05 ↔ 10 m/s
  const PictureAxes axes{Vec3(14.5, 1, 11.5), 0.1, 1.2};
  std::vector<FlowPlane> planes{
      read_plane(s, "xz", Vec3(14.5, 1, 11.5), axes, units, Vec3::Zero(), 100.0, 1)};
  FrameSpec spec;
  spec.width_px = 480, spec.height_px = 270;
  const FrameScene scene{"golden box", 0.0, {}};
  const auto dir = std::filesystem::temp_directory_path() / "gyro_golden";
  std::filesystem::remove_all(dir);
  write_frames(spec, planes, scene, 0.0, dir);
  const auto produced = dir / "speed_xz_t0.00.png";
  const std::filesystem::path golden =
      std::string(GYRO_SOURCE_DIR) + "/tests/scenarios/data/golden_box_speed.png";
  if (std::getenv("GYRO_UPDATE_GOLDEN")) {
    std::filesystem::copy_file(produced, golden, std::filesystem::copy_options::overwrite_existing);
    GTEST_SKIP() << "golden image rewritten: " << golden;
  }
  const render::Image a = render::read_png(produced), b = render::read_png(golden);
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  double sum = 0;
  std::size_t off = 0;
  for (std::size_t p = 0; p < a.rgba.size(); p += 4) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(a.rgba[p + c]) - int(b.rgba[p + c]));
      sum += d;
      worst = std::max(worst, d);
    }
    off += worst > 40;
  }
  const double pixels = double(a.rgba.size() / 4);
  EXPECT_LT(sum / (3 * pixels), 1.0) << "mean channel difference against " << golden;
  EXPECT_LT(double(off) / pixels, 0.005) << off << " pixels differ by more than 40/255 from " << golden;
}
}  // namespace
