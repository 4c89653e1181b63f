#pragma once
/// scenarios/flight_run.hpp — `gyrosim run` on a flight scenario and `gyrosim sweep` over its keys
/// (DESIGN.md §8): the output folder holds history.csv, events in summary.json, the resolved scenario
/// and aircraft, and log.txt. A sweep keeps every finished case and never recomputes it.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenarios/params.hpp"

namespace gyro::scenarios {

/// True when the scenario describes a flight (it names an aircraft) rather than a validation case.
bool is_flight_scenario(const toml::table& scenario);

/// Reads, checks and runs the flight in `dir` (created). Throws ConfigError before the first step on
/// bad input, or when `dir` already holds a summary.json and overwrite is not set. `resume`: go on
/// from the newest checkpoint in `dir`, which must hold an unfinished run of the same resolved scenario.
nlohmann::json run_flight_file(toml::table scenario, const std::string& file,
                               const std::filesystem::path& dir, bool overwrite, bool resume = false);

/// One varied key: values from `from` to `to` (inclusive) in steps of `step`.
struct SweepAxis {
  std::string key;
  std::vector<double> values;
};
/// Parses KEY=A:B:STEP; throws ConfigError with the accepted form.
SweepAxis parse_sweep_axis(const std::string& text);

/// Runs every combination of the axes (the first varies slowest) in dir/case_..., skipping the
/// finished ones, and writes dir/sweep.csv after each case. Returns the number of failed cases.
int run_sweep(const toml::table& scenario, const std::string& file, const std::vector<SweepAxis>& axes,
              const std::filesystem::path& dir);

}  // namespace gyro::scenarios
