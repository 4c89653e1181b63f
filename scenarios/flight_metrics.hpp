#pragma once
/// scenarios/flight_metrics.hpp — the figures of the jump takeoff and of the engine-failure glide
/// (issue 7) read off the flight's trace and events: apex of the jump, the sink after it, the lowest
/// rotor speed, the time to a steady climb; the height, touchdown and glide after an engine failure.
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

namespace gyro::scenarios {

/// One history row's worth of the state.
struct FlightSample {
  double t = 0, x = 0, height = 0, vx = 0, vz = 0, rotor_rpm = 0;
};

/// `events` as summary.json lists them (liftoff/touchdown objects with time_s, distance_m,
/// vertical_speed_m_s, ground_speed_m_s). `failure_time_s`: when the engine stopped, if it did.
/// Returns {"jump": {...}} after a liftoff and {"engine_failure": {...}} after a failure; a figure the
/// flight never reached is null.
nlohmann::json flight_metrics(const std::vector<FlightSample>& trace, const nlohmann::json& events,
                              std::optional<double> failure_time_s);

}  // namespace gyro::scenarios
