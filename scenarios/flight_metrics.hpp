#pragma once
/// scenarios/flight_metrics.hpp — the figures of the jump takeoff and of the engine-failure glide
/// (issue 7) read off the flight's trace and events: apex of the jump, the sink after it, the lowest
/// rotor speed, the time to a steady climb; the height, touchdown and glide after an engine failure.
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

namespace gyro::scenarios {

/// The rotor's energy account (J): its kinetic energy ½ I Ω² now, and from the start of the flight
/// the work of the drive (clutch in), the aerodynamic power −Q Ω it gave (= thrust work + air + profile
/// + flap, see actuator::DiscLoads), split into the work of its force on the moving aircraft (F·V_cg,
/// 3-DOF), the energy given to the air (ground frame), the section-drag loss and the flap work, and
/// the bearing friction loss.
struct RotorEnergy {
  double kinetic = 0, drive = 0, aero = 0, thrust = 0, air = 0, profile = 0, flap = 0, friction = 0;
};

/// One history row's worth of the state.
struct FlightSample {
  double t = 0, x = 0, height = 0, vx = 0, vz = 0, rotor_rpm = 0;
  bool clutch = false;
  RotorEnergy energy;
};

/// `events` as summary.json lists them (liftoff/touchdown objects with time_s, distance_m,
/// vertical_speed_m_s, ground_speed_m_s). `failure_time_s`: when the engine stopped, if it did.
/// Returns {"jump": {...}} after a liftoff and {"engine_failure": {...}} after a failure; a figure the
/// flight never reached is null. Always {"rotor_energy": {...}}: the account from the last release of
/// the clutch (or the start) to the jump's apex (or the end): the kinetic energy the rotor lost, where
/// it went, and the relative balance error |ΔE_kin + aero + friction − drive| / |ΔE_kin|.
nlohmann::json flight_metrics(const std::vector<FlightSample>& trace, const nlohmann::json& events,
                              std::optional<double> failure_time_s);

}  // namespace gyro::scenarios
