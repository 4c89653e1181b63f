#pragma once
/// scenarios/flight_checkpoint.hpp — checkpoint files of a flight (issue 9): RUN/checkpoints/
/// step_<step>.ckpt, each the complete state of the run after that step (core/archive.hpp), written
/// under a temporary name and renamed into place so that a run killed at any moment leaves the
/// previous checkpoint whole. A header line names the format, the lattice the state belongs to
/// (lattice, extent, dx, dt), the payload's size and its FNV-1a checksum; a file that does not match
/// them is refused with what to do instead.
#include <cstdint>
#include <filesystem>
#include <string>

namespace gyro::scenarios {

/// Writes the checkpoint of `step` and removes all but the newest `keep` of the run's checkpoints.
/// Returns the file written.
std::filesystem::path write_checkpoint(const std::filesystem::path& run_dir, long step,
                                       const std::string& fingerprint, const std::string& payload,
                                       int keep = 2);

struct LoadedCheckpoint {
  std::filesystem::path file;
  std::string payload;
};
/// The newest checkpoint of the run whose header matches `fingerprint` and whose payload is whole.
/// Throws core::ConfigError when there is none (naming the folder and the key that makes them), or
/// when the newest was written for another lattice.
LoadedCheckpoint read_newest_checkpoint(const std::filesystem::path& run_dir, const std::string& fingerprint);

/// FNV-1a, 64 bits (Fowler, Noll, Vo): a cheap check that the payload is the one written.
std::uint64_t fnv1a64(const std::string& data);

}  // namespace gyro::scenarios
