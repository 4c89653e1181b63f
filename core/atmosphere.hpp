#pragma once
/// core/atmosphere.hpp — International Standard Atmosphere, troposphere and lower stratosphere
/// (ISO 2533:1975 / ICAO Doc 7488; valid 0–20 km geopotential). Viscosity by Sutherland's law.
namespace gyro::core {

struct AtmosphereState {
  double temperature_k;
  double pressure_pa;
  double density_kg_m3;
  double speed_of_sound_m_s;
  double dynamic_viscosity_pa_s;
  double kinematic_viscosity_m2_s;
};

/// `altitude_m` geopotential, -500 m … 20 000 m; throws ConfigError outside. `delta_isa_k` shifts
/// the temperature at constant pressure profile (hot/cold day).
AtmosphereState isa(double altitude_m, double delta_isa_k = 0.0);

}  // namespace gyro::core
