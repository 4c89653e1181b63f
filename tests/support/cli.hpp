#pragma once
/// tests/support/cli.hpp — runs the gyrosim executable (GYROSIM_EXE) from a test, with its exit code
/// and standard error, and names scratch folders after the test process (cli_test.cpp removes them
/// when every test passed).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace gyro::test {

/// The scenario files the CLI tests run (tests/scenarios/data/), with the trailing slash. Read it in
/// functions only, not in another namespace-scope initializer (see kVolumeArgs in volume_test.cpp).
inline const std::string kScenarioData = std::string(GYRO_SOURCE_DIR) + "/tests/scenarios/data/";

struct CliResult {
  int code;
  std::string err;
};

/// Runs gyrosim with `args`; `env` ("NAME=value ") goes in front of the command.
inline CliResult gyrosim(const std::string& args, const std::string& env = "") {
  namespace fs = std::filesystem;
  const fs::path log = fs::temp_directory_path() / ("gyrosim_cli_" + std::to_string(::getpid()) + ".log");
  const std::string cmd =
      env + std::string(GYROSIM_EXE) + " " + args + " 2> " + log.string() + " > /dev/null";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

/// An empty path under the temporary folder, named after this process and `name`.
inline std::filesystem::path fresh_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("gyrosim_cli_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

}  // namespace gyro::test
