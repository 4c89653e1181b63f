#pragma once
/// scenarios/validation_cases.hpp — the LBM validation cases (issue 2, docs/VALIDATION.md), each
/// defined by a TOML table and returning its measured quantities next to the reference. The same
/// code runs from `gyrosim run scenarios/validation/*.toml` and from the tests.
#include <toml++/toml.h>

#include <nlohmann/json.hpp>
#include <string>

namespace gyro::scenarios {

/// Names accepted as `case = "…"`.
const char* const* validation_case_names();

/// Runs the case described by `scenario` (keys: case, lattice, collision, [params]); `file` names the
/// source in error messages. Unused or out-of-range keys throw core::ConfigError. The scenario table
/// is completed with the defaults actually used (the resolved scenario).
nlohmann::json run_validation_case(toml::table& scenario, const std::string& file);

}  // namespace gyro::scenarios
