#pragma once
/// scenarios/flight_scenario.hpp — a flight scenario file (DESIGN.md §8): which aircraft, the lattice
/// around it, the initial state, the control schedules, events on the state that change controls, the
/// stop conditions and the outputs. Read and checked completely before the first step.
#include <optional>
#include <string>
#include <vector>

#include "actuator/propeller.hpp"
#include "dynamics/rigid_body.hpp"
#include "lbm/solver.hpp"
#include "scenarios/aircraft.hpp"
#include "scenarios/flight_frames.hpp"
#include "scenarios/schedule.hpp"

namespace gyro::scenarios {

/// The lattice that moves with the aircraft (DESIGN.md §3, §8). Extents are in rotor radii about the
/// rotor hub: `ahead` along +x (the direction of flight), `behind`, to each side, above and below.
struct DomainSpec {
  std::string lattice = "D3Q19";
  lbm::CollisionKind collision = lbm::CollisionKind::Trt;
  double smagorinsky_c = 0.16;
  int cells_per_radius = 10;
  double ahead_r = 3.0, behind_r = 5.0, side_r = 2.5, above_r = 2.5, below_r = 1.5;
  int ground_cells = 2;         // solid layers kept under the ground at the start, at least
  double max_speed_m_s = 45.0;  // the largest air speed relative to the lattice the run may reach
  double u_lattice_limit = 0.1;
  double tau = 0.51;  // floor of the relaxation time (LES adds its eddy viscosity on top)
  int sponge_cells = 0;
  bool sponge_inflow = false;  // the sponge in front of the inflow faces too, not only the outflow ones
  bool sponge_keeps_momentum = false;  // sponge_target = "momentum" (lbm::SolverConfig)
  double ease_in_s = 0.2;              // the disc forcing rises linearly over this time from the start
  /// 6-DOF: the fuselage is voxelised anew when its turn since the last time moves its farthest
  /// point by this many cells (between times the wall keeps its place and turns with ω only)
  double revoxelise_cells = 0.25;
};

struct InitialState {
  double speed_m_s = 0.0;
  std::optional<double> height_m;  // c.g. above the runway; unset: resting on the gear
  double pitch_rad = 0.0;
  double rotor_rpm = 200.0, propeller_rpm = 2400.0, propeller_pitch_rad = 0.25;
};

enum class PropellerControl { Thrust, Rpm, FixedPitch };

struct Controls {
  Schedule rotor_pitch;       // φ_R, rad: shaft tilted back from the body's z axis
  Schedule rotor_bank;        // rad
  Schedule rotor_collective;  // θ_R, rad
  Schedule cyclic_cos, cyclic_sin;
  PropellerControl propeller = PropellerControl::Thrust;
  Schedule propeller_thrust;      // N (thrust mode)
  Schedule propeller_rpm;         // rpm (thrust and rpm modes: the governed speed)
  Schedule propeller_pitch;       // rad (fixed-pitch mode)
  Schedule throttle;              // 0 … 1 (rpm and fixed-pitch modes)
  double clutch_release_s = 0.0;  // pre-rotator engaged before this time
  double brake_release_s = 0.0;   // wheel brakes on before this time
};

/// A control an event sets: from the event on, it ramps from its value then to `value` (SI) over the
/// event's ramp_s, and holds there.
struct ControlTarget {
  enum class Control { RotorPitch, RotorCollective, PropellerThrust, PropellerRpm, Throttle } control;
  double value = 0.0;
};

/// "When <condition> (and `delay_s` later): do <actions>".
struct Event {
  /// Height: the height reaches `at` or more; BelowHeight: it falls to `at` or less after having been
  /// above it (on the way down: a flare).
  enum class When { Time, Height, BelowHeight, Airspeed, Liftoff, Touchdown } when = When::Time;
  double at = 0.0;  // threshold (s, m, m/s); unused for liftoff/touchdown
  double delay_s = 0.0;
  std::string name;
  std::optional<actuator::EngineFailure> engine;
  std::optional<bool> clutch;
  std::optional<double> brake;
  std::vector<ControlTarget> targets;
  double ramp_s = 0.0;
  bool stop = false;
};

/// 6-DOF: the pilot's stick holding an attitude (a real gyroplane needs it from the moment it rotates:
/// the disc tilted back 20° pitches the nose up once the nose wheel lifts, the engine's torque rolls
/// the airframe). A PID law on a rotor shaft angle, added to its schedule: δ = −k e − k_rate ė − k_i ∫e
/// dt with e = a − a_target, within ±limit (the integral stops growing where its term alone reaches
/// the limit). Roll (right side down positive, rate p) acts on the shaft bank, pitch (nose up, rate q)
/// on the shaft pitch φ_R; engaged from the start (or from the first liftoff). With the thrust T at the
/// hub a height h over the c.g., k = 1 gives a stiffness T h per radian (6.6 kN m for the demo
/// gyroplane climbing); k_rate = 0.3 s (roll, 250 kg m²) and 0.5 s (pitch, 700 kg m²) give damping
/// ratios near 0.7. The integral is off by default (k_i = 0: a stability augmentation, the attitude
/// settles where the aircraft's own moments balance the stick's spring); k_i = 0.5 /s trims the error
/// out in a few seconds where the target can be held within the limit (a level roll can; a pitch
/// attitude far from the one the forces ask for cannot, and the saturated integral then rocks it).
struct AttitudeHold {
  double target_rad = 0.0;
  double gain = 1.0;                 // rad of shaft angle per rad of attitude error
  double rate_gain_s = 0.3;          // rad of shaft angle per rad/s of attitude rate
  double integral_gain_per_s = 0.0;  // rad of shaft angle per rad s of integrated error
  double limit_rad = 0.1745;
  bool from_liftoff = false;
  static double clamp(double v, double l) { return v < -l ? -l : (v > l ? l : v); }
  double command_rad(double angle_rad, double rate_rad_s, double integral_rad_s) const {
    return clamp(
        -gain * (angle_rad - target_rad) - rate_gain_s * rate_rad_s - integral_gain_per_s * integral_rad_s,
        limit_rad);
  }
  void integrate(double angle_rad, double dt_s, double& integral_rad_s) const {
    integral_rad_s += (angle_rad - target_rad) * dt_s;
    if (integral_gain_per_s > 0) integral_rad_s = clamp(integral_rad_s, limit_rad / integral_gain_per_s);
  }
};

struct StopRule {
  double time_s = 30.0;
  std::optional<double> after_liftoff_s, height_m, after_touchdown_s;
};

struct FlightScenario {
  std::string file, description;
  Aircraft aircraft;
  toml::table aircraft_table;  // as resolved (defaults filled in)
  dynamics::Freedom freedom = dynamics::Freedom::ThreeDof;
  DomainSpec domain;
  InitialState initial;
  Controls controls;
  std::optional<AttitudeHold> roll_hold, pitch_hold;  // [pilot] (6-DOF only)
  std::vector<Event> events;
  StopRule stop;
  double history_interval_s = 0.05;
  FrameSpec frames;
  double volume_every_s = 0;      // ParaView output interval (0: none)
  double checkpoint_every_s = 0;  // simulated time between checkpoints (0: none)
  bool plots = true;              // history.png at the end
  Vec3 wind_m_s = Vec3::Zero();
};

/// The aircraft file named by `aircraft` in a scenario or study file (relative to it), with the
/// file's `aircraft_set = ["key=value", ...]` changes applied; `aircraft_table` receives it resolved.
Aircraft read_named_aircraft(ParamReader& top, const std::string& file, toml::table& aircraft_table);

/// Reads a [domain] table (every key checked).
void read_domain(ParamReader& d, DomainSpec& s);

/// Reads the scenario (the defaults it used are recorded in `scenario`) and the aircraft file it names.
FlightScenario read_flight_scenario(toml::table& scenario, const std::string& file);

}  // namespace gyro::scenarios
