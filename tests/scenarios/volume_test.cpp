// ParaView output of a flight (issue 9): [outputs] volume_every_s writes the lattice as VTK ImageData
// with the aircraft's surface and a .pvd series. Read back with the independent reader, the files
// must say what the flight is: the lattice's size and spacing, as many fuselage points as it voxelised,
// the runway at height 0, still air in the runway frame and −V in the aircraft's, a closed fuselage
// surface and discs of the rotor's radius.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <vector>

#include "support/cli.hpp"
#include "support/vtk_reader.hpp"

namespace fs = std::filesystem;
using gyro::test::fresh_dir;
using gyro::test::gyrosim;
using gyro::test::kScenarioData;

namespace {

struct PvdRow {
  double t;
  int part;
  std::string file;
};
std::vector<PvdRow> read_pvd(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::regex ds(R"re(<DataSet timestep="([^"]+)" group="" part="(\d)" file="([^"]+)"/>)re");
  std::vector<PvdRow> rows;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), ds); it != std::sregex_iterator(); ++it)
    rows.push_back({std::stod((*it)[1]), std::stoi((*it)[2]), (*it)[3]});
  return rows;
}

nlohmann::json summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// The demo gyroplane rolls at 5 m/s with the brake on; outputs at the first step and every 0.1 s.
// Without the "run " + kScenarioData in front, which each test adds: a namespace-scope string built
// from that inline variable read it before it was initialized under clang 14 at -O0 (offload-host,
// 2026-12-21), against the order [basic.start.dynamic] gives inline variables.
const std::string kVolumeArgs =
    "tiny_flight.toml --set stop.time_s=0.2 --set initial.speed_m_s=5 "
    "--set outputs.volume_every_s=0.1 --set outputs.plots=false ";

