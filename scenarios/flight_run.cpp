#include "scenarios/flight_run.hpp"

#include <fstream>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/log.hpp"
#include "scenarios/flight_plots.hpp"
#include "scenarios/flight_scenario.hpp"
#include "scenarios/run_output.hpp"
#include "scenarios/simulation.hpp"

namespace gyro::scenarios {

using nlohmann::json;
namespace fs = std::filesystem;

bool is_flight_scenario(const toml::table& scenario) { return scenario.contains("aircraft"); }

namespace {
/// The text after the first line (the comment that names the file the run was started with).
std::string without_first_line(const std::string& text) {
  const auto nl = text.find('\n');
  return nl == std::string::npos ? std::string() : text.substr(nl + 1);
}
std::string file_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

json run_flight_file(toml::table scenario, const std::string& file, const fs::path& dir, bool overwrite,
                     bool resume) {
  FlightScenario f = read_flight_scenario(scenario, file);  // everything checked before anything is written
  std::ostringstream resolved, aircraft;
  resolved << "# resolved scenario: " << file << " with every default that was used\n" << scenario << "\n";
  aircraft << "# resolved aircraft: " << f.aircraft.file << " with every default that was used\n"
           << f.aircraft_table << "\n";
  if (resume) {
    if (overwrite)
      throw core::ConfigError("--resume goes on with a run; --overwrite would start it afresh: give one");
    if (!fs::is_directory(dir)) throw core::ConfigError("--resume " + dir.string() + ": no such folder");
    if (fs::exists(dir / "summary.json"))
      throw core::ConfigError("--resume " + dir.string() +
                              ": the run there has finished (summary.json); nothing to resume");
    // the same scenario and aircraft, defaults and --set options included: otherwise the state would be
    // continued under other rules
    for (const auto& [name, text] : {std::pair{"scenario.resolved.toml", resolved.str()},
                                     std::pair{"aircraft.resolved.toml", aircraft.str()}})
      if (without_first_line(file_text(dir / name)) != without_first_line(text))
        throw core::ConfigError("--resume " + dir.string() + ": " + file +
                                " with these --set options does not resolve to " + (dir / name).string() +
                                ", the one the run was started with");
  }
  RunOutput out(dir, overwrite, resume ? "" : "summary.json");
  core::set_log_file((dir / "log.txt").string());
  core::log_info("gyrosim run {} -> {}{}", file, dir.string(), resume ? " (resumed)" : "");
  if (!resume) {
    out.write_atomic("scenario.resolved.toml", resolved.str());
    out.write_atomic("aircraft.resolved.toml", aircraft.str());
    std::error_code ec;  // checkpoints of an earlier attempt are not this run's
    fs::remove_all(dir / "checkpoints", ec);
  }
  try {
    json sum = run_flight(f, out, resume);
    core::log_info(
        "ground run {} m, liftoff {} s at {} m/s, max height {:.2f} m; {:.1f} s wall, {:.1f} MLUPS",
        sum["ground_run_m"].is_null() ? "-" : core::fmt("{:.1f}", sum["ground_run_m"].get<double>()),
        sum["liftoff_time_s"].is_null() ? "-" : core::fmt("{:.2f}", sum["liftoff_time_s"].get<double>()),
        sum["liftoff_speed_m_s"].is_null() ? "-"
                                           : core::fmt("{:.1f}", sum["liftoff_speed_m_s"].get<double>()),
        sum["max_height_m"].get<double>(), sum["wall_time_s"].get<double>(), sum["mlups"].get<double>());
    core::log_info("wrote {}/summary.json, history.csv, log.txt", dir.string());
    core::set_log_file("");
    return sum;
  } catch (...) {
    core::set_log_file("");
    throw;
  }
}

SweepAxis parse_sweep_axis(const std::string& text) {
  const std::string form = core::fmt(
      "--vary {}: expected KEY=A:B:STEP with A ≤ B and STEP > 0, e.g. "
      "controls.rotor_pitch.ramp_time_s=4:12:1",
      text);
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw core::ConfigError(form);
  SweepAxis a;
  a.key = text.substr(0, eq);
  std::stringstream ss(text.substr(eq + 1));
  std::string part;
  std::vector<double> abc;
  while (std::getline(ss, part, ':')) {
    try {
      std::size_t used = 0;
      abc.push_back(std::stod(part, &used));
      if (used != part.size()) throw core::ConfigError(form);
    } catch (const std::logic_error&) {
      throw core::ConfigError(form);
    }
  }
  if (abc.size() != 3 || !(abc[2] > 0) || abc[1] < abc[0]) throw core::ConfigError(form);
  const long n = long(std::floor((abc[1] - abc[0]) / abc[2] + 1e-9)) + 1;
  if (n > 1000) throw core::ConfigError(form + " (at most 1000 values)");
  for (long k = 0; k < n; ++k) a.values.push_back(abc[0] + double(k) * abc[2]);
  return a;
}

namespace {
std::string number_text(double v) {
  std::string s = core::fmt("{:.6g}", v);
  return s;
}
std::string cell(const json& j, const std::string& path) {
  const json* v = sweep_figure(j, path);
  if (!v) return "";
  if (v->is_number()) return core::fmt("{:.6g}", v->get<double>());
  if (v->is_string()) return v->get<std::string>();
  return v->dump();
}
}  // namespace

int run_sweep(const toml::table& scenario, const std::string& file, const std::vector<SweepAxis>& axes,
              const fs::path& dir) {
  if (axes.empty()) throw core::ConfigError("sweep: give at least one --vary KEY=A:B:STEP");
  std::size_t total = 1;
  for (const auto& a : axes) total *= a.values.size();
  // Check every case before running any: a bad key stops the sweep at once.
  std::vector<std::vector<double>> combos;
  for (std::size_t c = 0; c < total; ++c) {
    std::vector<double> v(axes.size());
    std::size_t rest = c;
    for (std::size_t k = axes.size(); k-- > 0;) {
      v[k] = axes[k].values[rest % axes[k].values.size()];
      rest /= axes[k].values.size();
    }
    combos.push_back(v);
  }
  auto overridden = [&](const std::vector<double>& v) {
    toml::table t = scenario;
    for (std::size_t k = 0; k < axes.size(); ++k) apply_override(t, axes[k].key + "=" + number_text(v[k]));
    return t;
  };
  for (const auto& v : combos) {
    toml::table t = overridden(v);
    (void)read_flight_scenario(t, file);
  }
  const RunOutput out(dir, false, "");  // sweep.csv is rewritten after each case; finished cases stay
  std::vector<json> results(combos.size());
  int failed = 0;
  for (std::size_t c = 0; c < combos.size(); ++c) {
    std::string name = "case";
    for (std::size_t k = 0; k < axes.size(); ++k) {
      const std::string& key = axes[k].key;
      const auto dot = key.rfind('.');
      const std::string last = dot == std::string::npos ? key : key.substr(dot + 1);
      name = core::fmt("{}_{}={}", name, last, number_text(combos[c][k]));
    }
    const fs::path case_dir = dir / name;
    if (fs::exists(case_dir / "summary.json")) {
      std::ifstream in(case_dir / "summary.json");
      results[c] = json::parse(in);
      core::log_info("sweep case {}/{} {}: finished before, kept", c + 1, combos.size(), name);
    } else {
      core::log_info("sweep case {}/{} {}", c + 1, combos.size(), name);
      try {
        // a case stopped part-way (the sweep was killed) goes on from its newest checkpoint
        std::error_code ec;
        const bool resumable =
            fs::is_directory(case_dir / "checkpoints", ec) && !fs::is_empty(case_dir / "checkpoints", ec);
        std::optional<json> resumed;
        if (resumable) {
          try {
            resumed = run_flight_file(overridden(combos[c]), file, case_dir, false, true);
          } catch (const core::ConfigError& e) {
            core::log_info("warning: sweep case {} not resumed ({}); it starts afresh", name, e.what());
          }
        }
        results[c] = resumed ? *resumed : run_flight_file(overridden(combos[c]), file, case_dir, true);
      } catch (const core::SimulationError& e) {
        std::ifstream in(case_dir / "summary.json");
        results[c] = in ? json::parse(in) : json{{"status", "failed"}, {"error", e.what()}};
      }
    }
    if (results[c].value("status", "") != "completed") ++failed;
    // the table so far: status, the figures of sweep_figures (nested ones by dotted name), wall time
    std::vector<std::string> columns = {"status"};
    for (const SweepFigure& fig :
         sweep_figures(std::vector<json>(results.begin(), results.begin() + std::ptrdiff_t(c) + 1)))
      columns.emplace_back(fig.path);
    columns.insert(columns.end(), {"wall_time_s", "mlups"});
    std::ostringstream csv;
    for (const auto& a : axes) csv << a.key << ",";
    for (std::size_t k = 0; k < columns.size(); ++k)
      csv << columns[k] << (k + 1 < columns.size() ? "," : "\n");
    for (std::size_t r = 0; r <= c; ++r) {
      for (double v : combos[r]) csv << number_text(v) << ",";
      for (std::size_t k = 0; k < columns.size(); ++k)
        csv << cell(results[r], columns[k]) << (k + 1 < columns.size() ? "," : "\n");
    }
    out.write_atomic("sweep.csv", csv.str());
    try {  // the picture follows the table after every case; a failure to draw only warns
      std::vector<std::string> keys;
      for (const auto& a : axes) keys.push_back(a.key);
      plot_sweep(
          keys, std::vector<std::vector<double>>(combos.begin(), combos.begin() + std::ptrdiff_t(c) + 1),
          std::vector<json>(results.begin(), results.begin() + std::ptrdiff_t(c) + 1), dir / "sweep.png",
          core::fmt("sweep of {} ({} of {} cases)", fs::path(file).stem().string(), c + 1, combos.size()));
    } catch (const std::exception& e) {
      core::log_info("warning: sweep.png not drawn: {}", e.what());
    }
  }
  core::log_info("sweep: {} cases, {} failed; wrote {}/sweep.csv", combos.size(), failed, dir.string());
  return failed;
}

}  // namespace gyro::scenarios
