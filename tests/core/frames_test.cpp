// tests/core/frames_test.cpp ↔ core/frames.hpp: sign conventions of DESIGN.md §3.
#include "core/frames.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace gyro::core;

TEST(Frames, NoseUpPitchTiltsBodyXTowardsWorldUp) {
  const Vec3 x = attitude_from_euler(0, 0.3, 0) * Vec3::UnitX();
  EXPECT_NEAR(x.z(), std::sin(0.3), 1e-12);
  EXPECT_NEAR(x.x(), std::cos(0.3), 1e-12);
}

TEST(Frames, RightWingDownRollRaisesTheLeftWing) {
  const Vec3 left = attitude_from_euler(0.2, 0, 0) * Vec3::UnitY();  // body y points left
  EXPECT_NEAR(left.z(), std::sin(0.2), 1e-12);
}

TEST(Frames, NoseRightYawTurnsTowardsWorldRight) {
  const Vec3 x = attitude_from_euler(0, 0, 0.4) * Vec3::UnitX();
  EXPECT_NEAR(x.y(), -std::sin(0.4), 1e-12);  // world y is left
}

TEST(Frames, AerospaceAxesFlipYAndZ) {
  const Vec3 v = body_to_aero(Vec3(1, 2, 3));
  EXPECT_EQ(v, Vec3(1, -2, -3));
  EXPECT_EQ(aero_to_body(v), Vec3(1, 2, 3));
}
