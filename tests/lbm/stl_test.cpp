// tests/lbm/stl_test.cpp ↔ lbm/stl: reading binary and ASCII STL, and the ray-parity inside test
// against shapes whose inside is known exactly.
#include "lbm/stl.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/error.hpp"

using namespace gyro;
namespace fs = std::filesystem;

namespace {
using P = std::array<double, 3>;
std::vector<lbm::Triangle> octahedron() {  // |x| + |y| + |z| ≤ 1
  std::vector<lbm::Triangle> t;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) t.push_back({{P{double(sx), 0, 0}, P{0, double(sy), 0}, P{0, 0, double(sz)}}});
  return t;
}
std::vector<lbm::Triangle> cube() {  // [−1, 1]³, two triangles per face
  std::vector<lbm::Triangle> t;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) {
      auto corner = [&](double u, double v) {
        P p{};
        p[std::size_t(axis)] = side, p[std::size_t((axis + 1) % 3)] = u, p[std::size_t((axis + 2) % 3)] = v;
        return p;
      };
      t.push_back({{corner(-1, -1), corner(1, -1), corner(1, 1)}});
      t.push_back({{corner(-1, -1), corner(1, 1), corner(-1, 1)}});
    }
  return t;
}
fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("gyro_stl_" + std::to_string(::getpid()) + "_" + name);
}
void write_binary(const fs::path& f, const std::vector<lbm::Triangle>& tris) {
  std::ofstream out(f, std::ios::binary);
  char header[80] = {};
  out.write(header, 80);
  const std::uint32_t n = std::uint32_t(tris.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    float rec[12] = {};
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 3; ++a) rec[3 + 3 * v + a] = float(t.v[std::size_t(v)][std::size_t(a)]);
    out.write(reinterpret_cast<const char*>(rec), 48);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
}
void write_ascii(const fs::path& f, const std::vector<lbm::Triangle>& tris) {
  std::ofstream out(f);
  out << "solid test\n";
  for (const auto& t : tris) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (const auto& v : t.v) out << "   vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid test\n";
}
}  // namespace

// Random points against the exact inside condition, away from the surface by 1e-6 (round-off).
TEST(Stl, BinaryCubeAndAsciiOctahedronInsideTests) {
  const fs::path fb = temp("cube.stl"), fa = temp("octa.stl");
  write_binary(fb, cube());
  write_ascii(fa, octahedron());
  const lbm::MeshInside c(lbm::load_stl(fb.string())), o(lbm::load_stl(fa.string()));
  EXPECT_EQ(c.size(), 12u);
  EXPECT_EQ(o.size(), 8u);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  int checked = 0;
  for (int n = 0; n < 20000; ++n) {
    const P p{u(rng), u(rng), u(rng)};
    const double dc = std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])}) - 1.0;
    const double doct = std::abs(p[0]) + std::abs(p[1]) + std::abs(p[2]) - 1.0;
    if (std::abs(dc) > 1e-6) {
      EXPECT_EQ(c.contains(p), dc < 0) << p[0] << " " << p[1] << " " << p[2];
    }
    if (std::abs(doct) > 1e-6) {
      EXPECT_EQ(o.contains(p), doct < 0) << p[0] << " " << p[1] << " " << p[2];
    }
    ++checked;
  }
  // points on the grid lines through the vertices and edges (where a careless ray counts twice)
  EXPECT_TRUE(o.contains({0.0, 0.0, 0.0}));
  EXPECT_TRUE(o.contains({-0.5, 0.0, 0.0}));
  EXPECT_TRUE(c.contains({-0.5, 0.0, 0.0}));
  EXPECT_FALSE(c.contains({-0.5, 1.0 + 1e-3, 0.0}));
  fs::remove(fb);
  fs::remove(fa);
  EXPECT_EQ(checked, 20000);
}

TEST(Stl, BadFilesSayWhatIsWrong) {
  const fs::path f = temp("bad.stl");
  {
    std::ofstream out(f);
    out << "this is not an stl file at all, not binary either";
  }
  try {
    lbm::load_stl(f.string());
    ADD_FAILURE() << "no error";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("neither a binary STL"), std::string::npos) << e.what();
  }
  EXPECT_THROW(lbm::load_stl((f.string() + ".missing")), core::ConfigError);
  fs::remove(f);
}

// The bad-input list of issue 9: zero triangles, a degenerate one, a surface with a hole, a folder
// passed as the file — each named with what is wrong.
TEST(Stl, EmptyDegenerateAndOpenMeshesAreRefused) {
  auto message = [](const std::vector<lbm::Triangle>& tris) {
    const fs::path f = temp("case.stl");
    write_ascii(f, tris);
    std::string what = "accepted";
    try {
      (void)lbm::load_stl(f.string());
    } catch (const core::ConfigError& e) {
      what = e.what();
    }
    fs::remove(f);
    return what;
  };
  EXPECT_NE(message({}).find("0 triangles"), std::string::npos) << message({});
  auto cube_mesh = cube();
  EXPECT_EQ(message(cube_mesh), "accepted");  // the closed cube itself passes
  auto degenerate = cube_mesh;
  degenerate[3].v[1] = degenerate[3].v[0];  // two vertices coincide
  EXPECT_NE(message(degenerate).find("triangle 3 is degenerate"), std::string::npos) << message(degenerate);
  auto holed = cube_mesh;
  holed.erase(holed.begin() + 5);  // one face half open
  const std::string open = message(holed);
  EXPECT_NE(open.find("not a closed surface: 3 edge(s)"), std::string::npos) << open;
  try {
    (void)lbm::load_stl(fs::temp_directory_path().string());
    ADD_FAILURE() << "a folder was read as an STL file";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
}
