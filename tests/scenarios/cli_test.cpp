// tests/scenarios/cli_test.cpp ↔ scenarios/main.cpp: the command line end to end.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "render/image.hpp"

namespace fs = std::filesystem;

namespace {
const std::string kData = std::string(GYRO_SOURCE_DIR) + "/tests/scenarios/data/";

struct Result {
  int code;
  std::string err;
};
/// Runs gyrosim with `args`; `env` ("NAME=value ") goes in front of the command.
Result gyrosim(const std::string& args, const std::string& env = "") {
  const fs::path log = fs::temp_directory_path() / ("gyrosim_cli_" + std::to_string(::getpid()) + ".log");
  const std::string cmd =
      env + std::string(GYROSIM_EXE) + " " + args + " 2> " + log.string() + " > /dev/null";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gyrosim_cli_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}
}  // namespace

TEST(Cli, RunWritesResultAndResolvedScenario) {
  const fs::path out = fresh_dir("ok");
  const auto r = gyrosim("run " + kData + "tiny_couette.toml --out " + out.string());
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
  const auto again = gyrosim("run " + kData + "tiny_couette.toml --out " + out.string());
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("--overwrite"), std::string::npos) << again.err;
  EXPECT_EQ(gyrosim("run " + kData + "tiny_couette.toml --overwrite --out " + out.string()).code, 0);
  fs::remove_all(out);
}

TEST(Cli, BadInputNamesFileKeyAndRangeAndLeavesNoResult) {
  const fs::path out = fresh_dir("bad");
  auto r = gyrosim("run " + kData + "negative_width.toml --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("negative_width.toml:4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("params.width"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("4 … 4096"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "result.json"));
  r = gyrosim("run " + kData + "unknown_key.toml --out " + out.string());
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
  r = gyrosim("run " + kData + "tiny_couette.toml --set params.tau=0.4 --out " + out.string());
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
}  // namespace

// A short coupled flight end to end: the files a run promises, and Newton's second law across the
// modules (rotor, propeller, fuselage, gear and weight as recorded in the history).
TEST(CliFlight, TinyFlightWritesItsFilesAndObeysNewton) {
  const fs::path out = fresh_dir("flight");
  const auto r = gyrosim("run " + kData + "tiny_flight.toml --out " + out.string());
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
  // Ground run (brakes off at 0.5 s): m Δv_x = ∫ ΣF_x dt between history rows, trapezoidal. 2 %: the
  // forces are sampled every 0.02 s, the integrator sees them every step (~2 ms).
  std::size_t n_checked = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (t[k - 1] < 0.9) continue;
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
  EXPECT_GT(h["vx_m_s"].back(), 1.0);  // the propeller moved it
  fs::remove_all(out);
}

// Bad flight input stops before the first step, names the key, and leaves no output folder.
TEST(CliFlight, BadScenarioStopsBeforeTheFirstStep) {
  const fs::path out = fresh_dir("flight_bad");
  auto r = gyrosim("run " + kData +
                   "tiny_flight.toml --set 'controls.rotor_pitch.points_deg=[[0,0],[2,5],[1,6]]' " +
                   "--set controls.rotor_pitch.start_s=0 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("controls.rotor_pitch"), std::string::npos) << r.err;
  r = gyrosim("run " + kData +
              "tiny_flight.toml --set 'controls.rotor_pitch={points_deg=[[0,0],[2,5],[1,6]]}' --out " +
              out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("controls.rotor_pitch.points_deg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("backwards"), std::string::npos) << r.err;
  r = gyrosim("run " + kData + "tiny_flight.toml --set controls.colour=1 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("controls.colour"), std::string::npos) << r.err;
  r = gyrosim("run " + kData + "tiny_flight.toml --set aircraft=nowhere.toml --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nowhere.toml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// Frames at the times asked (t within dt/2), of the size asked, PNG files that read back; a time past the
// end of the flight is reported, not drawn; history.png after the run; a wrong field name stops the run.
TEST(CliFlight, FramesAndPlotsAreWritten) {
  const fs::path out = fresh_dir("flight_frames");
  auto r = gyrosim(
      "run " + kData + "tiny_flight.toml --set stop.time_s=0.3 --set 'outputs.frames=[0.1, 0.25, 5]' " +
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
  EXPECT_FALSE(fs::exists(out / "frames/speed_xz_t5.00.png"));
  EXPECT_NE(r.err.find("after the end of the flight"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out / "history.png"));
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["frames"].size(), 8u);
  EXPECT_EQ(s["frame_iso_levels"]["speed"][0].get<double>(), 0.5);  // as set
  EXPECT_GT(s["frame_iso_levels"]["cp"][0].get<double>(), 0.0);     // automatic
  EXPECT_LT(s["frame_wall_time_max_s"].get<double>(), 5.0);  // sanity only; the 0.5 s budget is in BENCHMARKS

  // asked for a movie without ffmpeg: the run completes, the frames stay, the log says what to install
  r = gyrosim("run " + kData + "tiny_flight.toml --set stop.time_s=0.25 --set 'outputs.frames=[0.1, 0.2]' " +
                  "--set outputs.movie=true --out " + out.string() + "_movie",
              "GYRO_FFMPEG=/nonexistent/ffmpeg ");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("apt-get install ffmpeg"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out.string() + "_movie/frames/speed_xz_t0.20.png"));
  fs::remove_all(out.string() + "_movie");

  // a colour range must have min < max
  r = gyrosim("run " + kData + "tiny_flight.toml --set 'outputs.frame_ranges.cp=[0.1, -0.1]' --out " +
              out.string() + "_bad");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("outputs.frame_ranges.cp"), std::string::npos) << r.err;

  // frames at events: only names the scenario has
  r = gyrosim("run " + kData + "tiny_flight.toml --set 'outputs.frames_at_events=[\"liftof\"]' --out " +
              out.string() + "_bad");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("\"liftoff\", \"touchdown\", \"max_height\""), std::string::npos) << r.err;

  r = gyrosim(
      "run " + kData +
      "tiny_flight.toml --set 'outputs.frames=[0.1]' --set 'outputs.frame_fields=[\"speeed\"]' --out " +
      out.string() + "_bad");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("outputs.frame_fields"), std::string::npos) << r.err;
  r = gyrosim("run " + kData + "tiny_flight.toml --set 'outputs.frames=[0.2, 0.1]' --out " + out.string() +
              "_bad");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("outputs.frames"), std::string::npos) << r.err;
}

// A sweep keeps each finished case: the second invocation recomputes nothing.
TEST(CliFlight, SweepIsResumable) {
  const fs::path out = fresh_dir("sweep");
  const std::string cmd =
      "sweep " + kData + "tiny_flight.toml --vary stop.time_s=0.1:0.2:0.1 --out " + out.string();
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
  const auto r = gyrosim("run " + kData +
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
