// Fuzz target: the airfoil-table reader (docs/AIRFOILS.md) and a look-up in what it accepts.
#include <cstddef>
#include <cstdint>
#include <sstream>

#include "actuator/airfoil.hpp"
#include "fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  gyro::fuzz::expect_clear_rejection("fuzz.dat", [&] {
    const auto table = gyro::actuator::parse_airfoil_table(in, "fuzz.dat");
    for (double a : {-3.0, -0.2, 0.0, 0.1, 3.1}) (void)table.at(a, 1e6, 0.2);
  });
  return 0;
}
