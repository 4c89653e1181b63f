/// gyrosim — command line. `gyrosim run FILE --out DIR`, `gyrosim sweep FILE --vary KEY=A:B:STEP`,
/// `gyrosim study tailplane FILE`, `gyrosim bench`, `gyrosim cases`.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/log.hpp"
#include "scenarios/bench.hpp"
#include "scenarios/bench_actuator.hpp"
#include "scenarios/bench_frames.hpp"
#include "scenarios/flight_run.hpp"
#include "scenarios/params.hpp"
#include "scenarios/run_output.hpp"
#include "scenarios/tailplane_study.hpp"
#include "scenarios/validation_cases.hpp"

namespace {

using namespace gyro;

int run_command(const std::string& file, const std::string& out_dir, const std::vector<std::string>& sets,
                bool overwrite, const std::string& resume_dir) {
  toml::table scenario = scenarios::load_toml(file);
  for (const auto& s : sets) scenarios::apply_override(scenario, s);
  if (!resume_dir.empty() && !out_dir.empty() && out_dir != resume_dir)
    throw core::ConfigError("--resume " + resume_dir + " continues the run in that folder; leave out --out " +
                            out_dir);
  const std::string dir = !resume_dir.empty() ? resume_dir
                          : out_dir.empty()   ? "runs/" + std::filesystem::path(file).stem().string()
                                              : out_dir;
  if (scenarios::is_flight_scenario(scenario)) {
    const auto sum = scenarios::run_flight_file(scenario, file, dir, overwrite, !resume_dir.empty());
    return sum.value("status", "") == "completed" ? 0 : 3;
  }
  if (!resume_dir.empty()) throw core::ConfigError("--resume: only flight scenarios write checkpoints");
  if (!scenario.get("case"))
    throw core::ConfigError(
        file +
        ": neither 'aircraft' (a flight scenario, e.g. scenarios/classic_takeoff.toml) nor "
        "'case' (a validation case, scenarios/validation/*.toml)");
  scenarios::RunOutput output(dir, overwrite);
  core::log_info("gyrosim run {} -> {} ({} OpenMP threads)", file, dir, omp_get_max_threads());
  nlohmann::json result = scenarios::run_validation_case(scenario, file);
  std::ostringstream resolved;
  resolved << "# resolved scenario: " << file << " with every default that was used\n" << scenario << "\n";
  output.write_atomic("scenario.resolved.toml", resolved.str());
  result["scenario_file"] = file;
  result["threads"] = omp_get_max_threads();
  output.write_atomic("result.json", result.dump(2) + "\n");
  for (const auto& [name, m] : result["metrics"].items())
    core::log_info("  {:<28} error {:<12.6g} tolerance {:<8.3g} {}", name,
                   m.value("error", m["measured"].get<double>()), m.value("tolerance", 0.0),
                   m["passed"].get<bool>() ? "ok" : "FAILED");
  const bool passed = result.value("passed", false);
  core::log_info("{}: {} ({:.1f} s, {:.1f} MLUPS); wrote {}/result.json", result["case"].get<std::string>(),
                 passed ? "passed" : "FAILED", result.value("wall_time_s", 0.0), result.value("mlups", 0.0),
                 dir);
  return passed ? 0 : 1;
}

std::vector<int> parse_ints(const std::string& s) {
  std::vector<int> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::stoi(item));
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gyrosim — lattice-Boltzmann flight simulator for rotorcraft near the ground"};
  app.require_subcommand(1);
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "only errors");

  auto* run =
      app.add_subcommand("run", "run a scenario file: a flight (names an aircraft) or a validation case");
  std::string file, out_dir, resume_dir;
  std::vector<std::string> sets;
  bool overwrite = false;
  run->add_option("file", file, "scenario file (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("--out", out_dir, "output folder (default runs/<scenario name>)");
  run->add_option("--set", sets, "override a key: --set params.n=128 (repeatable)");
  run->add_flag("--overwrite", overwrite, "replace a finished result in the output folder");
  run->add_option(
      "--resume", resume_dir,
      "go on from the newest checkpoint in this folder (a stopped run of the same scenario and --set "
      "options; [outputs] checkpoint_every_s makes them)");

  auto* sweep = app.add_subcommand("sweep", "run a flight scenario over ranges of its keys (resumable)");
  std::string sweep_file, sweep_out;
  std::vector<std::string> varies, sweep_sets;
  sweep->add_option("file", sweep_file, "flight scenario file (TOML)")->required()->check(CLI::ExistingFile);
  sweep
      ->add_option("--vary", varies,
                   "KEY=A:B:STEP, e.g. controls.rotor_pitch.ramp_time_s=4:12:1 (repeatable)")
      ->required();
  sweep->add_option("--set", sweep_sets, "override a key in every case (repeatable)");
  sweep->add_option("--out", sweep_out, "output folder (default runs/<scenario name>_sweep)");

  auto* bench = app.add_subcommand("bench", "memory bandwidth and LBM MLUPS, measured in one run");
  scenarios::BenchOptions bo;
  std::string sizes = "64,128,256", threads = "1,2", lattices = "D3Q19,D3Q27", bench_out;
  bench->add_option("--sizes", sizes, "cube edge lengths, comma separated");
  bench->add_option("--threads", threads, "thread counts, comma separated");
  bench->add_option("--lattices", lattices, "D3Q19,D3Q27");
  bench->add_option("--min-seconds", bo.min_seconds, "time per case");
  bench->add_option(
      "--frame-rounds", bo.frame_rounds,
      "rounds of the aircraft-frame cost, its cases stepped in turn (summary: medians), default 3");
  bench->add_option("--output", bench_out, "also write the JSON to this file");
  bench->add_flag("--json", bo.json, "machine-readable output");
  bool no_actuator = false, actuator_only = false;
  bench->add_flag("--no-actuator", no_actuator, "skip the actuator-step cost (rotor + propeller at 128^3)");
  bench->add_flag("--actuator-only", actuator_only, "only the actuator-step cost");
  bool no_frames = false, frames_only = false;
  bench->add_flag("--no-frames", no_frames, "skip the flow-picture cost (1280x720)");
  bench->add_flag("--frames-only", frames_only, "only the flow-picture cost");

  auto* study =
      app.add_subcommand("study", "a parametric study: `study tailplane FILE` (trim, modes, tail flow)");
  std::string study_kind, study_file, study_out;
  std::vector<std::string> study_sets;
  bool study_overwrite = false;
  study->add_option("kind", study_kind, "which study: tailplane")
      ->required()
      ->check(CLI::IsMember({"tailplane"}));
  study->add_option("file", study_file, "study file (TOML)")->required()->check(CLI::ExistingFile);
  study->add_option("--out", study_out, "output folder (default runs/<study file name>)");
  study->add_option("--set", study_sets, "override a key (repeatable)");
  study->add_flag("--overwrite", study_overwrite, "replace a finished study in the output folder");

  auto* cases = app.add_subcommand("cases", "list the validation cases");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a bad command line is bad input, exit 2 like any other
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (quiet) core::set_log_level(core::LogLevel::Quiet);
  try {
    if (*run) return run_command(file, out_dir, sets, overwrite, resume_dir);
    if (*sweep) {
      toml::table scenario = scenarios::load_toml(sweep_file);
      for (const auto& s : sweep_sets) scenarios::apply_override(scenario, s);
      if (!scenarios::is_flight_scenario(scenario))
        throw core::ConfigError(sweep_file +
                                ": a sweep needs a flight scenario (one that names an 'aircraft')");
      std::vector<scenarios::SweepAxis> axes;
      for (const auto& v : varies) axes.push_back(scenarios::parse_sweep_axis(v));
      const std::string dir = sweep_out.empty()
                                  ? "runs/" + std::filesystem::path(sweep_file).stem().string() + "_sweep"
                                  : sweep_out;
      return scenarios::run_sweep(scenario, sweep_file, axes, dir) == 0 ? 0 : 3;
    }
    if (*study) {
      toml::table t = scenarios::load_toml(study_file);
      for (const auto& s : study_sets) scenarios::apply_override(t, s);
      const auto spec = scenarios::read_tailplane_study(t, study_file);  // all checked before any output
      const std::string dir =
          study_out.empty() ? "runs/" + std::filesystem::path(study_file).stem().string() : study_out;
      const auto sum = scenarios::run_tailplane_study(spec, dir, study_overwrite);
      bool all = true;
      for (const auto& c : sum["cases"]) all = all && c["trim"]["converged"].get<bool>();
      return all ? 0 : 3;
    }
    if (*bench) {
      bo.sizes = parse_ints(sizes);
      bo.threads = parse_ints(threads);
      bo.lattices.clear();
      std::stringstream ss(lattices);
      std::string item;
      while (std::getline(ss, item, ',')) {
        if (item != "D3Q19" && item != "D3Q27")
          throw core::ConfigError("bench: --lattices " + item + "; allowed: D3Q19, D3Q27");
        bo.lattices.push_back(item);
      }
      for (int s : bo.sizes)
        if (s < 8 || s > 512) throw core::ConfigError(core::fmt("bench: --sizes {}; allowed: 8 … 512", s));
      if (bo.frame_rounds < 1 || bo.frame_rounds > 100)
        throw core::ConfigError(core::fmt("bench: --frame-rounds {}; allowed: 1 … 100", bo.frame_rounds));
      for (int t : bo.threads)
        if (t < 1 || t > 1024)
          throw core::ConfigError(core::fmt("bench: --threads {}; allowed: 1 … 1024", t));
      const bool only = actuator_only || frames_only;
      const auto rows = only ? std::vector<scenarios::BenchRow>{} : scenarios::run_bench(bo);
      nlohmann::json j = nlohmann::json::parse(scenarios::format_bench(rows, true));
      std::string text = only ? "" : scenarios::format_bench(rows, false);
      if (!no_frames && !actuator_only) {
        const auto fc = scenarios::measure_frame_cost(80, 1280, 720, 7);
        j["frames"] = {
            {"width", fc.width},     {"height", fc.height},       {"plane", {fc.plane_nx, fc.plane_nz}},
            {"repeats", fc.repeats}, {"read_plane_s", fc.read_s}, {"picture_s", fc.picture_s}};
        text += core::fmt(
            "flow picture {}x{} px of a {}x{} plane (speed with arrows, vorticity; median of {}): reading "
            "the plane {:.3f} s, each picture {:.3f} s (budget 0.5 s)\n",
            fc.width, fc.height, fc.plane_nx, fc.plane_nz, fc.repeats, fc.read_s, fc.picture_s);
      }
      if (!no_actuator && !frames_only) {
        const int t = *std::max_element(bo.threads.begin(), bo.threads.end());
        const auto a = scenarios::measure_actuator_cost(128, t, std::max(2.0, 3 * bo.min_seconds));
        j["actuator"] = {{"size", a.size},
                         {"threads", a.threads},
                         {"steps", a.steps},
                         {"rotor_points", a.rotor_points},
                         {"propeller_points", a.propeller_points},
                         {"lbm_step_s", a.lbm_step_s},
                         {"actuator_s", a.actuator_s},
                         {"fraction", a.fraction()},
                         {"mean_flap_iterations", a.mean_flap_iterations}};
        text += core::fmt(
            "actuator step (teetering rotor {} points + propeller {} points, D3Q19 128^3, {} threads): "
            "{:.2f} ms "
            "against an LBM step of {:.2f} ms = {:.1f} % ({} steps, {:.1f} Newton steps per flap solve)\n",
            a.rotor_points, a.propeller_points, a.threads, 1e3 * a.actuator_s, 1e3 * a.lbm_step_s,
            100 * a.fraction(), a.steps, a.mean_flap_iterations);
      }
      std::cout << (bo.json ? j.dump(2) + "\n" : text);
      if (!bench_out.empty()) {
        std::ofstream f(bench_out);
        f << j.dump(2) << "\n";
      }
      return 0;
    }
    if (*cases) {
      for (const char* const* n = scenarios::validation_case_names(); *n; ++n) std::cout << *n << "\n";
      return 0;
    }
  } catch (const core::ConfigError& e) {
    std::fprintf(stderr, "gyrosim: error: %s\n", e.what());
    return 2;
  } catch (const core::SimulationError& e) {
    std::fprintf(stderr, "gyrosim: simulation stopped: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {  // a message, never a crash; 4 says it is gyrosim's fault
    std::fprintf(stderr, "gyrosim: internal error (please report it with the input): %s\n", e.what());
    return 4;
  }
  return 0;
}
