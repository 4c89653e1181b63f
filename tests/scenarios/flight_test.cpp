// tests/scenarios/flight_test.cpp ↔ scenarios/schedule, aircraft, flight_scenario, flight_run: control
// schedules, the checks on aircraft and scenario files, and the sweep's axes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/error.hpp"
#include "scenarios/aircraft.hpp"
#include "scenarios/flight_run.hpp"
#include "scenarios/flight_scenario.hpp"
#include "scenarios/schedule.hpp"
#include "support/config_error.hpp"

using namespace gyro;
using namespace gyro::scenarios;

namespace {
const std::string kAircraft = std::string(GYRO_SOURCE_DIR) + "/scenarios/aircraft/demo_gyroplane.toml";

using test::config_error;
}  // namespace

// Piecewise-linear interpolation, held outside the points: exact by construction of the values used.
TEST(Schedule, InterpolatesAndHoldsTheEnds) {
  const Schedule s({{1.0, 0.0}, {3.0, 10.0}, {4.0, 10.0}, {5.0, 0.0}});
  EXPECT_DOUBLE_EQ(s.at(0.0), 0.0);
  EXPECT_DOUBLE_EQ(s.at(2.0), 5.0);
  EXPECT_DOUBLE_EQ(s.at(3.5), 10.0);
  EXPECT_DOUBLE_EQ(s.at(4.75), 2.5);
  EXPECT_DOUBLE_EQ(s.at(100.0), 0.0);
  const Schedule r = Schedule::ramp(1.0, 7.5, 0.0, 20.0);  // the seed's φ_R strategy
  EXPECT_DOUBLE_EQ(r.at(0.5), 0.0);
  EXPECT_DOUBLE_EQ(r.at(1.0 + 7.5 / 2), 10.0);
  EXPECT_DOUBLE_EQ(r.at(9.0), 20.0);
  EXPECT_DOUBLE_EQ(Schedule(3.0).at(-5.0), 3.0);
}

TEST(Schedule, ReadsEveryFormInSiAndRejectsTimeGoingBackwards) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  toml::table t = toml::parse(R"(
    a = 12.0
    b = { value_deg = 3.0 }
    c = { points_deg = [[0, 0], [2, 10]] }
    d = { start_s = 1.0, ramp_time_s = 4.0, from_deg = 0.0, to_deg = 20.0 }
    e = { points_deg = [[0, 0], [2, 10], [1, 5]] }
    f = { value_deg = 1.0, to_deg = 3.0, ramp_time_s = 1.0 }
    g = { points_deg = [[0, 0], [1, 90]] }
  )");
  ParamReader p(t, "test.toml", "controls.");
  EXPECT_NEAR(read_schedule(p, "a", "deg", 0, -45, 45, kDeg).at(0), 12 * kDeg, 1e-15);
  EXPECT_NEAR(read_schedule(p, "b", "deg", 0, -45, 45, kDeg).at(0), 3 * kDeg, 1e-15);
  EXPECT_NEAR(read_schedule(p, "c", "deg", 0, -45, 45, kDeg).at(1), 5 * kDeg, 1e-15);
  EXPECT_NEAR(read_schedule(p, "d", "deg", 0, -45, 45, kDeg).at(3), 10 * kDeg, 1e-15);
  EXPECT_NEAR(read_schedule(p, "missing", "deg", 2, -45, 45, kDeg).at(7), 2 * kDeg, 1e-15);
  const std::string back = config_error([&] { read_schedule(p, "e", "deg", 0, -45, 45, kDeg); });
  EXPECT_NE(back.find("controls.e.points_deg"), std::string::npos) << back;
  EXPECT_NE(back.find("backwards"), std::string::npos) << back;
  EXPECT_NE(config_error([&] { read_schedule(p, "f", "deg", 0, -45, 45, kDeg); }).find("exactly one"),
            std::string::npos);
  const std::string range = config_error([&] { read_schedule(p, "g", "deg", 0, -45, 45, kDeg); });
  EXPECT_NE(range.find("allowed: -45 … 45"), std::string::npos) << range;
}

TEST(Aircraft, DemoGyroplaneReadsWithTheFiguresOfTheDesignCard) {
  toml::table t = load_toml(kAircraft);
  const Aircraft a = read_aircraft(t, kAircraft);
  EXPECT_DOUBLE_EQ(a.mass.mass_kg, 450.0);           // DESIGN.md §11: MTOW about 450 kg
  EXPECT_DOUBLE_EQ(a.rotor.geometry.radius_m, 4.2);  // rotor diameter 8.4 m
  EXPECT_EQ(a.rotor.geometry.blades, 2);
  EXPECT_DOUBLE_EQ(a.propeller.geometry.radius_m, 0.86);  // propeller 1.72 m
  EXPECT_EQ(a.propeller.geometry.blades, 3);
  EXPECT_EQ(a.gear.size(), 3u);
  // the fuselage holds its own centre and not a point beyond its nose
  EXPECT_TRUE(a.fuselage_contains(core::Vec3(0.1, 0, 0)));
  EXPECT_FALSE(a.fuselage_contains(core::Vec3(1.8, 0, 0)));
}

