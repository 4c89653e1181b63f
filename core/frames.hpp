#pragma once
/// core/frames.hpp — axes and rotations (DESIGN.md §3), on Eigen.
/// World W: x along the runway, y left, z up. Body B: x forward, y left, z up.
/// Aerospace output axes A: x forward, y right, z down (A = B with y and z negated).
/// Euler angles follow the aerospace 3-2-1 sequence (yaw psi, pitch theta, roll phi) defined in A;
/// with the z-up axes used here a positive pitch still means nose up.
#include <Eigen/Geometry>

namespace gyro::core {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// Rotation about an axis by an angle (right hand), as a quaternion.
inline Quat axis_angle(const Vec3& axis, double angle_rad) {
  return Quat(Eigen::AngleAxisd(angle_rad, axis.normalized()));
}

/// Body-to-world attitude from aerospace Euler angles (roll phi right wing down, pitch theta nose up,
/// yaw psi nose right), expressed for the z-up body axes of this project.
/// In z-up axes: nose-up pitch is a negative rotation about +y (left), nose-right yaw a negative
/// rotation about +z (up), right-wing-down roll a positive rotation about +x (forward).
inline Quat attitude_from_euler(double roll_rad, double pitch_rad, double yaw_rad) {
  return axis_angle(Vec3::UnitZ(), -yaw_rad) * axis_angle(Vec3::UnitY(), -pitch_rad) *
         axis_angle(Vec3::UnitX(), roll_rad);
}

/// Vector in body axes (z up) to aerospace axes (y right, z down).
inline Vec3 body_to_aero(const Vec3& v) { return {v.x(), -v.y(), -v.z()}; }
inline Vec3 aero_to_body(const Vec3& v) { return {v.x(), -v.y(), -v.z()}; }

}  // namespace gyro::core
