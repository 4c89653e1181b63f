// Hub axes from the aircraft attitude and the shaft angles.
#include <gtest/gtest.h>

#include <cmath>

#include "actuator/lattice_rotor.hpp"
#include "core/constants.hpp"

using namespace gyro;
using actuator::Vec3;

namespace {
using gyro::core::kDeg;
}

// Level aircraft, shaft pitched 10° back: the thrust axis leans aft by 10°; a 5° nose-up attitude adds
// to it (15°); a bank to the right tips the thrust axis towards −y (y is left).
TEST(HubPose, ShaftPitchAndBankTiltTheThrustAxis) {
  const Vec3 z = actuator::rotor_hub_to_world(core::Quat::Identity(), 10 * kDeg, 0) * Vec3::UnitZ();
  EXPECT_NEAR(z.x(), -std::sin(10 * kDeg), 1e-12);
  EXPECT_NEAR(z.z(), std::cos(10 * kDeg), 1e-12);
  const auto nose_up = core::attitude_from_euler(0, 5 * kDeg, 0);
  const Vec3 z2 = actuator::rotor_hub_to_world(nose_up, 10 * kDeg, 0) * Vec3::UnitZ();
  EXPECT_NEAR(std::atan2(-z2.x(), z2.z()), 15 * kDeg, 1e-12);
  const Vec3 z3 = actuator::rotor_hub_to_world(core::Quat::Identity(), 0, 4 * kDeg) * Vec3::UnitZ();
  EXPECT_NEAR(z3.y(), -std::sin(4 * kDeg), 1e-12);
  // the hub's x axis (ψ = 180°, over the nose) stays in the symmetry plane under shaft pitch
  const Vec3 x = actuator::rotor_hub_to_world(core::Quat::Identity(), 10 * kDeg, 0) * Vec3::UnitX();
  EXPECT_NEAR(x.y(), 0.0, 1e-12);
  EXPECT_GT(x.x(), 0.9);
}

// A tractor propeller thrusts along the body's x axis; thrust line up 3° tilts it up.
TEST(HubPose, PropellerThrustAlongBodyX) {
  const Vec3 t = actuator::propeller_hub_to_world(core::Quat::Identity()) * Vec3::UnitZ();
  EXPECT_NEAR((t - Vec3::UnitX()).norm(), 0.0, 1e-12);
  const Vec3 up = actuator::propeller_hub_to_world(core::Quat::Identity(), 3 * kDeg) * Vec3::UnitZ();
  EXPECT_NEAR(up.z(), std::sin(3 * kDeg), 1e-12);
  const Vec3 left = actuator::propeller_hub_to_world(core::Quat::Identity(), 0, 2 * kDeg) * Vec3::UnitZ();
  EXPECT_NEAR(left.y(), std::sin(2 * kDeg), 1e-12);
}
