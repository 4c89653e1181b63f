// tests/scenarios/bench_test.cpp ↔ scenarios/bench.hpp: the frame-cost summary of `gyrosim bench`
// is the median over its rounds, so one stray round on a shared machine does not move it (a mean
// would), and its range shows the spread.
#include "scenarios/bench.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace gyro::scenarios;

TEST(BenchSummary, RoundSpreadIsTheMedianAndRange) {
  const RoundSpread odd = round_spread({0.3, -0.1, 0.2});
  EXPECT_EQ(odd.rounds, 3);
  EXPECT_DOUBLE_EQ(odd.median, 0.2);
  EXPECT_DOUBLE_EQ(odd.low, -0.1);
  EXPECT_DOUBLE_EQ(odd.high, 0.3);
  const RoundSpread even = round_spread({10.0, 1.0, 3.0, 2.0});  // the middle two's mean
  EXPECT_DOUBLE_EQ(even.median, 2.5);
  EXPECT_EQ(round_spread({}).rounds, 0);
}

namespace {
BenchRow row(const char* setup, int pair, double mlups, double fluid = 1.0) {
  BenchRow r{};
  r.lattice = "D3Q19", r.setup = setup, r.pair = pair, r.cells = 128L * 128 * 128, r.threads = 2;
  r.mlups = mlups, r.bytes_per_cell = 156, r.bandwidth_gb_s = 10, r.steps = 10, r.special_fraction = 0;
  r.fluid_fraction = fluid;
  return r;
}
}  // namespace

TEST(BenchSummary, FrameCostIsTheMedianOverRounds) {
  // forced periodic box 100 MLUPS each round; the frame (half its cells solid) 80, 80 and a stray
  // 40: step time +25, +25, +150 % (mean +66.7 %), per non-solid cell +150, +150, +400 %; without
  // the sponge 100, 90, 100: the sponge alone +25, +12.5, +150 %
  std::vector<BenchRow> rows;
  const double frame[3] = {80, 80, 40}, bare[3] = {100, 90, 100};
  for (int p = 1; p <= 3; ++p) {
    rows.push_back(row("periodic_forced", p, 100));
    rows.push_back(row("aircraft_frame", p, frame[p - 1], 0.5));
    rows.push_back(row("frame_no_sponge", p, bare[p - 1], 0.5));
  }
  const std::string s = format_bench(rows, false);
  EXPECT_NE(s.find("aircraft_frame (far field with sponge + moving ground): step time +25.0 % (median of 3 "
                   "rounds, +25.0 … +150.0)"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("aircraft_frame: boundary work (ground and far field) +150.0 % (median of 3 rounds, "
                   "+150.0 … +400.0)"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("the sponge alone: aircraft_frame's step +25.0 % (median of 3 rounds, +12.5 … +150.0)"),
            std::string::npos)
      << s;
}
