// tests/scenarios/cli_test.cpp ↔ scenarios/main.cpp: the command line end to end.
#include "support/cli.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <vector>

#include "render/image.hpp"

namespace fs = std::filesystem;

namespace {

using Result = gyro::test::CliResult;
using gyro::test::fresh_dir;
using gyro::test::gyrosim;
using gyro::test::kScenarioData;

/// Removes this process's gyrosim_cli_<pid>* logs and run folders after the tests, unless one failed
/// (then they are kept to look at).
class RemoveRunFolders : public ::testing::Environment {
 public:
  void TearDown() override {
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    const std::string prefix = "gyrosim_cli_" + std::to_string(::getpid());
    std::vector<fs::path> mine;
    for (const auto& e : fs::directory_iterator(fs::temp_directory_path())) {
      const std::string name = e.path().filename().string();
      if (name == prefix + ".log" || name.rfind(prefix + "_", 0) == 0) mine.push_back(e.path());
    }
    for (const auto& p : mine) fs::remove_all(p);
  }
};
[[maybe_unused]] const auto* const kRemoveRunFolders =
    ::testing::AddGlobalTestEnvironment(new RemoveRunFolders);
}  // namespace

TEST(Cli, RunWritesResultAndResolvedScenario) {
  const fs::path out = fresh_dir("ok");
  const auto r = gyrosim("run " + kScenarioData + "tiny_couette.toml --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out / "result.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["case"], "couette");
  EXPECT_TRUE(j["passed"].get<bool>());
  EXPECT_TRUE(fs::exists(out / "scenario.resolved.toml"));
  // the defaults that were used are written out
  std::ifstream res(out / "scenario.resolved.toml");
  std::stringstream ss;
  ss << res.rdbuf();
  EXPECT_NE(ss.str().find("u_wall"), std::string::npos);
  // a finished result is not overwritten without being asked
  const auto again = gyrosim("run " + kScenarioData + "tiny_couette.toml --out " + out.string());
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("--overwrite"), std::string::npos) << again.err;
  EXPECT_EQ(gyrosim("run " + kScenarioData + "tiny_couette.toml --overwrite --out " + out.string()).code, 0);
  fs::remove_all(out);
}

