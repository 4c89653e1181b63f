#include "scenarios/flight_checkpoint.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/log.hpp"

namespace gyro::scenarios {

namespace fs = std::filesystem;

namespace {
constexpr const char* kMagic = "gyrosim-checkpoint 1";

/// The run's checkpoint files, oldest first (the step number is zero-padded: names sort by step).
std::vector<fs::path> checkpoint_files(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("step_", 0) == 0 && e.path().extension() == ".ckpt") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}
}  // namespace

std::uint64_t fnv1a64(const std::string& data) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : data) h = (h ^ c) * 1099511628211ull;
  return h;
}

fs::path write_checkpoint(const fs::path& run_dir, long step, const std::string& fingerprint,
                          const std::string& payload, int keep) {
  const fs::path dir = run_dir / "checkpoints";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw core::ConfigError("cannot create " + dir.string() + ": " + ec.message());
  const fs::path file = dir / core::fmt("step_{:010d}.ckpt", step);
  const fs::path tmp = dir / ("." + file.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << kMagic << "\n" << fingerprint << "\n" << payload.size() << " " << fnv1a64(payload) << "\n";
    out.write(payload.data(), std::streamsize(payload.size()));
    out.close();
    if (!out) {
      fs::remove(tmp, ec);
      throw core::ConfigError(
          core::fmt("cannot write checkpoint {} ({:.1f} MB): the disk may be full or the "
                    "folder not writable",
                    file.string(), payload.size() * 1e-6));
    }
  }
  fs::rename(tmp, file, ec);
  if (ec)
    throw core::ConfigError("cannot rename " + tmp.string() + " to " + file.string() + ": " + ec.message());
  auto files = checkpoint_files(dir);
  for (std::size_t k = 0; k + std::size_t(keep) < files.size(); ++k) fs::remove(files[k], ec);
  return file;
}

LoadedCheckpoint read_newest_checkpoint(const fs::path& run_dir, const std::string& fingerprint) {
  const fs::path dir = run_dir / "checkpoints";
  auto files = checkpoint_files(dir);
  if (files.empty())
    throw core::ConfigError("--resume " + run_dir.string() + ": no checkpoint in " + dir.string() +
                            " (a run writes them when [outputs] checkpoint_every_s is set)");
  // newest first; one that is not whole (it cannot be, being renamed into place, unless the disk
  // lost it) is skipped with a warning for the one before it
  for (auto it = files.rbegin(); it != files.rend(); ++it) {
    std::ifstream in(*it, std::ios::binary);
    std::string magic, fp, sizes;
    std::getline(in, magic);
    std::getline(in, fp);
    std::getline(in, sizes);
    if (magic != kMagic) {
      core::log_info("warning: {}: not a gyrosim checkpoint of this version (\"{}\"), skipped", it->string(),
                     magic);
      continue;
    }
    if (fp != fingerprint)
      throw core::ConfigError("--resume: " + it->string() + " belongs to the lattice \"" + fp +
                              "\", this run's is \"" + fingerprint +
                              "\": resume with the same scenario file and --set options");
    std::uint64_t size = 0, sum = 0;
    std::istringstream(sizes) >> size >> sum;
    LoadedCheckpoint c{*it, std::string(std::size_t(size), '\0')};
    in.read(c.payload.data(), std::streamsize(size));
    if (!in || std::uint64_t(in.gcount()) != size || fnv1a64(c.payload) != sum) {
      core::log_info("warning: {}: incomplete or damaged (checksum), trying the one before", it->string());
      continue;
    }
    return c;
  }
  throw core::ConfigError("--resume " + run_dir.string() + ": no whole checkpoint in " + dir.string());
}

}  // namespace gyro::scenarios