TEST(Aircraft, OneThatCannotFlyStopsWithAClearMessage) {
  auto error_for = [](const std::function<void(toml::table&)>& edit) {
    toml::table t = load_toml(kAircraft);
    edit(t);
    return config_error([&] { read_aircraft(t, kAircraft); });
  };
  const std::string no_rotor = error_for([](toml::table& t) { t.erase("rotor"); });
  EXPECT_NE(no_rotor.find("'rotor'"), std::string::npos) << no_rotor;
  const std::string mass =
      error_for([](toml::table& t) { t["mass"].as_table()->insert_or_assign("mass_kg", 0.0); });
  EXPECT_NE(mass.find("mass.mass_kg"), std::string::npos) << mass;
  // every gear point moved 3 m forward: the c.g. lies behind the footprint and the aircraft tips over
  const std::string cg = error_for([](toml::table& t) {
    for (auto& g : *t["gear"].as_array()) {
      auto& pos = *g.as_table()->get("position_m")->as_array();
      pos.replace(pos.begin(), *pos[0].value<double>() + 3.0);
    }
  });
  EXPECT_NE(cg.find("footprint"), std::string::npos) << cg;
  const std::string unknown =
      error_for([](toml::table& t) { t["rotor"].as_table()->insert("colour", "red"); });
  EXPECT_NE(unknown.find("rotor.colour"), std::string::npos) << unknown;
  const std::string table = error_for(
      [](toml::table& t) { t["rotor"].as_table()->insert_or_assign("airfoil", "no_such_file.txt"); });
  EXPECT_NE(table.find("rotor.airfoil"), std::string::npos) << table;
}

TEST(Sweep, AxisFromToStepInclusive) {
  const SweepAxis a = parse_sweep_axis("controls.rotor_pitch.ramp_time_s=4:12:1");
  EXPECT_EQ(a.key, "controls.rotor_pitch.ramp_time_s");
  ASSERT_EQ(a.values.size(), 9u);
  EXPECT_DOUBLE_EQ(a.values.front(), 4.0);
  EXPECT_DOUBLE_EQ(a.values.back(), 12.0);
  EXPECT_EQ(parse_sweep_axis("k=0.1:0.3:0.1").values.size(), 3u);  // 0.3 reached despite round-off
  for (const char* bad : {"k=4:12", "k=12:4:1", "k=4:12:0", "=1:2:1", "k=a:2:1", "k4:12:1"})
    EXPECT_NE(config_error([&] { parse_sweep_axis(bad); }).find("KEY=A:B:STEP"), std::string::npos) << bad;
}

// A fuselage part from an STL file (ASCII octahedron |x| + |y| + |z| ≤ 1 in mm, scaled by 0.001 and
// by its 1000-mm vertices to 1 m), moved to centre_m: inside exactly where the shape is.
TEST(Aircraft, FuselageFromAnStlFile) {
  const std::string stl = (std::filesystem::temp_directory_path() / "gyro_flight_octa.stl").string();
  {
    std::ofstream out(stl);
    out << "solid octa\n";
    for (int sx : {-1, 1})
      for (int sy : {-1, 1})
        for (int sz : {-1, 1})
          out << "facet normal 0 0 0\nouter loop\nvertex " << 1000 * sx << " 0 0\nvertex 0 " << 1000 * sy
              << " 0\nvertex 0 0 " << 1000 * sz << "\nendloop\nendfacet\n";
    out << "endsolid octa\n";
  }
  toml::table t = load_toml(kAircraft);
  toml::array parts;
  parts.push_back(toml::table{
      {"shape", "stl"}, {"file", stl}, {"scale", 0.001}, {"centre_m", toml::array{0.5, 0.0, 0.0}}});
  t["fuselage"].as_table()->insert_or_assign("parts", parts);
  const Aircraft a = read_aircraft(t, kAircraft);
  EXPECT_TRUE(a.fuselage_contains(core::Vec3(1.45, 0, 0)));
  EXPECT_FALSE(a.fuselage_contains(core::Vec3(1.55, 0, 0)));
  EXPECT_TRUE(a.fuselage_contains(core::Vec3(0.5, 0.3, 0.6)));
  EXPECT_FALSE(a.fuselage_contains(core::Vec3(0.5, 0.5, 0.6)));
  std::filesystem::remove(stl);
  // a missing file is named with its key
  parts.clear();
  parts.push_back(toml::table{{"shape", "stl"}, {"file", stl + ".gone"}});
  t["fuselage"].as_table()->insert_or_assign("parts", parts);
  const std::string e = config_error([&] { read_aircraft(t, kAircraft); });
  EXPECT_NE(e.find("fuselage.parts.file"), std::string::npos) << e;
}

