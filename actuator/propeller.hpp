#pragma once
/// actuator/propeller.hpp — the engine and propeller speed (DESIGN.md §5). The propeller itself is a
/// BladeElementDisc without flapping; this is what turns it:
///  - Governed: a constant-speed propeller. The engine gives its available power (throttle × P(Ω),
///    torque-limited at low speed); the governor moves the blade pitch to hold the rpm target, more
///    pitch when the propeller overspeeds. With a thrust target instead, the pitch follows the
///    thrust error and the throttle governs the rpm (up to full power).
///  - FixedPitch: the pitch stays; the rpm is wherever engine and propeller torques balance.
///  - Engine failure: Stopped (the propeller is held at rest; its disc then only blocks the flow) or
///    Windmilling (no engine torque, only the engine's drag: the air turns the propeller).
/// Speeds follow I dΩ/dt = Q_engine + Q_aero (Q_aero from the disc, driving positive), integrated with
/// the coupling step.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gyro::actuator {

enum class PropellerMode { Governed, FixedPitch };
enum class EngineFailure { None, Stopped, Windmilling };

struct EngineModel {
  double max_power_w = 75000.0;   // full throttle, at every rpm unless a curve is given
  double max_torque_n_m = 400.0;  // at the propeller shaft (low-speed limit)
  /// Full-throttle power against propeller rpm, linear between points and held beyond; empty: max_power_w.
  std::vector<std::pair<double, double>> power_curve_rpm_w;
  double inertia_kg_m2 = 0.5;     // engine + gearbox + propeller about the propeller shaft
  double drag_torque_n_m = 15.0;  // engine friction and compression when the air turns it (windmilling)
  double available_power_w(double omega_rad_s) const;
  void validate(const std::string& where) const;
};

struct PropellerControls {
  PropellerMode mode = PropellerMode::Governed;
  double throttle = 1.0;                  // 0 … 1
  double rpm_target = 2400.0;             // governed mode
  std::optional<double> thrust_target_n;  // governed mode: pitch follows thrust, throttle holds rpm
  double pitch_rad = 0.35;                // fixed-pitch mode: the pitch; governed: the starting pitch
  double pitch_min_rad = 0.0, pitch_max_rad = 0.8;
  EngineFailure failure = EngineFailure::None;
};

class PropellerDrive {
 public:
  PropellerDrive(EngineModel engine, double omega_rad_s, double pitch_rad);
  double omega_rad_s() const { return omega_; }
  double pitch_rad() const { return pitch_; }
  double engine_torque_n_m() const { return engine_torque_; }
  double throttle() const { return throttle_; }
  /// Advance by dt with the propeller's aerodynamic torque (driving positive) and thrust of this step.
  void advance(double dt_s, double aero_torque_n_m, double thrust_n, const PropellerControls& c);

  /// Governor gains: pitch rate per relative overspeed (rad/s), pitch rate per relative thrust error
  /// (rad/s), throttle rate per relative underspeed (1/s). Chosen so the loops settle in a fraction
  /// of a second, slower than the rotor-speed dynamics they act on, as real governors are.
  double pitch_gain_rad_s = 4.0, thrust_gain_rad_s = 0.5, throttle_gain_per_s = 20.0;

  /// Checkpoints (core/archive.hpp): speed, pitch, throttle and engine torque.
  template <class Ar>
  void serialize(Ar& ar) {
    ar(omega_, pitch_, throttle_, engine_torque_);
  }

 private:
  EngineModel engine_;
  double omega_, pitch_, throttle_ = 1.0, engine_torque_ = 0.0;
};

}  // namespace gyro::actuator
