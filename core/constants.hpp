#pragma once
/// core/constants.hpp — the unit conversions and physical constants more than one module uses, so
/// that each file does not define its own copy (and a unity build sees one definition).
#include <numbers>

namespace gyro::core {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDeg = kPi / 180.0;          // radians per degree
inline constexpr double kRpm = 2.0 * kPi / 60.0;     // rad/s per revolution per minute
inline constexpr double kStandardGravity = 9.80665;  // m/s², ISO 80000-3 (also ISA's g0)

}  // namespace gyro::core
