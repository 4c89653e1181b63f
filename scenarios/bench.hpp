#pragma once
/// scenarios/bench.hpp — `gyrosim bench`: memory bandwidth and LBM throughput measured in one run,
/// so every MLUPS figure is reported as a fraction of this machine's limit (DESIGN.md §4).
#include <string>
#include <vector>

namespace gyro::scenarios {

struct BenchOptions {
  std::vector<std::string> lattices{"D3Q19", "D3Q27"};
  std::vector<int> sizes{64, 128, 256};
  std::vector<int> threads{1, 2};
  double min_seconds = 1.0;    // time each case for at least this long
  bool frame_overhead = true;  // also time the aircraft frame against the periodic box (D3Q19)
  int frame_rounds = 3;        // rounds of it, its three cases stepped in turn within each
  bool json = false;
};

struct BenchRow {
  std::string lattice;
  // "periodic", "periodic_forced" (the frame rounds' reference), "aircraft_frame" (with its sponge)
  // or "frame_no_sponge" (the same frame, its optional sponge off)
  std::string setup;
  int pair = 0;  // 1 … frame_rounds for the interleaved frame-overhead rounds, 0 otherwise
  long cells;
  int threads;
  double mlups;
  double bytes_per_cell;
  double bandwidth_gb_s;     // STREAM-like copy with the same thread count
  double fraction_of_limit;  // mlups / (bandwidth / bytes_per_cell)
  // in-place update a[i] = s·a[i] with the same thread count, and the fraction against it: the
  // like-for-like reference of an in-place (esoteric-pull) step, stricter than the copy's
  double update_bandwidth_gb_s = 0;
  double fraction_of_update_limit = 0;
  long steps;
  double special_fraction;    // share of cells on the general (non-vectorized) path
  double fluid_fraction = 1;  // share of cells that are not solid (the aircraft frame's ground is)
  // aircraft frame only: time of each boundary part over the bulk pass's time (lbm::StepProfile);
  // `setters` is set_frame + set_ground, called before every step
  double face_prepass = 0, link_prepass = 0, special = 0, setters = 0;
  double boundary_fraction() const { return face_prepass + link_prepass + special + setters; }
};

/// STREAM "copy" b[i] = a[i] on `threads` threads over 2 × 256 MiB; bytes counted as STREAM does
/// (read + write, 8 B per float element). Best of 10 (first touch done before timing).
double measure_copy_bandwidth_gb_s(int threads);
/// In-place update a[i] = s·a[i] on `threads` threads over 512 MiB, 8 B per element (read + write).
/// A copy's stores first read the line they write (write-allocate), so it moves 12 B per element
/// for the 8 it is credited with; a cell update of esoteric pull reads every line it writes and pays
/// no such read, as this loop does. Best of 10.
double measure_update_bandwidth_gb_s(int threads);

std::vector<BenchRow> run_bench(const BenchOptions& options);
/// Median, lowest and highest of per-round values (all 0 for none).
struct RoundSpread {
  double median = 0, low = 0, high = 0;
  int rounds = 0;
};
RoundSpread round_spread(std::vector<double> values);
/// Human-readable table or JSON (one object with "rows"), as options.json says. The table's summary
/// gives the frame's costs per round as the median over the rounds, with their range: on a shared
/// machine single rounds stray by tens of per cent (docs/BENCHMARKS.md), and a mean follows them.
std::string format_bench(const std::vector<BenchRow>& rows, bool as_json);

}  // namespace gyro::scenarios
