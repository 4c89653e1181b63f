#pragma once
/// scenarios/run_output.hpp — the output folder of a run: refuses to overwrite a finished result
/// unless asked, writes files atomically (temporary name, then rename) so that nothing half-written
/// ever looks like a result.
#include <filesystem>
#include <string>

namespace gyro::scenarios {

class RunOutput {
 public:
  /// Creates `dir`. If it already holds a result.json, throws ConfigError unless overwrite is set.
  RunOutput(std::filesystem::path dir, bool overwrite);
  const std::filesystem::path& dir() const { return dir_; }
  /// Writes `content` to dir/name via dir/.name.tmp and rename().
  void write_atomic(const std::string& name, const std::string& content) const;

 private:
  std::filesystem::path dir_;
};

}  // namespace gyro::scenarios
