// Engine and propeller speed: the governors and the failure modes, with the blade-element propeller
// in axial flow as the plant (uniform inflow from momentum theory, no lattice). Each test checks an
// equilibrium fact: the governed speed, the power balance, the thrust target, the torque balance.
#include "actuator/propeller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "actuator/blade_element.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"

using namespace gyro::actuator;

namespace {
using gyro::core::kRpm;

struct Plant {
  BladeElementDisc disc;
  double speed_m_s;
  double induced_m_s = 0.0;
  AirProperties air{1.225, 1.789e-5, 340.3};
  DiscLoads loads(double omega, double pitch) {
    const std::vector<Vec3> v(std::size_t(disc.point_count()), Vec3(0, 0, -(speed_m_s + induced_m_s)));
    DiscLoads l = disc.loads(v, omega, {pitch, 0, 0}, {}, air);
    // momentum theory in axial flight for the next step's inflow
    const double area = std::numbers::pi * 0.86 * 0.86;
    const double t = std::max(l.thrust_n, 0.0);
    induced_m_s =
        -0.5 * speed_m_s + std::sqrt(0.25 * speed_m_s * speed_m_s + t / (2 * air.density_kg_m3 * area));
    return l;
  }
};

Plant propeller(double speed) {
  AnalyticPolarParams p;
  p.lift_slope_per_rad = 6.0;
  p.cl_max = 1.3;
  p.delta0 = 0.009, p.delta1 = 0.0, p.delta2 = 0.3;
  RotorGeometry g;
  g.radius_m = 0.86;
  g.root_cutout_m = 0.15;
  g.blades = 3;
  g.stations = {{0.15, 0.11, 0.45}, {0.86, 0.07, 0.0}};  // washout: pitch is the tip angle
  g.airfoil = std::make_shared<AnalyticPolar>(p);
  return Plant{BladeElementDisc(g, {12, 24}), speed};
}

EngineModel engine() {
  EngineModel e;
  e.max_power_w = 60000;
  e.max_torque_n_m = 350;
  e.inertia_kg_m2 = 0.6;
  e.drag_torque_n_m = 12;
  return e;
}

/// Run the coupled plant for `seconds` at dt = 1 ms; returns the last loads.
DiscLoads run(Plant& plant, PropellerDrive& drive, const PropellerControls& c, double seconds) {
  DiscLoads l;
  for (int n = 0; n < int(seconds / 1e-3); ++n) {
    l = plant.loads(drive.omega_rad_s(), drive.pitch_rad());
    drive.advance(1e-3, l.aero_torque_n_m, l.thrust_n, c);
  }
  return l;
}
}  // namespace

// Constant-speed propeller: the rpm settles on the target and the propeller absorbs the engine's
// full-throttle power (energy balance at equilibrium: Ω · (−Q_aero) = P).
TEST(PropellerDrive, GovernedHoldsRpmAndAbsorbsEnginePower) {
  Plant plant = propeller(30.0);
  PropellerDrive drive(engine(), 1800 * kRpm, 0.2);
  PropellerControls c;
  c.rpm_target = 2400;
  const DiscLoads l = run(plant, drive, c, 6.0);
  EXPECT_NEAR(drive.omega_rad_s() / (2400 * kRpm), 1.0, 0.005);
  EXPECT_NEAR(-l.aero_torque_n_m * drive.omega_rad_s() / 60000.0, 1.0, 0.01);
  EXPECT_GT(l.thrust_n, 0.0);
}

// Thrust target: the pitch follows the thrust, the throttle holds the rpm below full power.
TEST(PropellerDrive, ThrustTargetFollowedAtGovernedRpm) {
  Plant plant = propeller(30.0);
  PropellerDrive drive(engine(), 2400 * kRpm, 0.2);
  PropellerControls c;
  c.rpm_target = 2400;
  c.thrust_target_n = 900.0;
  const DiscLoads l = run(plant, drive, c, 8.0);
  EXPECT_NEAR(l.thrust_n / 900.0, 1.0, 0.01);
  EXPECT_NEAR(drive.omega_rad_s() / (2400 * kRpm), 1.0, 0.01);
  EXPECT_LT(drive.throttle(), 1.0);  // the target needs less than full power
  EXPECT_NEAR(-l.aero_torque_n_m * drive.omega_rad_s(), drive.throttle() * 60000.0, 0.02 * 60000.0);
}

// Fixed pitch: the rpm settles where the engine torque balances the propeller's.
TEST(PropellerDrive, FixedPitchSettlesOnTorqueBalance) {
  Plant plant = propeller(30.0);
  PropellerDrive drive(engine(), 1500 * kRpm, 0.25);
  PropellerControls c;
  c.mode = PropellerMode::FixedPitch;
  c.pitch_rad = 0.25;
  const DiscLoads l = run(plant, drive, c, 6.0);
  EXPECT_NEAR(drive.pitch_rad(), 0.25, 1e-12);
  EXPECT_NEAR((drive.engine_torque_n_m() + l.aero_torque_n_m) / drive.engine_torque_n_m(), 0.0, 0.005);
}

// Engine failure: windmilling, the air turns the propeller against the engine's drag; stopped, it stays.
TEST(PropellerDrive, EngineFailureWindmillsOrStops) {
  Plant plant = propeller(35.0);
  PropellerDrive drive(engine(), 2400 * kRpm, 0.1);
  PropellerControls c;
  c.mode = PropellerMode::FixedPitch;
  c.pitch_rad = 0.1;  // fine pitch: the stream drives the blades
  c.failure = EngineFailure::Windmilling;
  const DiscLoads l = run(plant, drive, c, 6.0);
  EXPECT_GT(drive.omega_rad_s(), 100 * kRpm);
  EXPECT_NEAR(l.aero_torque_n_m / 12.0, 1.0, 0.01);  // driving torque = engine drag
  EXPECT_LT(l.thrust_n, 0.0);                        // a windmill drags
  c.failure = EngineFailure::Stopped;
  run(plant, drive, c, 0.01);
  EXPECT_EQ(drive.omega_rad_s(), 0.0);
}

TEST(EngineModel, PowerCurveAndBadInput) {
  EngineModel e = engine();
  e.power_curve_rpm_w = {{1000, 20000}, {2000, 50000}, {2500, 60000}};
  EXPECT_NEAR(e.available_power_w(1500 * kRpm), 35000, 1e-9);
  EXPECT_NEAR(e.available_power_w(500 * kRpm), 20000, 1e-9);
  EXPECT_NEAR(e.available_power_w(3000 * kRpm), 60000, 1e-9);
  e.power_curve_rpm_w = {{2000, 1}, {1000, 2}};
  EXPECT_THROW(e.validate("engine"), gyro::core::ConfigError);
}
