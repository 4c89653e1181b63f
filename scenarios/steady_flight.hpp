#pragma once
/// scenarios/steady_flight.hpp — the aircraft held in steady flight inside its lattice (issue 8):
/// the lattice is aligned with the body axes and holds the aircraft still; the air comes at the
/// body-axes velocity −(u, w) of the flight condition, so a change of angle of attack is a change of
/// the far-field direction and the fuselage is voxelised once. The rotor, propeller and tail are the
/// actuators of the coupled flight; no ground, no gear, no rigid-body motion. Each evaluation runs the
/// flow on from where the previous one left it (the flow re-converges to the new condition over
/// `settle_s`), then averages the loads over `average_s`.
///
/// A pitch rate q is felt by the actuators alone (the rotor's Coriolis flapping and ω × r at its
/// sections, at the propeller and at the tail); the lattice frame does not rotate, so the flow itself
/// sees no Coriolis or centrifugal force — quasi-steady, as a rotating-arm test would be to first
/// order in q.
#include <memory>
#include <vector>

#include "dynamics/longitudinal.hpp"
#include "scenarios/aircraft.hpp"
#include "scenarios/flight_scenario.hpp"

namespace gyro::scenarios {

/// What is held during one evaluation. Velocities are those of the c.g. in aerospace body axes (u
/// forward, w down: w > 0 is the air coming from below); q nose up.
struct FlightCondition {
  double u_m_s = 25.0, w_m_s = 0.0, q_rad_s = 0.0;
  double rotor_omega_rad_s = 30.0;
  double shaft_pitch_rad = 0.1;        // φ_R: the rotor shaft tilted back from the body's z axis
  double rotor_collective_rad = 0.0;   // the blades' pitch (a teetering rotor's rigged pitch)
  double propeller_pitch_rad = 0.3;    // θ_P at 0.75 R
  double propeller_omega_rad_s = 250;  // held (a constant-speed propeller)
};

/// Loads averaged over the window, about the c.g.
struct FlightAverages {
  dynamics::LongitudinalLoads aero;  // aerospace body axes: the whole aircraft, gravity not included
  double rotor_thrust_n = 0, rotor_h_force_n = 0, rotor_torque_n_m = 0, rotor_power_w = 0;
  double propeller_thrust_n = 0, propeller_torque_n_m = 0;
  double tail_normal_n = 0, tail_pitching_moment_n_m = 0;  // the tail panels' lift (aerospace −z) and moment
  double fuselage_drag_n = 0;
  double a1_rad = 0, b1_rad = 0;
  long steps = 0;
};

struct SteadyFlightOptions {
  DomainSpec domain;
  double settle_s = 0.6, average_s = 0.4;
  double first_settle_s = 1.5;  // the first evaluation starts from a uniform stream
};

class SteadyFlight {
 public:
  /// `tail_panels`: indices into aircraft.surfaces whose loads are reported as the tail's.
  SteadyFlight(const Aircraft& aircraft, const SteadyFlightOptions& options,
               std::vector<int> tail_panels = {});
  ~SteadyFlight();
  SteadyFlight(const SteadyFlight&) = delete;
  SteadyFlight& operator=(const SteadyFlight&) = delete;

  FlightAverages evaluate(const FlightCondition& c);
  /// The air velocity (aerospace body axes, m/s, relative to the aircraft) at points given in body
  /// axes (metres from the c.g., z up as the aircraft file), after the last evaluation.
  std::vector<core::Vec3> air_velocity(const std::vector<core::Vec3>& body_points_m) const;
  double dx_m() const;
  double dt_s() const;
  double cells() const;
  long steps() const;
  double wall_time_s() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gyro::scenarios
