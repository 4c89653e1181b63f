#pragma once
// tests/support/config_error.hpp — the message of the core::ConfigError a call throws ("" if none):
// the tests of bad input assert on what the message names.
#include <functional>
#include <string>

#include "core/error.hpp"

namespace gyro::test {

inline std::string config_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace gyro::test