TEST(Cli, BadInputNamesFileKeyAndRangeAndLeavesNoResult) {
  const fs::path out = fresh_dir("bad");
  auto r = gyrosim("run " + kScenarioData + "negative_width.toml --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("negative_width.toml:4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("params.width"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("4 … 4096"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "result.json"));
  r = gyrosim("run " + kScenarioData + "unknown_key.toml --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("widht"), std::string::npos) << r.err;
  // a time step that makes the inflow faster than the lattice speed limit: the message says which
  // speed, which dx and dt, and what dt would do
  r = gyrosim(
      "run " + std::string(GYRO_SOURCE_DIR) +
      "/scenarios/validation/cylinder.toml --set params.diameter_cells=20 --set params.dt_s=0.01 --out " +
      out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("cylinder.toml: key 'params.dt_s' = 0.01"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("peak inflow speed U_max 0.3 m/s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("dx = 0.005 m and dt = 0.01 s"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "result.json"));
  r = gyrosim("run " + kScenarioData + "tiny_couette.toml --set params.tau=0.4 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("params.tau"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "result.json"));
  fs::remove_all(out);
}

namespace {
/// history.csv as columns by name.
std::map<std::string, std::vector<double>> read_history(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string n; std::getline(hs, n, ',');) names.push_back(n);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::size_t k = 0;
    for (std::string v; std::getline(ls, v, ',') && k < names.size(); ++k)
      cols[names[k]].push_back(std::stod(v));
  }
  return cols;
}

/// Ground run (brakes off at 0.5 s, thrust ramped up until 0.8 s): m Δv_x = ∫ ΣF_x dt between history
/// rows from `from_s` on, trapezoidal. 2 %: the forces are sampled every 0.02 s, the integrator sees
/// them every step (~1–2 ms).
void expect_newton_on_the_ground_run(std::map<std::string, std::vector<double>>& h, double mass,
                                     double from_s = 0.9) {
  const auto& t = h["t_s"];
  std::size_t n_checked = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (t[k - 1] < from_s) continue;
    auto fx = [&](std::size_t i) {
      return h["rotor_fx_n"][i] + h["prop_fx_n"][i] + h["fuselage_fx_n"][i] + h["tail_fx_n"][i] +
             h["gear_fx_n"][i];
    };
    const double impulse = 0.5 * (fx(k - 1) + fx(k)) * (t[k] - t[k - 1]);
    const double dp = mass * (h["vx_m_s"][k] - h["vx_m_s"][k - 1]);
    EXPECT_NEAR(dp, impulse, 0.02 * std::abs(impulse)) << "t = " << t[k];
    ++n_checked;
  }
  EXPECT_GT(n_checked, 10u);
  EXPECT_GT(h["vx_m_s"].back(), 0.3);  // the propeller moved it
}
}  // namespace

// A short coupled flight end to end: the files a run promises, and Newton's second law across the
// modules (rotor, propeller, fuselage, gear and weight as recorded in the history).
TEST(CliFlight, TinyFlightWritesItsFilesAndObeysNewton) {
  const fs::path out = fresh_dir("flight");
  const auto r = gyrosim("run " + kScenarioData + "tiny_flight.toml --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f :
       {"history.csv", "summary.json", "scenario.resolved.toml", "aircraft.resolved.toml", "log.txt"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  for (const char* k :
       {"ground_run_m", "liftoff_time_s", "liftoff_speed_m_s", "max_height_m", "wall_time_s", "mlups"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_EQ(s["status"], "completed");
  auto h = read_history(out / "history.csv");
  for (const char* c :
       {"t_s", "x_m", "z_m", "vx_m_s", "vz_m_s", "rotor_rpm", "prop_rpm", "rotor_thrust_n", "prop_thrust_n",
        "fuselage_fx_n", "fuselage_fz_n", "gear_fz_n", "rolling_resistance_n", "phi_r_deg", "theta_p_deg"})
    ASSERT_EQ(h[c].size(), h["t_s"].size()) << c;
  const double mass = 450.0, g = 9.80665;
  const auto& t = h["t_s"];
  auto fz = [&](std::size_t i) {
    return h["gear_fz_n"][i] + h["rotor_fz_n"][i] + h["prop_fz_n"][i] + h["fuselage_fz_n"][i] +
           h["tail_fz_n"][i];
  };
  for (std::size_t k = 1; k < t.size(); ++k) {
    // Braked, the rotor pre-rotating, the gear bouncing from the start (t < 0.5 s): the mean vertical
    // acceleration over each history interval is (ΣF_z)/m − g, trapezoidal. 1 % of g: the gear's
    // force varies within an interval (period 0.42 s against 0.02 s); a load left out of the sum
    // (the rotor's 540 N is 12 % of g) would show.
    if (t[k] > 0.5) break;
    const double dt = t[k] - t[k - 1];
    const double a = (h["vz_m_s"][k] - h["vz_m_s"][k - 1]) / dt;
    const double model = 0.5 * (fz(k - 1) + fz(k)) / mass - g;
    EXPECT_NEAR(a, model, 0.01 * g) << "t = " << t[k];
    // the pre-rotator holds the rotor within its 1 % governor band of 200 rpm
    EXPECT_NEAR(h["rotor_rpm"][k], 200.0, 2.0) << "t = " << t[k];
  }
  expect_newton_on_the_ground_run(h, mass);
  fs::remove_all(out);
}

// The same flight in 6-DOF on a finer lattice (R/10), started 3° nose up so that it drops onto its
// nose wheel: Euler's law in pitch across the modules, I_yy Δq = ∫ ΣM dt over each history interval
// from the recorded rotor, propeller, tail, fuselage and gear moments (roll and yaw rates stay under
// 0.1°/s, so the products of inertia add nothing). From 0.6 s on (the wheel's impact and the brake
// and clutch release at 0.5 s change the loads within one interval): within 2 % of the gross moment
// ∫ Σ|M_i| dt, the sampling error of the 0.02 s rows being ~1 % (measured); a module's moment left
// out of the sum (the propeller's alone is 30–50 % of the gross) would show. The turn re-voxelises
// the fuselage: cells move and the mass they add or remove is reported, the budget closing to the
// float sums' rounding (1e-6 of the domain's mass). Newton's law still holds on the ground run.
TEST(CliFlight, SixDofFlightObeysEulerAndMovesItsFuselage) {
  const fs::path out = fresh_dir("flight_6dof");
  const auto r =
      gyrosim("run " + kScenarioData + "tiny_flight.toml --set 'freedom=\"6dof\"' " +
              "--set domain.cells_per_radius=10 --set initial.pitch_deg=3 --set stop.time_s=1.0 --out " +
              out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["freedom"], "6dof");
  EXPECT_GE(s["fuselage_revoxelisations"].get<int>(), 1);
  EXPECT_GT(
      s["fuselage_cells_moved"]["covered"].get<long>() + s["fuselage_cells_moved"]["uncovered"].get<long>(),
      0);
  const auto& budget = s["fuselage_mass_change"];
  const double domain_mass = budget["measured"].get<double>() / budget["relative_to_domain"].get<double>();
  EXPECT_NEAR(budget["measured"].get<double>(), budget["expected"].get<double>(), 1e-6 * domain_mass);
  auto h = read_history(out / "history.csv");
  const auto& t = h["t_s"];
  const double iyy = 700.0;  // scenarios/aircraft/demo_gyroplane.toml
  const char* modules[] = {"rotor_pitch_moment_n_m", "prop_pitch_moment_n_m", "tail_pitch_moment_n_m",
                           "fuselage_pitch_moment_n_m", "gear_pitch_moment_n_m"};
  std::size_t n_checked = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    EXPECT_LT(std::abs(h["roll_deg"][k]), 1.0) << "t = " << t[k];
    if (t[k - 1] < 0.6) continue;
    double sum = 0.0, gross = 0.0;
    for (const char* m : modules) {
      sum += 0.5 * (h[m][k - 1] + h[m][k]) * (t[k] - t[k - 1]);
      gross += 0.5 * (std::abs(h[m][k - 1]) + std::abs(h[m][k])) * (t[k] - t[k - 1]);
    }
    const double dq = (h["pitch_rate_deg_s"][k] - h["pitch_rate_deg_s"][k - 1]) * std::numbers::pi / 180.0;
    EXPECT_NEAR(iyy * dq, sum, 0.02 * gross) << "t = " << t[k];
    ++n_checked;
  }
  EXPECT_GT(n_checked, 10u);
  // it turned from 3° nose up onto its nose wheel and stays there, near level
  EXPECT_LT(h["pitch_deg"].back(), 1.0);
  EXPECT_GT(h["pitch_deg"].back(), -3.0);
  expect_newton_on_the_ground_run(h, 450.0, 0.6);
  fs::remove_all(out);
}

// Bad flight input stops before the first step, names the key, and leaves no output folder.
TEST(CliFlight, BadScenarioStopsBeforeTheFirstStep) {
  const fs::path out = fresh_dir("flight_bad");
  auto r = gyrosim("run " + kScenarioData +
                   "tiny_flight.toml --set 'controls.rotor_pitch.points_deg=[[0,0],[2,5],[1,6]]' " +
                   "--set controls.rotor_pitch.start_s=0 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("controls.rotor_pitch"), std::string::npos) << r.err;
  r = gyrosim("run " + kScenarioData +
              "tiny_flight.toml --set 'controls.rotor_pitch={points_deg=[[0,0],[2,5],[1,6]]}' --out " +
              out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("controls.rotor_pitch.points_deg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("backwards"), std::string::npos) << r.err;
  r = gyrosim("run " + kScenarioData + "tiny_flight.toml --set controls.colour=1 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("controls.colour"), std::string::npos) << r.err;
  r = gyrosim("run " + kScenarioData + "tiny_flight.toml --set aircraft=nowhere.toml --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nowhere.toml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// Frames at the times asked (t within dt/2), of the size asked, PNG files that read back; a time past the
// end of the flight is reported, not drawn; history.png after the run; a wrong field name stops the run.
TEST(CliFlight, FramesAndPlotsAreWritten) {
  const fs::path out = fresh_dir("flight_frames");
  auto r = gyrosim(
      "run " + kScenarioData + "tiny_flight.toml --set stop.time_s=0.3 --set 'outputs.frames=[0.1, 0.25]' " +
      "--set 'outputs.frame_fields=[\"speed\", \"cp\"]' --set 'outputs.frame_size_px=[320, 200]' " +
      "--set 'outputs.frame_views=[\"speed\", \"cp\"]' --set outputs.frame_iso_levels.speed=0.5 " +
      "--set 'outputs.frame_ranges.cp=[-0.1, 0.1]' --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"frames/speed_xz_t0.10.png", "frames/cp_xz_t0.10.png", "frames/speed_xz_t0.25.png",
                        "frames/cp_xz_t0.25.png", "frames/speed_3d_t0.10.png", "frames/cp_3d_t0.25.png"}) {
    ASSERT_TRUE(fs::exists(out / f)) << f;
    const gyro::render::Image img = gyro::render::read_png(out / f);
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 200);
  }
  EXPECT_TRUE(fs::exists(out / "history.png"));
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["frames"].size(), 8u);
  EXPECT_EQ(s["frame_iso_levels"]["speed"][0].get<double>(), 0.5);  // as set
  EXPECT_GT(s["frame_iso_levels"]["cp"][0].get<double>(), 0.0);     // automatic
  EXPECT_LT(s["frame_wall_time_max_s"].get<double>(), 5.0);  // sanity only; the 0.5 s budget is in BENCHMARKS

  // asked for a movie without ffmpeg: the run completes, the frames stay, the log says what to install
  r = gyrosim("run " + kScenarioData +
                  "tiny_flight.toml --set stop.time_s=0.25 --set 'outputs.frames=[0.1, 0.2]' " +
                  "--set outputs.movie=true --out " + out.string() + "_movie",
              "GYRO_FFMPEG=/nonexistent/ffmpeg ");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("apt-get install ffmpeg"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out.string() + "_movie/frames/speed_xz_t0.20.png"));
  fs::remove_all(out.string() + "_movie");

  // a frame time after the end of the run is refused before the first step
  r = gyrosim("run " + kScenarioData +
              "tiny_flight.toml --set stop.time_s=0.3 --set 'outputs.frames=[0.1, 5]' --out " + out.string() +
              "_late");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("outputs.frames"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("after the end of the run"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out.string() + "_late/summary.json"));

  // a colour range must have min < max
  r = gyrosim("run " + kScenarioData + "tiny_flight.toml --set 'outputs.frame_ranges.cp=[0.1, -0.1]' --out " +
              out.string() + "_bad");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("outputs.frame_ranges.cp"), std::string::npos) << r.err;

  // frames at events: only names the scenario has
  r = gyrosim("run " + kScenarioData +
              "tiny_flight.toml --set 'outputs.frames_at_events=[\"liftof\"]' --out " + out.string() +
              "_bad");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("\"liftoff\", \"touchdown\", \"max_height\""), std::string::npos) << r.err;

  r = gyrosim(
      "run " + kScenarioData +
      "tiny_flight.toml --set 'outputs.frames=[0.1]' --set 'outputs.frame_fields=[\"speeed\"]' --out " +
      out.string() + "_bad");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("outputs.frame_fields"), std::string::npos) << r.err;
  r = gyrosim("run " + kScenarioData + "tiny_flight.toml --set 'outputs.frames=[0.2, 0.1]' --out " +
              out.string() + "_bad");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("outputs.frames"), std::string::npos) << r.err;
}

// A sweep keeps each finished case: the second invocation recomputes nothing.
TEST(CliFlight, SweepIsResumable) {
  const fs::path out = fresh_dir("sweep");
  const std::string cmd =
      "sweep " + kScenarioData + "tiny_flight.toml --vary stop.time_s=0.1:0.2:0.1 --out " + out.string();
  auto r = gyrosim(cmd);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream csv(out / "sweep.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("stop.time_s,status,ground_run_m", 0), 0u) << header;
  int rows = 0;
  while (std::getline(csv, row)) ++rows;
  EXPECT_EQ(rows, 2);
  EXPECT_EQ(gyro::render::read_png(out / "sweep.png").width, 1280);  // the sweep's picture
  const auto summary = out / "case_time_s=0.1" / "summary.json";
  ASSERT_TRUE(fs::exists(summary));
  const auto stamp = fs::last_write_time(summary);
  r = gyrosim(cmd);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("finished before, kept"), std::string::npos) << r.err;
  EXPECT_EQ(fs::last_write_time(summary), stamp);
  fs::remove_all(out);
}

// An event on time retargets a control (the rotor pitch ramps from its value then to 5° over 0.2 s)
// and stops the engine: the history shows both, to within the ramp's slope times two steps (the
// controls are those of the step that ends at the row's time).
TEST(CliFlight, EventsRetargetControlsAndStopTheEngine) {
  const fs::path out = fresh_dir("events");
  const auto r = gyrosim("run " + kScenarioData +
                         "tiny_flight.toml --set 'events=[{when=\"time_s\", at=0.6, rotor_pitch_deg=5.0, "
                         "ramp_s=0.2, engine=\"stopped\", name=\"engine failure\"}]' --out " +
                         out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("event 'engine failure'"), std::string::npos) << r.err;
  auto h = read_history(out / "history.csv");
  const auto& t = h["t_s"];
  // base schedule: 0 → 10° over 0.5–2.5 s, so 0.5° at 0.6 s
  std::size_t checked = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] > 0.65 && t[k] < 0.78) {
      EXPECT_NEAR(h["phi_r_deg"][k], 0.5 + 4.5 * (t[k] - 0.6) / 0.2, 0.15) << "t = " << t[k];
      ++checked;
    }
    if (t[k] > 0.85) {
      EXPECT_NEAR(h["phi_r_deg"][k], 5.0, 1e-9) << "t = " << t[k];
      EXPECT_EQ(h["prop_rpm"][k], 0.0) << "t = " << t[k];
    }
  }
  EXPECT_GT(checked, 3u);
  fs::remove_all(out);
}

// Issue 7, touchdown detection: the aircraft dropped from the air (wheels about 1.8 m up, a slowly
// turning rotor) — the touchdown event's time and vertical speed agree with the history to within one
// output interval, and a below-height event fires on the way down when the history crosses its height.
TEST(CliFlight, TouchdownAndBelowHeightEventsMatchTheHistory) {
  const fs::path out = fresh_dir("drop");
  const auto r = gyrosim("run " + kScenarioData +
                         "tiny_flight.toml --set initial.height_m=3.0 --set stop.after_touchdown_s=0.1 "
                         "--set 'events=[{when=\"below_height_m\", at=1.0, rotor_pitch_deg=4.0, "
                         "name=\"flare\"}]' --out " +
                         out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  auto h = read_history(out / "history.csv");
  const auto& t = h["t_s"];
  const auto& height = h["height_m"];
  const auto& vz = h["vz_m_s"];
  ASSERT_GT(t.size(), 5u);
  ASSERT_GT(height.front(), 1.2);  // starts above the flare height (so the event is armed)
  const double dt_out = t[1] - t[0];
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  std::optional<double> t_td, vz_td, t_flare;
  for (const auto& e : s["events"]) {
    if (e["event"] == "touchdown" && !t_td) t_td = e["time_s"], vz_td = e["vertical_speed_m_s"];
    if (e["event"] == "flare") t_flare = e["time_s"];
  }
  ASSERT_TRUE(t_td && t_flare) << s["events"].dump();
  // the first rows at or below the thresholds
  const auto first_row = [&](double level) {
    std::size_t k = 0;
    while (k < t.size() && height[k] > level) ++k;
    return k;
  };
  const std::size_t k_td = first_row(0.0), k_fl = first_row(1.0);
  ASSERT_LT(k_td, t.size());
  ASSERT_GT(k_fl, 0u);
  // the event lies in the interval the history shows the crossing in (its end row included)
  EXPECT_GT(*t_td, t[k_td - 1] - 1e-9);
  EXPECT_LE(*t_td, t[k_td] + 1e-9);
  EXPECT_GT(*t_flare, t[k_fl - 1] - 1e-9);
  EXPECT_LE(*t_flare, t[k_fl] + 1e-9);
  // falling, so the vertical speed at touchdown is between the history's at the row before and the
  // free-fall speed one interval later (|Δv| ≤ g Δt_out while airborne)
  EXPECT_LT(*vz_td, -1.0);  // a real fall of about 1.8 m: some 5 m/s
  EXPECT_LE(*vz_td, vz[k_td - 1] + 1e-9);
  EXPECT_GE(*vz_td, vz[k_td - 1] - 9.81 * dt_out - 1e-9);
  // the flare's new rotor pitch is in the history after it
  EXPECT_NEAR(h["phi_r_deg"].back(), 4.0, 1e-9);
  fs::remove_all(out);
}

// Issue 7, the rotor's energy account in a jump: the rotor spun to 400 rpm, the clutch out at 0.1 s
// and the collective raised to 8° with the shaft upright, so the stored energy lifts the aircraft.
// From the release to the apex the kinetic energy the rotor loses equals the work its aerodynamic
// torque and the bearing friction take out (the spin integration against the recorded torque: 5 %,
// the bound; it agrees far closer), and that aerodynamic work is the sum of the thrust's work
// on the aircraft, the energy given to the air, the section-drag loss and the flap work (the
// blade-element split, exact per step: 1e-6 of the total for the accumulated rounding).
TEST(CliFlight, JumpRotorEnergyBalances) {
  const fs::path out = fresh_dir("jump");
  const auto r =
      gyrosim("run " + kScenarioData +
              "tiny_flight.toml --set initial.rotor_rpm=400 --set controls.clutch_release_s=0.1 "
              "--set controls.brake_release_s=0.1 --set 'controls.rotor_pitch={value_deg=0.0}' "
              "--set 'controls.rotor_collective={points_deg=[[0.0, 0.0], [0.1, 0.0], [0.3, 8.0]]}' "
              "--out " +
              out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  ASSERT_TRUE(s.contains("rotor_energy")) << s.dump(2);
  const auto& e = s["rotor_energy"];
  ASSERT_TRUE(s.contains("jump")) << "the tiny jump did not lift off: " << s.dump(2);
  // the first history row after the release (rows every 0.02 s, on step times)
  EXPECT_GE(e["from_s"].get<double>(), 0.1);
  EXPECT_LT(e["from_s"].get<double>(), 0.1 + 2 * 0.02);
  const double drop = e["kinetic_energy_drop_j"], aero = e["aero_work_j"], friction = e["friction_loss_j"];
  EXPECT_GT(drop, 10e3) << e.dump(2);  // the stored energy was used (the test would be empty otherwise)
  EXPECT_EQ(e["drive_work_j"].get<double>(), 0.0);
  EXPECT_LT(e["balance_error"].get<double>(), 0.05) << e.dump(2);
  EXPECT_NEAR(drop, aero + friction, 0.05 * drop);
  const double split = e["thrust_work_j"].get<double>() + e["air_energy_j"].get<double>() +
                       e["profile_loss_j"].get<double>() + e["flap_work_j"].get<double>();
  EXPECT_NEAR(split, aero, 1e-6 * (std::abs(aero) + 1.0)) << e.dump(2);
  EXPECT_GT(e["thrust_work_j"].get<double>(), 0.0);  // it rose: the thrust did work on the aircraft
  EXPECT_GT(e["profile_loss_j"].get<double>(), 0.0);
  fs::remove_all(out);
}
