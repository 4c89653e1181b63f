// Landing gear: static load shares, coasting deceleration, contact events, bad input.
#include "dynamics/landing_gear.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/constants.hpp"
#include "core/error.hpp"

using namespace gyro::dynamics;

namespace {
using gyro::core::kStandardGravity;

/// Nose wheel 1.6 m ahead of the c.g., two rear points (the V-tail feet) 0.9 m behind and ±0.9 m
/// to the sides, all 0.8 m below the c.g.
std::vector<GearPoint> tricycle(double mu) {
  GearPoint nose{"nose", Vec3(1.6, 0, -0.8), 40000, 2500, mu, 0.0, 0.6};
  GearPoint left{"rear_left", Vec3(-0.9, 0.9, -0.8), 60000, 3500, mu, 0.3, 0.6};
  GearPoint right{"rear_right", Vec3(-0.9, -0.9, -0.8), 60000, 3500, mu, 0.3, 0.6};
  return {nose, left, right};
}

MassProperties aircraft() {
  MassProperties m;
  m.mass_kg = 450;
  m.inertia_kg_m2 = Vec3(250, 900, 650).asDiagonal();
  return m;
}

LoadsFunction on_runway(const std::vector<GearPoint>& gear, double mass, Vec3 extra = Vec3::Zero()) {
  return [&gear, mass, extra](double, const BodyState& s) {
    const GearLoads g = gear_loads(gear, s, 0.0);
    Loads l;
    l.force_world_n = g.force_world_n + Vec3(0, 0, -mass * kStandardGravity) + extra;
    l.moment_body_n_m = g.moment_body_n_m;
    return l;
  };
}
}  // namespace

// At rest, pitch free: moment balance about the c.g. puts W·0.9/2.5 = 36 % on the nose wheel and
// 32 % on each rear point (hand calculation, lever arms 1.6 and 0.9 m). Tolerance 1 %: the settled
// attitude tilts by the springs' different compressions, which moves the arms by a few millimetres.
TEST(LandingGear, StaticLoadSharesMatchHandCalculation) {
  const auto gear = tricycle(0.05);
  const RigidBody body(aircraft(), Freedom::SixDof);
  BodyState s;
  s.position_m = Vec3(0, 0, 0.85);  // dropped from 5 cm
  const auto loads = on_runway(gear, 450);
  double t = 0;
  for (int n = 0; n < 8000; ++n, t += 1e-3) s = body.step(s, t, 1e-3, loads);
  const GearLoads g = gear_loads(gear, s, 0.0);
  const double w = 450 * kStandardGravity;
  std::printf("[gear] static shares: nose %.4f, rear %.4f / %.4f of W (hand: 0.36, 0.32)\n",
              g.points[0].normal_force_n / w, g.points[1].normal_force_n / w, g.points[2].normal_force_n / w);
  EXPECT_NEAR(g.normal_force_n / w, 1.0, 1e-3);
  EXPECT_NEAR(g.points[0].normal_force_n / w, 0.36, 0.01 * 0.36);
  EXPECT_NEAR(g.points[1].normal_force_n / w, 0.32, 0.01 * 0.32);
  EXPECT_NEAR(g.points[2].normal_force_n / w, 0.32, 0.01 * 0.32);
  EXPECT_LT(s.velocity_m_s.norm(), 1e-3);
}

