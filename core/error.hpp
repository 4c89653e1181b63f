#pragma once
/// core/error.hpp — errors at API boundaries carry their context (file, key, allowed range).
#include <stdexcept>
#include <string>

namespace gyro::core {

/// Bad input: a scenario, aircraft or table that cannot be used. The message names where the problem
/// is (file and key where known) and what would be accepted.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The simulation cannot go on (watchdog: NaN or density out of band).
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gyro::core
