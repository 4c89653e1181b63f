#pragma once
/// tests/fuzz/fuzz_target.hpp — what every fuzz target asserts (issue 9): a reader either accepts the
/// input or throws core::ConfigError whose message names the file; anything else — another exception,
/// a crash, a hang, a leak, undefined behaviour (ASan/UBSan) — is a finding. Built two ways: with
/// clang's libFuzzer (preset `fuzz`, tools/fuzz.sh) and, without it, as a replay of the corpus under
/// the sanitizers of the debug preset (replay_main.cpp; label `unit`).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.hpp"

namespace gyro::fuzz {

/// Runs `read` on the input; aborts when a rejection does not name `file`.
template <class F>
void expect_clear_rejection(const std::string& file, F&& read) {
  try {
    read();
  } catch (const core::ConfigError& e) {
    const std::string what = e.what();
    if (what.find(file) == std::string::npos) {
      std::fprintf(stderr, "rejection without the file name %s: %s\n", file.c_str(), what.c_str());
      std::abort();
    }
  }
}

}  // namespace gyro::fuzz
