#include "scenarios/flight_movie.hpp"

#include <cstdlib>
#include <fstream>

#include "core/format.hpp"
#include "core/log.hpp"

namespace gyro::scenarios {
namespace fs = std::filesystem;

namespace {
std::string ffmpeg_command() {
  const char* env = std::getenv("GYRO_FFMPEG");
  return env && *env ? env : "ffmpeg";
}

/// A word for the shell, in single quotes.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

std::vector<std::string> write_movies(const fs::path& run_dir, const std::vector<std::string>& fields,
                                      const std::vector<std::string>& planes,
                                      const std::vector<double>& times_s, double fps) {
  std::vector<std::string> written;
  const std::string ffmpeg = ffmpeg_command();
  if (std::system((quoted(ffmpeg) + " -version > /dev/null 2>&1").c_str()) != 0) {
    core::log_info(
        "movie: '{}' not found; the frames are in {}/frames (install it with apt-get install ffmpeg, "
        "or set GYRO_FFMPEG)",
        ffmpeg, run_dir.string());
    return written;
  }
  for (const std::string& plane : planes)
    for (const std::string& field : fields) {
      // the concat demuxer takes the frames in time order (a glob would sort t10 before t2)
      const fs::path list = run_dir / "frames" / core::fmt("{}_{}.ffconcat", field, plane);
      std::size_t present = 0;
      {
        std::ofstream l(list);
        l << "ffconcat version 1.0\n";
        std::string last;
        for (double t : times_s) {
          const std::string name = core::fmt("{}_{}_t{:.2f}.png", field, plane, t);
          if (!fs::exists(run_dir / "frames" / name)) continue;
          l << "file '" << name << "'\nduration " << 1.0 / fps << "\n";
          last = name;
          ++present;
        }
        if (!last.empty()) l << "file '" << last << "'\n";  // the demuxer holds the last one its duration
      }
      if (present < 2) {
        fs::remove(list);
        continue;
      }
      const fs::path movie = run_dir / core::fmt("{}_{}.mp4", field, plane);
      const std::string cmd =
          quoted(ffmpeg) + " -y -loglevel error -f concat -safe 0 -i " + quoted(list.string()) +
          " -vf 'fps=25,pad=ceil(iw/2)*2:ceil(ih/2)*2,format=yuv420p' -c:v libx264 " +
          quoted(movie.string()) + " > " + quoted((run_dir / "ffmpeg.log").string()) + " 2>&1";
      if (std::system(cmd.c_str()) == 0) {
        written.push_back(movie.filename().string());
        core::log_info("movie: wrote {} ({} frames)", movie.string(), present);
      } else {
        core::log_info("movie: ffmpeg failed for {} (see {}/ffmpeg.log)", movie.string(), run_dir.string());
      }
      fs::remove(list);
    }
  return written;
}

}  // namespace gyro::scenarios
