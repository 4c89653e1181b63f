#include "scenarios/bench_frames.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <vector>

#include "lbm/bodies.hpp"
#include "scenarios/flight_frames.hpp"

namespace gyro::scenarios {

using Clock = std::chrono::steady_clock;

FrameCost measure_frame_cost(int size, int width, int height, int repeats) {
  lbm::SolverConfig cfg;
  cfg.extent = {2 * size, 5, size};
  cfg.tau = 0.52;
  cfg.faces = {lbm::FaceKind::FarField, lbm::FaceKind::FarField, lbm::FaceKind::Periodic,
               lbm::FaceKind::Periodic, lbm::FaceKind::FarField, lbm::FaceKind::FarField};
  cfg.u_inf = {0.08, 0, 0};
  lbm::Solver<lbm::D3Q19> s(cfg);
  const double n = size;
  lbm::voxelize(s, lbm::BoxShape{{0.5 * n, 0, n / 3}, {0.625 * n, 4, 0.5 * n}}, 1);
  s.commit_geometry();
  s.initialize_uniform(1.0, cfg.u_inf);
  s.run(2 * size);
  const auto units = core::LatticeUnits::from_speed(0.42, 45.0, 0.1, 1.225);
  const Vec3 through(size, 2, size / 2.0);
  const PictureAxes axes{through, 0.42, 3.0};
  FrameSpec spec;
  spec.width_px = width, spec.height_px = height;
  spec.fields = {"speed", "vorticity"};
  spec.arrows = true;
  const FrameScene scene{"frame benchmark", 0.0, {{Vec3(0, 0, 3), Vec3(4.2, 0, 0), Vec3(0, 4.2, 0)}}};
  const auto dir = std::filesystem::temp_directory_path() / "gyro_bench_frames";
  std::vector<double> reads, pictures;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    std::vector<FlowPlane> planes{read_plane(s, "xz", through, axes, units, Vec3::Zero(), 200.0, 1)};
    const auto t1 = Clock::now();
    write_frames(spec, planes, scene, 0.0, dir);
    const auto t2 = Clock::now();
    reads.push_back(std::chrono::duration<double>(t1 - t0).count());
    pictures.push_back(std::chrono::duration<double>(t2 - t1).count() / double(spec.fields.size()));
  }
  std::filesystem::remove_all(dir);
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  return {width, height, 2 * size, size, repeats, median(reads), median(pictures)};
}

}  // namespace gyro::scenarios
