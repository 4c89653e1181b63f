#include "scenarios/run_output.hpp"

#include <fstream>

#include "core/error.hpp"

namespace gyro::scenarios {

namespace fs = std::filesystem;

RunOutput::RunOutput(fs::path dir, bool overwrite, const std::string& marker) : dir_(std::move(dir)) {
  std::error_code ec;
  if (!marker.empty() && fs::exists(dir_ / marker, ec) && !overwrite)
    throw core::ConfigError("output folder " + dir_.string() + " already holds a " + marker +
                            "; choose another --out or pass --overwrite");
  fs::create_directories(dir_, ec);
  if (ec) throw core::ConfigError("cannot create output folder " + dir_.string() + ": " + ec.message());
  if (overwrite && !marker.empty()) fs::remove(dir_ / marker, ec);
}

void RunOutput::write_atomic(const std::string& name, const std::string& content) const {
  const fs::path tmp = dir_ / ("." + name + ".tmp"), dst = dir_ / name;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) throw core::ConfigError("cannot write " + tmp.string());
  }
  fs::rename(tmp, dst);
}

}  // namespace gyro::scenarios