// The shipped flight scenarios read completely (every key known, every range met), and the jump's
// aircraft_set reaches the aircraft: its pre-rotator holds 480 rpm instead of the demo's 200.
TEST(FlightScenarios, ShippedFilesReadAndAircraftSetApplies) {
  for (const char* name : {"classic_takeoff", "vertical_takeoff", "engine_failure", "glide"}) {
    // appended, not `std::string(…) + name + ".toml"`: GCC 12 -O3 reported that chain, inlined
    // here, as -Warray-bounds on std::string's own memcpy (a false positive, an error with -Werror)
    std::string file = GYRO_SOURCE_DIR "/scenarios/";
    file += name;
    file += ".toml";
    toml::table t = load_toml(file);
    EXPECT_EQ(config_error([&] { (void)read_flight_scenario(t, file); }), "") << name;
  }
  const std::string jump = std::string(GYRO_SOURCE_DIR) + "/scenarios/vertical_takeoff.toml";
  toml::table t = load_toml(jump);
  const FlightScenario f = read_flight_scenario(t, jump);
  EXPECT_NEAR(f.aircraft.rotor_speed.drive.limit_speed_rad_s * 60 / (2 * std::numbers::pi), 480.0, 1e-9);
  EXPECT_EQ(f.frames.at_events, (std::vector<std::string>{"liftoff", "max_height"}));
  toml::table bad = load_toml(jump);
  apply_override(bad, "aircraft_set=[\"rotor.nothing.here.x\"]");
  EXPECT_NE(config_error([&] { (void)read_flight_scenario(bad, jump); }).find("aircraft_set"),
            std::string::npos);
}

// The pilot's attitude hold: the stick opposes the error and its rate (a sign slip would double
// the roll instead of levelling it), stays within its limit, and the integral stops where its own
// term reaches the limit (no wind-up past it).
TEST(AttitudeHold, OpposesTheErrorWithinItsLimit) {
  AttitudeHold h;
  h.gain = 1.0, h.rate_gain_s = 0.3, h.integral_gain_per_s = 0.5, h.limit_rad = 0.2;
  h.target_rad = 0.05;
  EXPECT_NEAR(h.command_rad(0.15, 0.0, 0.0), -0.1, 1e-12);   // 0.1 rad too far: 0.1 rad back
  EXPECT_NEAR(h.command_rad(0.05, -0.2, 0.0), 0.06, 1e-12);  // on target, turning away at 0.2 rad/s
  EXPECT_NEAR(h.command_rad(0.05, 0.0, 0.1), -0.05, 1e-12);  // the integral's share
  EXPECT_NEAR(h.command_rad(2.0, 0.0, 0.0), -0.2, 1e-12);    // limited
  EXPECT_NEAR(h.command_rad(-2.0, 0.0, 0.0), 0.2, 1e-12);
  double integral = 0.0;
  h.integrate(0.15, 0.5, integral);
  EXPECT_NEAR(integral, 0.05, 1e-12);  // 0.1 rad for 0.5 s
  for (int k = 0; k < 100; ++k) h.integrate(1.0, 1.0, integral);
  EXPECT_NEAR(integral, 0.4, 1e-12);  // 0.5/s × 0.4 rad s = the 0.2 rad limit
}

// [pilot] in a scenario: read with its defaults in 6-DOF, refused in 3-DOF (no attitude to hold), a
// wrong key named.
TEST(FlightScenarios, PilotHoldsNeedSixDof) {
  const std::string file = std::string(GYRO_SOURCE_DIR) + "/scenarios/classic_takeoff.toml";
  toml::table t = load_toml(file);
  apply_override(t, "freedom=\"6dof\"");
  apply_override(t, "pilot.roll_hold.integral_gain_per_s=0.5");
  const FlightScenario f = read_flight_scenario(t, file);
  EXPECT_EQ(f.freedom, dynamics::Freedom::SixDof);
  ASSERT_TRUE(f.roll_hold.has_value());
  EXPECT_FALSE(f.pitch_hold.has_value());
  EXPECT_NEAR(f.roll_hold->rate_gain_s, 0.3, 1e-12);
  EXPECT_NEAR(f.roll_hold->integral_gain_per_s, 0.5, 1e-12);
  EXPECT_FALSE(f.roll_hold->from_liftoff);
  toml::table three = load_toml(file);
  apply_override(three, "pilot.pitch_hold.gain=1");
  EXPECT_NE(config_error([&] { (void)read_flight_scenario(three, file); }).find("pilot.pitch_hold"),
            std::string::npos);
  toml::table typo = load_toml(file);
  apply_override(typo, "freedom=\"6dof\"");
  apply_override(typo, "pilot.roll_hold.gian=1");
  EXPECT_NE(config_error([&] { (void)read_flight_scenario(typo, file); }).find("pilot.roll_hold.gian"),
            std::string::npos);
}