// Coasting on the runway, attitude held (3-DOF): rolling resistance μN with N = W decelerates at μ g.
// Measured between 15 and 5 m/s (the regularised friction is μN to 1e-40 there); tolerance 1 %.
TEST(LandingGear, CoastingDeceleratesAtMuG) {
  const double mu = 0.05;
  const auto gear = tricycle(mu);
  const RigidBody body(aircraft(), Freedom::ThreeDof);
  BodyState s;
  s.position_m =
      Vec3(0, 0, 0.8 - 450 * kStandardGravity / (40000 + 2 * 60000));  // level, springs at their static load
  s.velocity_m_s = Vec3(20, 0, 0);
  const auto loads = on_runway(gear, 450);
  double t = 0, t15 = -1, t5 = -1;
  while (s.velocity_m_s.x() > 4.0 && t < 60) {
    s = body.step(s, t, 1e-3, loads);
    t += 1e-3;
    if (t15 < 0 && s.velocity_m_s.x() <= 15.0) t15 = t;
    if (t5 < 0 && s.velocity_m_s.x() <= 5.0) t5 = t;
  }
  ASSERT_GT(t5, t15);
  std::printf("[gear] coasting deceleration %.5f m/s² against mu g = %.5f\n", 10.0 / (t5 - t15),
              mu * kStandardGravity);
  EXPECT_NEAR(10.0 / (t5 - t15) / (mu * kStandardGravity), 1.0, 0.01);
  EXPECT_NEAR(gear_loads(gear, s, 0.0).rolling_resistance_n / (mu * 450 * kStandardGravity), 1.0, 0.01);
}

// Off the ground the gear gives nothing; touchdown and liftoff are reported with time, distance and
// vertical speed (touchdown from 0.5 m: √(2 g h) = 3.13 m/s at t = √(2h/g), within one step).
TEST(LandingGear, TouchdownAndLiftoffEvents) {
  const auto gear = tricycle(0.05);
  const RigidBody body(aircraft(), Freedom::ThreeDof);
  BodyState s;
  s.position_m = Vec3(0, 0, 1.3);  // wheels 0.5 m up
  s.velocity_m_s = Vec3(8, 0, 0);
  EXPECT_FALSE(gear_loads(gear, s, 0.0).any_contact());
  EXPECT_EQ(gear_loads(gear, s, 0.0).rolling_resistance_n, 0.0);
  GearEventTracker tracker;
  Vec3 lift = Vec3::Zero();
  const LoadsFunction loads = [&](double tt, const BodyState& b) {
    return on_runway(gear, 450, lift)(tt, b);
  };
  double t = 0;
  for (int n = 0; n < 4000; ++n, t += 1e-3) {
    s = body.step(s, t, 1e-3, loads);
    if (n == 2500) lift = Vec3(0, 0, 1.3 * 450 * kStandardGravity);  // more lift than weight: it leaves again
    tracker.update(t + 1e-3, s, gear_loads(gear, s, 0.0));
  }
  ASSERT_GE(tracker.events().size(), 2u);
  const GearEvent& td = tracker.events().front();
  EXPECT_EQ(td.kind, GearEvent::Touchdown);
  EXPECT_NEAR(td.vertical_speed_m_s, -std::sqrt(2 * kStandardGravity * 0.5), kStandardGravity * 1e-3 + 1e-6);
  EXPECT_NEAR(td.time_s, std::sqrt(2 * 0.5 / kStandardGravity), 1e-3 + 1e-9);
  EXPECT_NEAR(td.distance_m, 8.0 * td.time_s, 1e-9);  // no horizontal force in the air
  const GearEvent& lo = tracker.events().back();
  EXPECT_EQ(lo.kind, GearEvent::Liftoff);
  EXPECT_GT(lo.time_s, 2.5);
  EXPECT_GT(lo.vertical_speed_m_s, 0.0);
}

TEST(LandingGear, CgOutsideFootprintIsRefused) {
  auto gear = tricycle(0.05);
  EXPECT_NO_THROW(validate_gear(gear, "aircraft.gear"));
  for (auto& g : gear) g.position_body_m.x() += 2.0;  // every wheel ahead of the c.g.
  try {
    validate_gear(gear, "aircraft.gear");
    FAIL() << "accepted a c.g. behind every wheel";
  } catch (const gyro::core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the gear footprint"), std::string::npos);
  }
  gear = tricycle(0.05);
  gear[0].stiffness_n_m = 0;
  EXPECT_THROW(validate_gear(gear, "aircraft.gear"), gyro::core::ConfigError);
  EXPECT_THROW(validate_gear({gear[1], gear[2]}, "aircraft.gear"), gyro::core::ConfigError);
}
