// ParaView output (issue 9): ImageData, PolyData and the time-series collection read back by an
// independent reader (tests/support/vtk_reader.hpp) — values bit-identical, points in VTK's order
// (x fastest), a closed surface of sphere topology — and clear errors for bad arrays, a folder that is
// not writable and a disk that fills up while writing.
#include "render/vtk.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>

#include "core/error.hpp"
#include "support/vtk_reader.hpp"

using namespace gyro::render;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gyro_vtk_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

double f_of(double x, double y, double z) { return x + 2 * y - 3 * z; }

VtkImage linear_image() {
  VtkImage im;
  im.dims = {5, 4, 3};
  im.origin = {-1.25, 0.5, 2.0};
  im.spacing = 0.25;
  VtkArray f{"f", 1, {}}, v{"velocity", 3, {}};
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i) {
        const double x = im.origin[0] + i * im.spacing, y = im.origin[1] + j * im.spacing,
                     z = im.origin[2] + k * im.spacing;
        f.values.push_back(float(f_of(x, y, z)));
        v.values.insert(v.values.end(), {float(x), float(y), float(z)});
      }
  im.point_data = {f, v};
  return im;
}

std::vector<double> numbers(const std::string& s) {
  std::istringstream in(s);
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

TEST(VtkImageData, ReadsBackBitIdenticalInVtkPointOrder) {
  const fs::path dir = scratch("image");
  const VtkImage im = linear_image();
  write_vti(dir / "flow.vti", im);
  const auto r = gyro::test::read_vtk_xml((dir / "flow.vti").string());
  EXPECT_EQ(r.type, "ImageData");
  EXPECT_EQ(numbers(r.attributes.at("WholeExtent")), (std::vector<double>{0, 4, 0, 3, 0, 2}));
  const auto origin = numbers(r.attributes.at("Origin")), spacing = numbers(r.attributes.at("Spacing"));
  ASSERT_EQ(origin.size(), 3u);
  ASSERT_EQ(spacing.size(), 3u);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(origin[a], im.origin[a]);  // short decimals: exact
  EXPECT_EQ(spacing, (std::vector<double>{0.25, 0.25, 0.25}));
  ASSERT_EQ(r.floats.at("f"), im.point_data[0].values);  // bit-identical
  ASSERT_EQ(r.floats.at("velocity"), im.point_data[1].values);
  EXPECT_EQ(r.components.at("velocity"), 3);
  // VTK numbers image points x fastest: point p = i + nx (j + ny k) sits at origin + (i, j, k)·spacing,
  // which the stored velocity (= the position) must say, and f there is the linear function.
  const auto& vel = r.floats.at("velocity");
  for (int p = 0; p < 60; ++p) {
    const int i = p % 5, j = (p / 5) % 4, k = p / 20;
    const double x = origin[0] + i * spacing[0], y = origin[1] + j * spacing[1],
                 z = origin[2] + k * spacing[2];
    EXPECT_FLOAT_EQ(vel[3 * p], float(x));
    EXPECT_FLOAT_EQ(vel[3 * p + 1], float(y));
    EXPECT_FLOAT_EQ(vel[3 * p + 2], float(z));
    EXPECT_FLOAT_EQ(r.floats.at("f")[p], float(f_of(x, y, z)));
  }
  EXPECT_FALSE(fs::exists(dir / ".flow.vti.tmp"));  // renamed into place
}

TEST(VtkPolyData, SphereSurfaceIsClosedWithEulerCharacteristicTwo) {
  // the 0/1 indicator of a sphere of radius 6 on a 20³ grid, its iso-surface at ½, merged
  ScalarField3D ind;
  ind.nx = ind.ny = ind.nz = 20;
  ind.dx = 0.1;
  for (int k = 0; k < 20; ++k)
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 20; ++i)
        ind.values.push_back(std::hypot(i - 9.5, j - 9.5, k - 9.5) < 6 ? 1.0f : 0.0f);
  const VtkSurface s = surface_from_mesh(isosurface(ind, 0.5), 3, ind.dx / 64);
  ASSERT_GT(s.triangles.size(), 100u);
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : s.triangles)
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  int not_two = 0;
  for (const auto& [e, n] : edges) not_two += n != 2;
  EXPECT_EQ(not_two, 0);  // closed: every edge in two triangles
  // V − E + F = 2 for a surface of genus 0 (Euler): fails if vertices are left unmerged or doubled
  EXPECT_EQ(long(s.points.size()) - long(edges.size()) + long(s.triangles.size()), 2);

  const fs::path dir = scratch("poly");
  write_vtp(dir / "aircraft.vtp", s);
  const auto r = gyro::test::read_vtk_xml((dir / "aircraft.vtp").string());
  EXPECT_EQ(r.type, "PolyData");
  EXPECT_EQ(std::stoul(r.attributes.at("NumberOfPolys")), s.triangles.size());
  EXPECT_EQ(std::stoul(r.attributes.at("NumberOfPoints")), s.points.size());
  const auto& conn = r.ints.at("connectivity");
  const auto& offs = r.ints.at("offsets");
  ASSERT_EQ(conn.size(), 3 * s.triangles.size());
  ASSERT_EQ(offs.size(), s.triangles.size());
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    EXPECT_EQ(offs[t], int(3 * t + 3));
    for (int v = 0; v < 3; ++v) EXPECT_EQ(conn[3 * t + v], s.triangles[t][v]);
  }
  EXPECT_EQ(r.ints.at("part"), std::vector<std::int32_t>(s.triangles.size(), 3));
  ASSERT_EQ(r.floats.at("Points").size(), 3 * s.points.size());
  EXPECT_EQ(r.floats.at("Points")[3], s.points[1][0]);
}

