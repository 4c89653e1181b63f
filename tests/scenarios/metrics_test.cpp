// tests/scenarios/metrics_test.cpp ↔ scenarios/flight_metrics.hpp: the jump and glide figures read off
// synthetic flights whose apex, sink, climb and glide are known by construction; the sweep table's
// figures (scenarios/flight_plots.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scenarios/flight_metrics.hpp"
#include "scenarios/flight_plots.hpp"

using namespace gyro::scenarios;
using nlohmann::json;

namespace {
// A jump: liftoff at 1 s, rising as 3 sin(π(t−1)/2) to an apex of 3 m at t = 2 s, sinking back to
// 1.5 m at t = 3 s (a cosine), then climbing at 1 m/s to t = 10 s. Samples every 0.05 s.
std::vector<FlightSample> jump_trace() {
  std::vector<FlightSample> s;
  for (int k = 0; k <= 200; ++k) {
    const double t = k / 20.0;  // exact at whole and half seconds
    double h = 0, vz = 0;
    if (t >= 1 && t <= 2) {
      h = 3 * std::sin(M_PI * (t - 1) / 2), vz = 1.5 * M_PI * std::cos(M_PI * (t - 1) / 2);
    } else if (t > 2 && t <= 3) {
      h = 2.25 + 0.75 * std::cos(M_PI * (t - 2)), vz = -0.75 * M_PI * std::sin(M_PI * (t - 2));
    } else if (t > 3) {
      h = 1.5 + (t - 3), vz = 1.0;
    }
    s.push_back({t, 10 * t, h, 10.0, vz, 420 - 5 * t, false, {}});
  }
  return s;
}

TEST(FlightMetrics, JumpApexSinkAndClimb) {
  const json events = json::array({{{"event", "liftoff"}, {"time_s", 1.0}, {"distance_m", 10.0}}});
  const json m = flight_metrics(jump_trace(), events, std::nullopt);
  ASSERT_TRUE(m.contains("jump"));
  const json& j = m["jump"];
  EXPECT_DOUBLE_EQ(j["liftoff_distance_m"].get<double>(), 10.0);
  // the apex is found where vz changes sign: within one sample (0.05 s) of t = 2 s, at 3 m ± 0.01
  EXPECT_NEAR(j["apex_time_s"].get<double>(), 2.0, 0.051);
  EXPECT_NEAR(j["apex_height_m"].get<double>(), 3.0, 0.01);
  EXPECT_NEAR(j["min_height_after_apex_m"].get<double>(), 1.5, 1e-9);
  EXPECT_NEAR(j["min_height_time_s"].get<double>(), 3.0, 1e-9);
  EXPECT_NEAR(j["lowest_rotor_rpm_airborne"].get<double>(), 420 - 5 * 10.0, 1e-9);
  EXPECT_FALSE(j["touched_ground_again"].get<bool>());
  // climbing above 0.2 m/s from just after the sink's bottom (3.05 s) to the end
  EXPECT_NEAR(j["steady_climb_from_s"].get<double>(), 3.05, 1e-9);
  EXPECT_NEAR(j["time_to_steady_climb_s"].get<double>(), 2.05, 1e-9);
  EXPECT_FALSE(m.contains("engine_failure"));
}

// A glide: engine failure at t = 0 at 15 m climbing at 2 m/s, a parabolic apex at 1 s (16 m), then
// after a 1 s transition a steady glide at vx = 20 m/s, vz = −6 m/s (ratio 3.33) to touchdown at 4.5 s.
TEST(FlightMetrics, GlideAfterAnEngineFailure) {
  std::vector<FlightSample> s;
  for (int k = 0; k <= 100; ++k) {
    const double t = k / 20.0;  // exact at whole and half seconds
    double h, vz;
    if (t <= 2) {
      h = 15 + 2 * t - t * t, vz = 2 - 2 * t;  // apex 16 m at 1 s, vz = −2 at 2 s
    } else {
      h = 15 - 6 * (t - 2), vz = -6;
    }
    const double vx = t < 2 ? 22 - t : 20;
    s.push_back({t, 100 + 20 * t, h, vx, t > 2 ? -6.0 : vz, 380, false, {}});
  }
  const json events = json::array({{{"event", "liftoff"}, {"time_s", -5.0}, {"distance_m", 0.0}},
                                   {{"event", "engine_failure"}, {"time_s", 0.0}},
                                   {{"event", "touchdown"},
                                    {"time_s", 4.5},
                                    {"distance_m", 190.0},
                                    {"vertical_speed_m_s", -5.8},
                                    {"ground_speed_m_s", 19.5}}});
  const json m = flight_metrics(s, events, 0.0);
  const json& e = m["engine_failure"];
  EXPECT_DOUBLE_EQ(e["height_m"].get<double>(), 15.0);
  EXPECT_NEAR(e["max_height_after_m"].get<double>(), 16.0, 1e-9);
  EXPECT_NEAR(e["max_height_time_s"].get<double>(), 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(e["touchdown_time_s"].get<double>(), 4.5);
  EXPECT_DOUBLE_EQ(e["touchdown_vertical_speed_m_s"].get<double>(), -5.8);
  EXPECT_DOUBLE_EQ(e["distance_after_failure_m"].get<double>(), 90.0);  // 190 − 100
  // the steady part runs 2.05 … 3.45 s (it ends 1 s before touchdown): 1.4 s, under the 2 s it needs
  EXPECT_TRUE(e["steady_glide"].is_null());
  // with the touchdown 2 s later the window reaches 2 s and the ratio is vx/−vz = 20/6
  json later = events;
  later[2]["time_s"] = 6.5;
  for (int k = 101; k <= 140; ++k) {
    const double t = k / 20.0;  // exact at whole and half seconds
    s.push_back({t, 100 + 20 * t, 15 - 6 * (t - 2), 20.0, -6.0, 380, false, {}});
  }
  const json g = flight_metrics(s, later, 0.0)["engine_failure"]["steady_glide"];
  ASSERT_FALSE(g.is_null());
  EXPECT_NEAR(g["glide_ratio"].get<double>(), 20.0 / 6.0, 1e-9);
}
}  // namespace

// The sweep table's figures: nested ones are found by their dotted names, a null or missing one is
// an empty cell (nullptr), and a sweep with an engine failure plots the failure's figures instead of
// the takeoff's.
TEST(SweepFigures, NestedLookupAndTheFiguresPlotted) {
  const json takeoff = {{"ground_run_m", 126.4}, {"liftoff_speed_m_s", nullptr}};
  const json failure = {
      {"ground_run_m", 120.0},
      {"engine_failure", {{"touchdown_vertical_speed_m_s", -3.5}, {"steady_glide", {{"glide_ratio", 3.1}}}}}};
  ASSERT_NE(sweep_figure(takeoff, "ground_run_m"), nullptr);
  EXPECT_DOUBLE_EQ(sweep_figure(takeoff, "ground_run_m")->get<double>(), 126.4);
  EXPECT_EQ(sweep_figure(takeoff, "liftoff_speed_m_s"), nullptr);                        // null
  EXPECT_EQ(sweep_figure(takeoff, "engine_failure.steady_glide.glide_ratio"), nullptr);  // missing block
  ASSERT_NE(sweep_figure(failure, "engine_failure.steady_glide.glide_ratio"), nullptr);
  EXPECT_DOUBLE_EQ(sweep_figure(failure, "engine_failure.steady_glide.glide_ratio")->get<double>(), 3.1);
  EXPECT_EQ(sweep_figure(failure, "engine_failure.steady_glide.glide_ratio.x"), nullptr);  // not an object

  const auto plotted = [](const std::vector<SweepFigure>& f) {
    std::vector<std::string> p;
    for (const auto& x : f)
      if (x.plotted) p.emplace_back(x.path);
    return p;
  };
  const auto only_takeoff = plotted(sweep_figures({takeoff}));
  ASSERT_EQ(only_takeoff.size(), 4u);
  EXPECT_EQ(only_takeoff[0], "ground_run_m");
  const auto with_failure = plotted(sweep_figures({takeoff, failure}));
  ASSERT_EQ(with_failure.size(), 4u);
  EXPECT_EQ(with_failure[0], "engine_failure.touchdown_vertical_speed_m_s");
  EXPECT_EQ(with_failure[3], "engine_failure.steady_glide.glide_ratio");
}

// The rotor's energy account is read from the last clutch release on: a synthetic rotor driven until
// 1 s (drive work 2 kJ/s), then giving 10 kJ/s aerodynamically and 1 kJ/s to friction while its
// kinetic energy falls 10.5 kJ/s — so the balance is off by 0.5/10.5 of the drop, exactly.
TEST(FlightMetrics, RotorEnergyFromTheClutchRelease) {
  std::vector<FlightSample> s;
  for (int k = 0; k <= 60; ++k) {
    const double t = k / 20.0;
    FlightSample x{t, 0, 0, 0, 0, 400, t < 1.0, {}};
    const double after = std::max(0.0, t - 1.0);
    x.energy.kinetic = 100e3 - 10.5e3 * after;
    x.energy.drive = 2e3 * std::min(t, 1.0);
    x.energy.aero = 10e3 * after, x.energy.friction = 1e3 * after;
    x.energy.thrust = 4e3 * after, x.energy.air = 5e3 * after, x.energy.profile = 1e3 * after;
    s.push_back(x);
  }
  const json e = flight_metrics(s, json::array(), std::nullopt)["rotor_energy"];
  EXPECT_DOUBLE_EQ(e["from_s"].get<double>(), 1.0);  // the first row with the clutch out
  EXPECT_DOUBLE_EQ(e["to_s"].get<double>(), 3.0);
  EXPECT_NEAR(e["kinetic_energy_drop_j"].get<double>(), 21e3, 1e-6);
  EXPECT_NEAR(e["drive_work_j"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(e["aero_work_j"].get<double>(), 20e3, 1e-6);
  EXPECT_NEAR(e["thrust_work_j"].get<double>(), 8e3, 1e-6);
  EXPECT_NEAR(e["balance_error"].get<double>(), 1.0 / 21.0, 1e-12);
}
