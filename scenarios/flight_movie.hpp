#pragma once
/// scenarios/flight_movie.hpp — an MP4 of each frame sequence (one per field and plane) through
/// ffmpeg, when it is installed; without it the frames stay and the log says how to get the movie.
#include <filesystem>
#include <string>
#include <vector>

namespace gyro::scenarios {

/// frames/<field>_<plane>_t<time>.png for the listed times → <field>_<plane>.mp4 in `run_dir`, each
/// frame shown 1/fps s. The ffmpeg executable is $GYRO_FFMPEG, else "ffmpeg" on the PATH.
/// Returns the movies written; a missing ffmpeg or a failed encoding is logged, not thrown.
std::vector<std::string> write_movies(const std::filesystem::path& run_dir,
                                      const std::vector<std::string>& fields,
                                      const std::vector<std::string>& planes,
                                      const std::vector<double>& times_s, double fps);

}  // namespace gyro::scenarios
