// tests/scenarios/takeoff_slow_test.cpp ↔ scenarios/classic_takeoff.toml: the coupled takeoff against
// public light-gyroplane data (issue 5). About 3 minutes on 2 cores: label `slow`.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {
/// Runs the classic takeoff with `args` into a fresh folder; its summary.
nlohmann::json run_takeoff(const fs::path& out, const std::string& args) {
  fs::remove_all(out);
  const std::string cmd = std::string(GYROSIM_EXE) + " run " + GYRO_SOURCE_DIR +
                          "/scenarios/classic_takeoff.toml " + args + " --out " + out.string();
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  std::ifstream in(out / "summary.json");
  return nlohmann::json::parse(in);
}

/// The takeoff against public light-gyroplane data.
void expect_plausible_takeoff(const nlohmann::json& s) {
  ASSERT_FALSE(s["liftoff_time_s"].is_null()) << "no liftoff";
  // Lift-off speed 60–110 km/h and ground run 30–400 m (issue 5; Trendak Tercel manual: lift-off about
  // 85–90 km/h; MT-03 data: take-off roll of the order of 60–300 m, DESIGN.md §11).
  const double v_kmh = 3.6 * s["liftoff_airspeed_m_s"].get<double>();
  EXPECT_GE(v_kmh, 60.0);
  EXPECT_LE(v_kmh, 110.0);
  const double run = s["ground_run_m"].get<double>();
  EXPECT_GE(run, 30.0);
  EXPECT_LE(run, 400.0);
  // The rotor spins up from the 200 rpm pre-rotation during the ground run (autorotation).
  EXPECT_GT(s["liftoff_rotor_rpm"].get<double>(), 250.0);
  // It reaches a steady autorotation in the climb: over the last second the rotor speed changes by
  // less than 2 % of itself per second (a spin-up or run-down would be tens of rpm per second).
  ASSERT_TRUE(s.contains("climb_rotor_rpm"));
  const double rpm = s["climb_rotor_rpm"].get<double>(), rate = s["climb_rotor_rpm_rate_rpm_s"].get<double>();
  EXPECT_LT(std::abs(rate), 0.02 * rpm) << rpm << " rpm changing at " << rate << " rpm/s";
  EXPECT_TRUE(s["airborne_at_end"].get<bool>());
}
}  // namespace

TEST(ClassicTakeoff, PlausibleAgainstLightGyroplaneData) {
  const fs::path out = fs::temp_directory_path() / ("gyrosim_takeoff_" + std::to_string(::getpid()));
  const auto s = run_takeoff(out, "");
  std::cout << s.dump(2) << "\n";
  expect_plausible_takeoff(s);
  fs::remove_all(out);
}

// The same takeoff in 6-DOF, the pilot holding the wings level (roll PID) and damping the pitch (PD,
// its stick added to the φ_R strategy): the same plausibility criteria, and the aircraft stays under
// control — within 10° of wings level after liftoff, its fuselage re-voxelised as it pitches up to
// its climb attitude, the mass those moves add or remove under 1e-4 of the domain's. About 2 minutes.
TEST(ClassicTakeoff, SixDofWithThePilotHoldingTheAttitude) {
  const fs::path out = fs::temp_directory_path() / ("gyrosim_takeoff6_" + std::to_string(::getpid()));
  const auto s = run_takeoff(out,
                             "--set 'freedom=\"6dof\"' --set pilot.roll_hold.integral_gain_per_s=0.5 "
                             "--set pilot.pitch_hold.gain=1 --set 'outputs.frames=[]'");
  expect_plausible_takeoff(s);
  if (s["liftoff_time_s"].is_null()) return;
  EXPECT_EQ(s["liftoffs"].get<int>(), 1);  // no bounce: it flew off and stayed up
  EXPECT_GT(s["fuselage_revoxelisations"].get<int>(), 0);
  EXPECT_LT(std::abs(s["fuselage_mass_change"]["relative_to_domain"].get<double>()), 1e-4);
  // wings level within 10° from liftoff to the end
  std::ifstream h(out / "history.csv");
  std::string line;
  std::getline(h, line);
  std::vector<std::string> names;
  {
    std::stringstream hs(line);
    for (std::string n; std::getline(hs, n, ',');) names.push_back(n);
  }
  const auto col = [&](const std::string& n) {
    return std::size_t(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const std::size_t t_col = col("t_s"), roll_col = col("roll_deg");
  ASSERT_LT(roll_col, names.size());
  const double t_lift = s["liftoff_time_s"].get<double>();
  double worst = 0.0;
  while (std::getline(h, line)) {
    std::stringstream ls(line);
    std::vector<double> v;
    for (std::string x; std::getline(ls, x, ',');) v.push_back(std::stod(x));
    if (v[t_col] >= t_lift) worst = std::max(worst, std::abs(v[roll_col]));
  }
  EXPECT_LT(worst, 10.0);
  fs::remove_all(out);
}
