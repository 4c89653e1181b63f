// tests/core/atmosphere_test.cpp ↔ core/atmosphere.hpp
// Reference values: ICAO Standard Atmosphere (Doc 7488), tabulated to 5 significant figures.
#include "core/atmosphere.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

using gyro::core::isa;

TEST(Isa, SeaLevel) {
  const auto a = isa(0.0);
  EXPECT_DOUBLE_EQ(a.temperature_k, 288.15);
  EXPECT_DOUBLE_EQ(a.pressure_pa, 101325.0);
  EXPECT_NEAR(a.density_kg_m3, 1.2250, 5e-5);              // table: 1.2250 kg/m³
  EXPECT_NEAR(a.speed_of_sound_m_s, 340.29, 0.01);         // table: 340.29 m/s
  EXPECT_NEAR(a.dynamic_viscosity_pa_s, 1.7894e-5, 1e-9);  // table: 1.7894e-5 Pa s
}

TEST(Isa, TropopauseAndStratosphere) {
  const auto t = isa(11000.0);
  EXPECT_NEAR(t.temperature_k, 216.65, 1e-9);
  EXPECT_NEAR(t.pressure_pa, 22632.0, 1.0);  // table: 22632 Pa
  EXPECT_NEAR(t.density_kg_m3, 0.36392, 5e-5);
  const auto s = isa(20000.0);
  EXPECT_NEAR(s.pressure_pa, 5474.9, 1.0);  // table: 5474.9 Pa
  EXPECT_NEAR(s.temperature_k, 216.65, 1e-9);
}

TEST(Isa, HotDayLowersDensityAtSamePressure) {
  const auto std_day = isa(1000.0), hot = isa(1000.0, 20.0);
  EXPECT_DOUBLE_EQ(hot.pressure_pa, std_day.pressure_pa);
  EXPECT_NEAR(hot.density_kg_m3 / std_day.density_kg_m3, std_day.temperature_k / hot.temperature_k, 1e-12);
}

TEST(Isa, RefusesAltitudeOutsideModel) {
  EXPECT_THROW(isa(-1000.0), gyro::core::ConfigError);
  EXPECT_THROW(isa(25000.0), gyro::core::ConfigError);
}
