/// gyrosim-bench — the benchmark alone, for builds of the lbm library only (offload compile checks
/// and device runs): `gyrosim-bench [--json]`.
#include <cstring>
#include <iostream>

#include "scenarios/bench.hpp"

int main(int argc, char** argv) {
  gyro::scenarios::BenchOptions o;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--json") == 0) o.json = true;
    if (std::strcmp(argv[a], "--quick") == 0) o.sizes = {64}, o.min_seconds = 0.2;
  }
  std::cout << gyro::scenarios::format_bench(gyro::scenarios::run_bench(o), o.json);
}