TEST(VolumeOutput, FilesDescribeTheFlight) {
  const fs::path out = fresh_dir("volume");
  const auto r = gyrosim("run " + kScenarioData + kVolumeArgs + "--out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = summary(out);
  const double dt = s["dt_s"].get<double>(), dx = s["dx_m"].get<double>();

  // the series: a flow and a surface per output, at t = dt, 0.1, 0.2 (within dt/2 after each)
  const auto rows = read_pvd(out / "flow.pvd");
  ASSERT_EQ(rows.size(), 6u);
  const double expected[] = {dt, 0.1, 0.2};
  for (int n = 0; n < 3; ++n) {
    EXPECT_EQ(rows[2 * n].part, 0);
    EXPECT_EQ(rows[2 * n + 1].part, 1);
    EXPECT_EQ(rows[2 * n].t, rows[2 * n + 1].t);
    EXPECT_GE(rows[2 * n].t, expected[n] - 0.5 * dt - 1e-9);
    EXPECT_LT(rows[2 * n].t, expected[n] + 0.5 * dt + 1e-6);  // the pvd's 9 digits
    EXPECT_TRUE(fs::exists(out / rows[2 * n].file)) << rows[2 * n].file;
    EXPECT_TRUE(fs::exists(out / rows[2 * n + 1].file)) << rows[2 * n + 1].file;
  }
  EXPECT_EQ(s["volume_files"].size(), 7u);  // flow.pvd and six

  // the flow at the first output: uniform −V relative to the lattice, still air over the runway
  const auto v = gyro::test::read_vtk_xml((out / rows[0].file).string());
  std::istringstream ext(v.attributes.at("WholeExtent")), sp(v.attributes.at("Spacing")),
      org(v.attributes.at("Origin"));
  int e[6];
  for (int& x : e) ext >> x;
  const auto& grid = s["grid"];
  EXPECT_EQ(e[1] + 1, grid[0].get<int>());
  EXPECT_EQ(e[3] + 1, grid[1].get<int>());
  EXPECT_EQ(e[5] + 1, grid[2].get<int>());
  double spacing = 0, origin[3];
  sp >> spacing;
  for (double& o : origin) org >> o;
  EXPECT_NEAR(spacing, dx, 1e-8 * dx);
  const int nx = e[1] + 1, ny = e[3] + 1;
  const auto& fluid = v.floats.at("fluid");
  const auto& body = v.floats.at("fuselage");
  const auto& vel = v.floats.at("velocity_m_s");
  ASSERT_EQ(vel.size(), 3 * fluid.size());
  double fuselage_points = 0, lowest_fluid_z = 1e9;
  std::vector<double> speed;
  for (std::size_t p = 0; p < fluid.size(); ++p) {
    fuselage_points += body[p];
    EXPECT_LE(fluid[p] + body[p], 1.0f) << "a point is both fluid and fuselage";
    if (fluid[p] == 0) continue;
    const double z = origin[2] + double(p / (std::size_t(nx) * ny)) * spacing;
    lowest_fluid_z = std::min(lowest_fluid_z, z);
    speed.push_back(std::hypot(vel[3 * p], vel[3 * p + 1], vel[3 * p + 2]));
  }
  EXPECT_EQ(fuselage_points, s["fuselage_cells"].get<double>());
  // the runway is at height 0 in the files' axes: the first fluid layer's centres lie in (0, dx]
  EXPECT_GT(lowest_fluid_z, 0.0);
  EXPECT_LE(lowest_fluid_z, dx * (1 + 1e-6));
  // still air in the runway frame, to the first step's disturbance (5 m/s moved into the frame)
  EXPECT_LT(median(speed), 0.05);

  // the aircraft: a closed fuselage surface, the rotor disc of the rotor's radius
  const auto a = gyro::test::read_vtk_xml((out / rows[1].file).string());
  const auto& conn = a.ints.at("connectivity");
  const auto& part = a.ints.at("part");
  const auto& pts = a.floats.at("Points");
  std::map<std::pair<int, int>, int> edges;
  std::map<int, int> per_part;
  for (std::size_t t = 0; t < part.size(); ++t) {
    ++per_part[part[t]];
    if (part[t] != 0) continue;
    for (int k = 0; k < 3; ++k) {
      const int i = conn[3 * t + k], j = conn[3 * t + (k + 1) % 3];
      ++edges[{std::min(i, j), std::max(i, j)}];
    }
  }
  EXPECT_GT(per_part[0], 50);
  EXPECT_EQ(per_part[1], 72);  // rotor
  EXPECT_EQ(per_part[2], 72);  // propeller
  int open = 0;
  for (const auto& [edge, n] : edges) open += n != 2;
  EXPECT_EQ(open, 0) << "the fuselage surface is not closed";
  // rotor: the fan's first point is the hub, its rim at R = 5 dx (cells_per_radius = 5)
  std::size_t first_rotor = 0;
  while (part[first_rotor] != 1) ++first_rotor;
  const int hub = conn[3 * first_rotor], rim = conn[3 * first_rotor + 1];
  const double radius = std::hypot(pts[3 * rim] - pts[3 * hub], pts[3 * rim + 1] - pts[3 * hub + 1],
                                   pts[3 * rim + 2] - pts[3 * hub + 2]);
  EXPECT_NEAR(radius, 5 * dx, 1e-5 * radius);
  EXPECT_GT(pts[3 * hub + 2], 1.0);  // the hub is high above the runway (demo gyroplane: ~2.3 m)
}

TEST(VolumeOutput, AircraftFrameVelocityIsMinusV) {
  const fs::path out = fresh_dir("volume_aircraft");
  const auto r =
      gyrosim("run " + kScenarioData + kVolumeArgs +
              "--set stop.time_s=0.01 --set outputs.frame_velocity=\"aircraft\" --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = read_pvd(out / "flow.pvd");
  ASSERT_FALSE(rows.empty());
  const auto v = gyro::test::read_vtk_xml((out / rows[0].file).string());
  const auto& fluid = v.floats.at("fluid");
  const auto& vel = v.floats.at("velocity_m_s");
  std::vector<double> ux;
  for (std::size_t p = 0; p < fluid.size(); ++p)
    if (fluid[p] > 0) ux.push_back(vel[3 * p]);
  EXPECT_NEAR(median(ux), -5.0, 0.05);  // the far field blows at −V past the aircraft
}

TEST(VolumeOutput, AFullDiskStopsTheRunWithAMessage) {
#if defined(GYRO_OFFLOAD)
  // libomptarget writes its device image to a temporary file at start-up, which the shell's file-size
  // limit breaks (SIGBUS before main); the in-process limit of VtkErrors.ADiskThatFillsUp… covers the
  // writer in this build
  GTEST_SKIP() << "the file-size limit stops libomptarget's start-up in the offload build";
#endif
  // the same RLIMIT_FSIZE trick as the render tests, through the shell: every file is limited to
  // 64 KiB, which the first .vti (≈ 120 kB) exceeds
  const fs::path out = fresh_dir("volume_full");
  const auto r =
      gyrosim("run " + kScenarioData + kVolumeArgs + "--out " + out.string(), "ulimit -f 64; trap '' XFSZ; ");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("flow_0000.vti"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("disk may be full"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "volume/flow_0000.vti"));
}

}  // namespace
