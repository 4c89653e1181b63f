// Fuzz target: the TOML reader with the flight-scenario reader on top (which also reads the aircraft
// file it names, relative to scenarios/), and the aircraft reader on inputs that name no aircraft.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_target.hpp"
#include "scenarios/aircraft.hpp"
#include "scenarios/flight_scenario.hpp"
#include "scenarios/params.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // beside the real scenario files, so that aircraft = "aircraft/demo_gyroplane.toml" resolves
  static const std::string file = std::string(GYRO_SOURCE_DIR) + "/scenarios/fuzz.toml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  gyro::fuzz::expect_clear_rejection(file, [&] {
    toml::table t = gyro::scenarios::parse_toml(text, file);
    if (t.contains("aircraft")) {
      (void)gyro::scenarios::read_flight_scenario(t, file);
    } else {
      (void)gyro::scenarios::read_aircraft(t, file);
    }
  });
  return 0;
}