TEST(VtkPolyData, DiscFanHasTheInscribedPolygonsArea) {
  // n triangles of apex angle 2π/n: area n/2 sin(2π/n) R², in the plane of e1, e2 (here tilted)
  const double r = 2.0;
  const int n = 24;
  const VtkSurface d = disc_surface({1, 2, 3}, {r, 0, 0}, {0, r * std::cos(0.3), r * std::sin(0.3)}, n, 1);
  double area = 0;
  for (const auto& t : d.triangles) {
    const auto &a = d.points[t[0]], &b = d.points[t[1]], &c = d.points[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                 w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    area += 0.5 * std::sqrt(std::pow(u[1] * w[2] - u[2] * w[1], 2) + std::pow(u[2] * w[0] - u[0] * w[2], 2) +
                            std::pow(u[0] * w[1] - u[1] * w[0], 2));
  }
  EXPECT_NEAR(area, 0.5 * n * std::sin(2 * std::numbers::pi / n) * r * r, 1e-5);  // float points
}

TEST(VtkCollection, ListsEveryFileWithItsTime) {
  const fs::path dir = scratch("pvd");
  write_pvd(dir / "flow.pvd", {{0.5, 0, "volume/flow_0001.vti"},
                               {0.5, 1, "volume/aircraft_0001.vtp"},
                               {1.25, 0, "volume/flow_0002.vti"}});
  std::ifstream in(dir / "flow.pvd");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::regex ds(R"re(<DataSet timestep="([^"]+)" group="" part="(\d)" file="([^"]+)"/>)re");
  std::vector<std::string> seen;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), ds); it != std::sregex_iterator(); ++it)
    seen.push_back((*it)[1].str() + "|" + (*it)[2].str() + "|" + (*it)[3].str());
  EXPECT_EQ(seen, (std::vector<std::string>{"0.5|0|volume/flow_0001.vti", "0.5|1|volume/aircraft_0001.vtp",
                                            "1.25|0|volume/flow_0002.vti"}));
  EXPECT_NE(text.find("type=\"Collection\""), std::string::npos);
}

TEST(VtkErrors, BadArraysAndUnwritableFoldersAreNamed) {
  const fs::path dir = scratch("errors");
  VtkImage im = linear_image();
  im.point_data[1].values.pop_back();
  try {
    write_vti(dir / "bad.vti", im);
    ADD_FAILURE() << "a short array was written";
  } catch (const gyro::core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("velocity"), std::string::npos) << e.what();
  }
  // a folder that does not exist (as one that is not writable): the message names the file
  try {
    write_vti(dir / "no_such_folder" / "flow.vti", linear_image());
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const gyro::core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("flow.vti"), std::string::npos) << e.what();
  }
}

TEST(VtkErrors, ADiskThatFillsUpIsReportedAndLeavesNoFile) {
  // A file-size limit (RLIMIT_FSIZE) makes write() fail with EFBIG past 4 KiB, as a full disk fails
  // with ENOSPC; SIGXFSZ is ignored so the write returns the error instead of ending the process.
  const fs::path dir = scratch("full");
  VtkImage big = linear_image();
  big.dims = {40, 40, 40};
  big.point_data = {{"f", 1, std::vector<float>(64000, 1.0f)}};
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  std::string what;
  try {
    write_vti(dir / "flow.vti", big);
  } catch (const gyro::core::ConfigError& e) {
    threw = true;
    what = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw);
  EXPECT_NE(what.find("flow.vti"), std::string::npos) << what;
  EXPECT_NE(what.find("disk may be full"), std::string::npos) << what;
  EXPECT_FALSE(fs::exists(dir / "flow.vti"));       // nothing that looks finished
  EXPECT_FALSE(fs::exists(dir / ".flow.vti.tmp"));  // and no leftover
}

}  // namespace
