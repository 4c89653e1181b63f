#include "actuator/propeller.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace gyro::actuator {

namespace {
using core::kRpm;
}

double EngineModel::available_power_w(double omega) const {
  if (power_curve_rpm_w.empty()) return max_power_w;
  const double rpm = omega / kRpm;
  const auto& c = power_curve_rpm_w;
  if (rpm <= c.front().first) return c.front().second;
  if (rpm >= c.back().first) return c.back().second;
  std::size_t hi = 1;
  while (c[hi].first < rpm) ++hi;
  const double t = (rpm - c[hi - 1].first) / (c[hi].first - c[hi - 1].first);
  return c[hi - 1].second + t * (c[hi].second - c[hi - 1].second);
}

void EngineModel::validate(const std::string& where) const {
  auto bad = [&](const std::string& what) { throw core::ConfigError(where + ": " + what); };
  if (!(max_power_w > 0)) bad("max_power_w must be > 0");
  if (!(max_torque_n_m > 0)) bad("max_torque_n_m must be > 0");
  if (!(inertia_kg_m2 > 0)) bad("inertia_kg_m2 must be > 0");
  if (drag_torque_n_m < 0) bad("drag_torque_n_m must be >= 0");
  for (std::size_t i = 0; i < power_curve_rpm_w.size(); ++i) {
    if (power_curve_rpm_w[i].second < 0) bad("power curve: power must be >= 0");
    if (i > 0 && !(power_curve_rpm_w[i].first > power_curve_rpm_w[i - 1].first))
      bad("power curve: rpm must increase");
  }
}

PropellerDrive::PropellerDrive(EngineModel engine, double omega, double pitch)
    : engine_(std::move(engine)), omega_(omega), pitch_(pitch) {
  engine_.validate("engine");
}

void PropellerDrive::advance(double dt, double aero_torque, double thrust, const PropellerControls& c) {
  if (c.failure == EngineFailure::Stopped) {
    omega_ = 0.0;
    engine_torque_ = 0.0;
    return;
  }
  const double w = std::max(omega_, 1e-3);
  if (c.failure == EngineFailure::Windmilling) {
    engine_torque_ = omega_ > 0 ? -engine_.drag_torque_n_m : 0.0;
  } else {
    if (c.mode == PropellerMode::Governed && c.thrust_target_n) {
      // the throttle holds the rpm (up to full), the pitch follows the thrust target
      const double under = (c.rpm_target * kRpm - omega_) / (c.rpm_target * kRpm);
      throttle_ = std::clamp(throttle_ + dt * throttle_gain_per_s * under, 0.0, 1.0);
      pitch_ += dt * thrust_gain_rad_s * (*c.thrust_target_n - thrust) /
                std::max(std::abs(*c.thrust_target_n), 1.0);
    } else {
      throttle_ = std::clamp(c.throttle, 0.0, 1.0);
      if (c.mode == PropellerMode::Governed) {
        const double over = (omega_ - c.rpm_target * kRpm) / (c.rpm_target * kRpm);
        pitch_ += dt * pitch_gain_rad_s * over;
      } else {
        pitch_ = c.pitch_rad;
      }
    }
    pitch_ = std::clamp(pitch_, c.pitch_min_rad, c.pitch_max_rad);
    engine_torque_ = std::min(engine_.max_torque_n_m, throttle_ * engine_.available_power_w(omega_) / w);
  }
  omega_ = std::max(0.0, omega_ + dt * (engine_torque_ + aero_torque) / engine_.inertia_kg_m2);
}

}  // namespace gyro::actuator
