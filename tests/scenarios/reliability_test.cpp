// Reliability of runs (issue 9): the same inputs, build and thread count give bit-identical outputs —
// the history and the whole flow field (the .vti of the last step, float32 from the populations) —
// because every kernel is pointwise and every reduction runs in a fixed order (core/backend.hpp); and
// a run killed with SIGKILL after a checkpoint and resumed from it ends bit-identical to one never
// stopped.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/cli.hpp"

namespace fs = std::filesystem;
using gyro::test::fresh_dir;
using gyro::test::gyrosim;
using gyro::test::kScenarioData;

namespace {

std::string bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The tiny flight with the fuselage loads from the flow (a momentum-exchange reduction every step
// that feeds the trajectory back into the lattice) and the whole flow written at the end.
// (Without "run " + kScenarioData: see kVolumeArgs in volume_test.cpp.)
const std::string kFuselageFlowArgs =
    "tiny_flight.toml --set stop.time_s=0.6 --set initial.speed_m_s=8 "
    "--set aircraft_set='[\"fuselage.loads=\\\"flow\\\"\"]' "
    "--set outputs.volume_every_s=0.6 --set outputs.plots=false ";

TEST(Determinism, SameInputsAndThreadsGiveBitIdenticalOutputs) {
  const fs::path a = fresh_dir("determinism_a"), b = fresh_dir("determinism_b");
  for (const auto& dir : {a, b}) {
    const auto r =
        gyrosim("run " + kScenarioData + kFuselageFlowArgs + "--out " + dir.string(), "OMP_NUM_THREADS=2 ");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const std::string ha = bytes(a / "history.csv");
  ASSERT_GT(ha.size(), 1000u);
  EXPECT_EQ(ha, bytes(b / "history.csv"));
  for (const char* f : {"volume/flow_0000.vti", "volume/flow_0001.vti", "volume/aircraft_0001.vtp"}) {
    ASSERT_TRUE(fs::exists(a / f)) << f;
    EXPECT_EQ(bytes(a / f), bytes(b / f)) << f << " differs between two identical runs";
  }
}

/// summary.json without the lines that hold wall-clock figures (they differ between any two runs).
std::string summary_without_wall_times(const fs::path& dir) {
  std::istringstream in(bytes(dir / "summary.json"));
  std::string out, line;
  while (std::getline(in, line))
    if (line.find("wall") == std::string::npos && line.find("mlups") == std::string::npos) out += line + "\n";
  return out;
}

/// Whether the process runs (a zombie — killed, not yet reaped by an init that may never reap it in a
/// container — counts as gone).
bool alive(long pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return false;
  const auto close = text.rfind(')');
  return close != std::string::npos && close + 2 < text.size() && text[close + 2] != 'Z';
}

/// Starts gyrosim with `args` in the background (2 threads) and kills it with SIGKILL as soon as
/// `run_dir`/checkpoints holds a checkpoint. Returns what went wrong, or "" when it was killed.
std::string kill_at_first_checkpoint(const std::string& args, const fs::path& run_dir, int timeout_s) {
  const fs::path pid_file = fresh_dir(run_dir.filename().string() + ".pid");  // beside the runs, in /tmp
  const std::string cmd = "OMP_NUM_THREADS=2 " + std::string(GYROSIM_EXE) + " " + args +
                          " > /dev/null 2>&1 & echo $! > " + pid_file.string();
  if (std::system(cmd.c_str()) != 0) return "could not start: " + cmd;
  long pid = 0;
  for (int k = 0; k < 500 && pid == 0; ++k) {
    std::ifstream(pid_file) >> pid;
    if (pid == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (pid <= 0) return "no process id in " + pid_file.string();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  bool ready = false;
  while (!ready && std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(run_dir / "checkpoints", ec))
      ready |= e.path().extension() == ".ckpt";
    if (!ready) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!ready) return "no checkpoint in " + run_dir.string() + " within " + std::to_string(timeout_s) + " s";
  ::kill(pid_t(pid), SIGKILL);
  for (int k = 0; k < 2000 && alive(pid); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return alive(pid) ? "SIGKILL did not stop process " + std::to_string(pid) : "";
}

// The coupled flight with controls retargeted by events before and across the checkpoint (a rotor
// pitch ramp under way, the engine windmilling) and the ParaView series running through it.
const std::string kRestartArgs =
    "tiny_flight.toml --set stop.time_s=0.7 --set outputs.checkpoint_every_s=0.3 "
    "--set outputs.volume_every_s=0.5 --set outputs.plots=false "
    "--set 'events=[{when=\"time_s\", at=0.2, rotor_pitch_deg=5.0, ramp_s=0.4}, "
    "{when=\"time_s\", at=0.25, engine=\"windmilling\", name=\"failure\"}]' ";

TEST(Restart, KilledAndResumedRunIsBitIdentical) {
  const fs::path whole = fresh_dir("restart_whole"), killed = fresh_dir("restart_killed");
  auto r = gyrosim("run " + kScenarioData + kRestartArgs + "--out " + whole.string(), "OMP_NUM_THREADS=2 ");
  ASSERT_EQ(r.code, 0) << r.err;

  // the same run in the background, killed with SIGKILL as soon as its first checkpoint is in place
  const std::string failed = kill_at_first_checkpoint(
      "run " + kScenarioData + kRestartArgs + "--out " + killed.string(), killed, 60);
  ASSERT_TRUE(failed.empty()) << failed;
  ASSERT_FALSE(fs::exists(killed / "summary.json")) << "the run finished before it was killed";

  // a changed scenario, or --overwrite with --resume, is refused and leaves the folder as it is
  r = gyrosim("run " + kScenarioData + kRestartArgs + "--set stop.time_s=2 --resume " + killed.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("does not resolve to"), std::string::npos) << r.err;
  r = gyrosim("run " + kScenarioData + kRestartArgs + "--overwrite --resume " + killed.string());
  EXPECT_EQ(r.code, 2);

  r = gyrosim("run " + kScenarioData + kRestartArgs + "--resume " + killed.string(), "OMP_NUM_THREADS=2 ");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("resumed from"), std::string::npos) << r.err;
  EXPECT_EQ(bytes(killed / "history.csv"), bytes(whole / "history.csv"));
  for (const char* f : {"volume/flow_0001.vti", "volume/aircraft_0001.vtp", "flow.pvd"})
    EXPECT_EQ(bytes(killed / f), bytes(whole / f)) << f << " differs after the restart";
  EXPECT_EQ(summary_without_wall_times(killed), summary_without_wall_times(whole));

  // a finished run has nothing to resume; a folder without checkpoints says how to get them
  r = gyrosim("run " + kScenarioData + kRestartArgs + "--resume " + killed.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("has finished"), std::string::npos) << r.err;
  const fs::path none = fresh_dir("restart_none");
  r = gyrosim("run " + kScenarioData + "tiny_flight.toml --set stop.time_s=0.05 --out " + none.string());
  ASSERT_EQ(r.code, 0) << r.err;
  fs::remove(none / "summary.json");
  r = gyrosim("run " + kScenarioData + "tiny_flight.toml --set stop.time_s=0.05 --resume " + none.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("checkpoint_every_s"), std::string::npos) << r.err;
}

// 6-DOF: the fuselage re-voxelised as it turns (here every 0.01 cell of its farthest point's travel, so
// it happens after the checkpoint too) and the pilot's holds with their integrals: resumed from the
// first of two checkpoints, the run ends bit-identical to the one never stopped.
TEST(Restart, SixDofResumedFromAnEarlierCheckpointIsBitIdentical) {
  const std::string args =
      "tiny_flight.toml --set 'freedom=\"6dof\"' --set domain.revoxelise_cells=0.01 "
      "--set initial.pitch_deg=3 --set stop.time_s=1.0 "
      "--set outputs.checkpoint_every_s=0.3 --set outputs.plots=false "
      "--set pilot.roll_hold.integral_gain_per_s=0.5 --set pilot.pitch_hold.gain=1 ";
  const fs::path whole = fresh_dir("restart_6dof_whole"), run = fresh_dir("restart_6dof");
  auto r = gyrosim("run " + kScenarioData + args + "--out " + whole.string(), "OMP_NUM_THREADS=2 ");
  ASSERT_EQ(r.code, 0) << r.err;
  fs::copy(whole, run, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  fs::remove(run / "summary.json");
  std::vector<fs::path> ck;
  for (const auto& e : fs::directory_iterator(run / "checkpoints")) ck.push_back(e.path());
  std::sort(ck.begin(), ck.end());
  ASSERT_EQ(ck.size(), 2u);
  fs::remove(ck.back());
  r = gyrosim("run " + kScenarioData + args + "--resume " + run.string(), "OMP_NUM_THREADS=2 ");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("resumed from"), std::string::npos) << r.err;
  EXPECT_EQ(bytes(run / "history.csv"), bytes(whole / "history.csv"));
  EXPECT_EQ(summary_without_wall_times(run), summary_without_wall_times(whole));
}

TEST(Restart, DamagedNewestCheckpointFallsBackToTheOneBefore) {
  // two checkpoints kept; the newest one's payload is damaged (one byte flipped): the checksum
  // refuses it and the run resumes from the older one, still ending bit-identical
  const fs::path whole = fresh_dir("restart_damaged_whole"), run = fresh_dir("restart_damaged");
  auto r = gyrosim("run " + kScenarioData + kRestartArgs + "--out " + whole.string(), "OMP_NUM_THREADS=2 ");
  ASSERT_EQ(r.code, 0) << r.err;
  r = gyrosim("run " + kScenarioData + kRestartArgs + "--out " + run.string(), "OMP_NUM_THREADS=2 ");
  ASSERT_EQ(r.code, 0) << r.err;
  fs::remove(run / "summary.json");  // as if it had been killed after its last checkpoint
  std::vector<fs::path> ck;
  for (const auto& e : fs::directory_iterator(run / "checkpoints")) ck.push_back(e.path());
  std::sort(ck.begin(), ck.end());
  ASSERT_EQ(ck.size(), 2u);  // the newest two are kept
  {
    std::fstream f(ck.back(), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-100, std::ios::end);
    f.put('\x5a');
  }
  r = gyrosim("run " + kScenarioData + kRestartArgs + "--resume " + run.string(), "OMP_NUM_THREADS=2 ");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("damaged"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(ck.front().filename().string()), std::string::npos) << r.err;
  EXPECT_EQ(bytes(run / "history.csv"), bytes(whole / "history.csv"));
  EXPECT_EQ(bytes(run / "volume/flow_0001.vti"), bytes(whole / "volume/flow_0001.vti"));
}

}  // namespace

namespace {
// A sweep of three tiny flights with checkpoints, killed with SIGKILL while its second case runs (its
// first checkpoint written) and started again: the first case is kept, not recomputed; the second goes
// on from its checkpoint; nothing half-written ever looks finished.
TEST(CrashSafeSweep, KilledDuringACaseLosesAndRepeatsNothing) {
  const fs::path out = fresh_dir("sweep_killed");
  const std::string args = "sweep " + kScenarioData +
                           "tiny_flight.toml --set outputs.checkpoint_every_s=0.3 --set outputs.plots=false "
                           "--vary stop.time_s=0.5:0.7:0.1 --out " +
                           out.string();
  const fs::path second = out / "case_time_s=0.6";
  const std::string failed = kill_at_first_checkpoint(args, second, 120);
  ASSERT_TRUE(failed.empty()) << failed;

  const fs::path first_summary = out / "case_time_s=0.5" / "summary.json";
  ASSERT_TRUE(fs::exists(first_summary));
  EXPECT_FALSE(fs::exists(second / "summary.json")) << "a killed case looks finished";
  // the table holds the finished case only, whole (it is renamed into place)
  std::istringstream table(bytes(out / "sweep.csv"));
  std::string line;
  int rows = -1;
  while (std::getline(table, line)) ++rows;
  EXPECT_EQ(rows, 1);
  const std::string first_before = bytes(first_summary);
  const auto stamp = fs::last_write_time(first_summary);

  const auto r = gyrosim(args, "OMP_NUM_THREADS=2 ");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("finished before, kept"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("resumed from"), std::string::npos) << r.err;
  EXPECT_EQ(fs::last_write_time(first_summary), stamp);  // not recomputed
  EXPECT_EQ(bytes(first_summary), first_before);
  std::istringstream done(bytes(out / "sweep.csv"));
  rows = -1;
  int completed = 0;
  while (std::getline(done, line)) {
    ++rows;
    completed += line.find(",completed,") != std::string::npos;
  }
  EXPECT_EQ(rows, 3);
  EXPECT_EQ(completed, 3);
  // the resumed case against the same flight run alone, never stopped: the same history, to the bit
  const fs::path alone = fresh_dir("sweep_case_alone");
  const auto a =
      gyrosim("run " + kScenarioData +
                  "tiny_flight.toml --set outputs.checkpoint_every_s=0.3 --set outputs.plots=false "
                  "--set stop.time_s=0.6 --out " +
                  alone.string(),
              "OMP_NUM_THREADS=2 ");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(bytes(second / "history.csv"), bytes(alone / "history.csv"));
}
}  // namespace
