// Airfoil tables and the analytic polar: reading, interpolation in α, Re and Mach, bad input.
#include "actuator/airfoil.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "core/constants.hpp"
#include "core/error.hpp"

using namespace gyro::actuator;

namespace {
using gyro::core::kDeg;
const std::string kNaca0015 =
    std::string(GYRO_SOURCE_DIR) + "/data/airfoils/naca0015_sheldahl_klimas_1981.txt";
const std::string kNaca0012 =
    std::string(GYRO_SOURCE_DIR) + "/data/airfoils/naca0012_sheldahl_klimas_1981.txt";

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    load_airfoil_table(path);
  } catch (const gyro::core::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

// The shipped table reproduces its source rows (SAND80-2114 via CACTUS alsectr.dat, NACA 0015).
TEST(AirfoilTable, ShippedNaca0015MatchesSourceRows) {
  const AirfoilTable t = load_airfoil_table(kNaca0015);
  EXPECT_EQ(t.name(), "NACA 0015");
  EXPECT_EQ(t.tables().size(), 7u);
  const auto c = t.at(10 * kDeg, 1.0e6, 0.0);  // row "10 1.0141 0.0152" of the Re 1e6 table
  EXPECT_NEAR(c.cl, 1.0141, 1e-12);
  EXPECT_NEAR(c.cd, 0.0152, 1e-12);
  const auto post = t.at(90 * kDeg, 2.0e6, 0.0);  // post-stall set: "90 0.0900 1.8000"
  EXPECT_NEAR(post.cl, 0.09, 1e-12);
  EXPECT_NEAR(post.cd, 1.80, 1e-12);
}

// The shipped NACA 0012 table (SAND80-2114, Re = 360 000) reproduces its source rows, on both sides:
// the stall (10°: 0.9811, 0.0184), the row its carrier listed as a second 15° (16°: 0.3792, 0.2100),
// the post-stall set (90°: 0.0700, 1.8000; −45° mirrored from 45°: 1.0850, 1.0750), and the only
// Reynolds number is held beyond it.
TEST(AirfoilTable, ShippedNaca0012MatchesSourceRows) {
  const AirfoilTable t = load_airfoil_table(kNaca0012);
  EXPECT_EQ(t.name(), "NACA 0012");
  ASSERT_EQ(t.tables().size(), 1u);
  const auto stall = t.at(10 * kDeg, 3.6e5, 0.0);
  EXPECT_NEAR(stall.cl, 0.9811, 1e-12);
  EXPECT_NEAR(stall.cd, 0.0184, 1e-12);
  const auto r16 = t.at(16 * kDeg, 3.6e5, 0.0);
  EXPECT_NEAR(r16.cl, 0.3792, 1e-12);
  EXPECT_NEAR(r16.cd, 0.2100, 1e-12);
  const auto r90 = t.at(90 * kDeg, 3.6e5, 0.0);
  EXPECT_NEAR(r90.cl, 0.07, 1e-12);
  EXPECT_NEAR(r90.cd, 1.80, 1e-12);
  const auto m45 = t.at(-45 * kDeg, 3.6e5, 0.0);
  EXPECT_NEAR(m45.cl, -1.0850, 1e-12);
  EXPECT_NEAR(m45.cd, 1.0750, 1e-12);
  EXPECT_NEAR(t.at(10 * kDeg, 2e6, 0.0).cl, 0.9811, 1e-12);  // one table: held at every Re
}

// A symmetric section: cl odd and cd even in α, over the whole circle, and −180° ≡ 180°.
TEST(AirfoilTable, SymmetricSectionIsMirrored) {
  const AirfoilTable t = load_airfoil_table(kNaca0015);
  for (double a : {3.0, 12.5, 27.0, 44.0, 91.0, 150.0, 179.0}) {
    const auto p = t.at(a * kDeg, 7e5, 0.0), m = t.at(-a * kDeg, 7e5, 0.0);
    EXPECT_NEAR(p.cl, -m.cl, 1e-12) << a;
    EXPECT_NEAR(p.cd, m.cd, 1e-12) << a;
  }
  EXPECT_NEAR(t.at(std::numbers::pi, 1e6, 0).cd, t.at(-std::numbers::pi, 1e6, 0).cd, 1e-12);
  EXPECT_NEAR(t.at(370 * kDeg, 1e6, 0).cl, t.at(10 * kDeg, 1e6, 0).cl, 1e-12);  // wraps
}

// Linear in α between rows; linear in log Re between tables; held outside the Re range.
TEST(AirfoilTable, InterpolatesInAlphaAndLogReynolds) {
  const AirfoilTable t = load_airfoil_table(kNaca0015);
  const auto mid = t.at(10.5 * kDeg, 1.0e6, 0.0);  // rows 10 (1.0141) and 11 (1.0686)
  EXPECT_NEAR(mid.cl, 0.5 * (1.0141 + 1.0686), 1e-12);
  const double re = std::sqrt(1.0e6 * 2.0e6);  // half-way in log Re: the mean of the two tables
  EXPECT_NEAR(t.at(12 * kDeg, re, 0).cl, 0.5 * (1.0971 + 1.1667), 1e-12);
  EXPECT_NEAR(t.at(12 * kDeg, 1e3, 0).cl, 0.5936, 1e-12);  // below 1.6e5: the lowest table
  EXPECT_NEAR(t.at(12 * kDeg, 1e9, 0).cl, 1.2591, 1e-12);  // above 1e7: the highest
}

// Only Mach-0 data: Prandtl–Glauert scales cl by 1/√(1 − M²), leaves cd.
TEST(AirfoilTable, PrandtlGlauertWithoutMachData) {
  const AirfoilTable t = load_airfoil_table(kNaca0015);
  const auto c0 = t.at(5 * kDeg, 1e6, 0.0), c5 = t.at(5 * kDeg, 1e6, 0.5);
  EXPECT_NEAR(c5.cl, c0.cl / std::sqrt(0.75), 1e-12);
  EXPECT_NEAR(c5.cd, c0.cd, 1e-12);
}

// Two Mach groups: linear in Mach between them; Prandtl–Glauert from the nearest beyond.
TEST(AirfoilTable, InterpolatesInMach) {
  const std::string path = write_temp("mach.txt",
                                      "name two-mach\nsymmetric true\n"
                                      "table reynolds 1e6 mach 0\n0 0 0.01\n10 1.0 0.02\n180 0 0.03\n"
                                      "table reynolds 1e6 mach 0.6\n0 0 0.01\n10 1.4 0.04\n180 0 0.03\n");
  const AirfoilTable t = load_airfoil_table(path);
  EXPECT_NEAR(t.at(10 * kDeg, 1e6, 0.3).cl, 1.2, 1e-12);
  EXPECT_NEAR(t.at(10 * kDeg, 1e6, 0.3).cd, 0.03, 1e-12);
  EXPECT_NEAR(t.at(10 * kDeg, 1e6, 0.7).cl, 1.4 * std::sqrt(1 - 0.36) / std::sqrt(1 - 0.49), 1e-12);
}

// Bad files stop with the file, the line and what was expected.
TEST(AirfoilTable, BadInputNamesFileAndLine) {
  EXPECT_NE(error_of("/nonexistent/foil.txt").find("no such file"), std::string::npos);
  const auto order = write_temp(
      "order.txt", "symmetric true\ntable reynolds 1e6 mach 0\n0 0 0.01\n5 0.5 0.01\n4 0.4 0.01\n");
  EXPECT_NE(error_of(order).find("order.txt:5: alpha must increase"), std::string::npos) << error_of(order);
  const auto range =
      write_temp("range.txt", "symmetric false\ntable reynolds 1e6 mach 0\n-90 0 0.01\n90 0 0.01\n");
  EXPECT_NE(error_of(range).find("does not cover -180..180"), std::string::npos) << error_of(range);
  const auto early = write_temp("early.txt", "0 0 0.01\n");
  EXPECT_NE(error_of(early).find("early.txt:1: data row before"), std::string::npos);
  const auto cols = write_temp("cols.txt", "table reynolds 1e6 mach 0\n0 0.1\n");
  EXPECT_NE(error_of(cols).find("cols.txt:2: expected 'alpha_deg cl cd"), std::string::npos);
  const auto head = write_temp("head.txt", "table re 1e6\n");
  EXPECT_NE(error_of(head).find("head.txt:1: expected 'table reynolds"), std::string::npos);
}

// Analytic polar: lift slope below stall, flat plate past it, drag never drops at stall.
TEST(AnalyticPolar, LinearRangeStallAndFlatPlate) {
  AnalyticPolarParams p;
  p.lift_slope_per_rad = 5.75;
  p.cl_max = 1.15;
  const AnalyticPolar polar(p);
  EXPECT_NEAR(polar.at(0.1, 1e6, 0).cl, 0.575, 1e-12);
  EXPECT_NEAR(polar.at(0.1, 1e6, 0).cd, p.delta0 + p.delta1 * 0.1 + p.delta2 * 0.01, 1e-12);
  const double stall = p.cl_max / p.lift_slope_per_rad;
  EXPECT_GE(polar.at(stall + 1e-6, 1e6, 0).cd, polar.at(stall - 1e-6, 1e6, 0).cd - 1e-9);
  EXPECT_NEAR(polar.at(std::numbers::pi / 2, 1e6, 0).cd, p.delta0 + 2.0, 1e-12);  // Hoerner: 2 at 90°
  EXPECT_NEAR(polar.at(std::numbers::pi / 4, 1e6, 0).cl, 1.0, 1e-12);             // sin 2α at 45°
  p.compressible = true;
  EXPECT_NEAR(AnalyticPolar(p).at(0.1, 1e6, 0.6).cl, 0.575 / 0.8, 1e-12);
}
