// tests/core/units_test.cpp ↔ core/units.hpp
#include "core/units.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

using gyro::core::ConfigError;
using gyro::core::LatticeUnits;

TEST(LatticeUnits, ConversionsRoundTrip) {
  const LatticeUnits u{0.42, 1.0e-3, 1.225};
  EXPECT_DOUBLE_EQ(u.to_lattice_velocity(42.0), 42.0 * 1e-3 / 0.42);
  EXPECT_NEAR(u.to_si_velocity(u.to_lattice_velocity(33.3)), 33.3, 1e-12);
  EXPECT_NEAR(u.to_lattice_force(u.to_si_force(0.125)), 0.125, 1e-15);
  // ν_lat = ν dt/dx²; τ = 3ν_lat + ½ (BGK relation, c_s² = 1/3)
  EXPECT_NEAR(u.tau_for_viscosity(1.5e-5), 3.0 * 1.5e-5 * 1e-3 / (0.42 * 0.42) + 0.5, 1e-15);
  // one lattice density unit of pressure: c_s² ρ0 dx²/dt²
  EXPECT_NEAR(u.to_si_pressure(1.0), 1.225 * 0.42 * 0.42 / 1e-6 / 3.0, 1e-6);
}

TEST(LatticeUnits, FromSpeedHitsTheLatticeSpeed) {
  const auto u = LatticeUnits::from_speed(0.5, 25.0, 0.08, 1.2);
  EXPECT_NEAR(u.to_lattice_velocity(25.0), 0.08, 1e-15);
}

TEST(LatticeUnits, RefusesSpeedAboveLimitAndSaysWhich) {
  // 30 m/s with dx = 0.4 m, dt = 2 ms: u_lat = 0.15 > 0.1
  try {
    LatticeUnits::make(0.4, 2e-3, 1.225, 30.0, "far-field speed", 0.1);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("far-field speed"), std::string::npos) << m;
    EXPECT_NE(m.find("0.15"), std::string::npos) << m;
    EXPECT_NE(m.find("dx = 0.4"), std::string::npos) << m;
    EXPECT_NE(m.find("dt = 0.002"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(LatticeUnits::make(0.4, 1e-3, 1.225, 30.0, "far-field speed", 0.1));  // u_lat = 0.075
  EXPECT_THROW(LatticeUnits::make(-0.4, 1e-3, 1.225, 1.0, "v"), ConfigError);
  EXPECT_THROW(LatticeUnits::make(0.4, 0.0, 1.225, 1.0, "v"), ConfigError);
}
