#pragma once
/// core/units.hpp — lattice scaling: the one place SI and lattice units meet (DESIGN.md §3).
///
/// A set-up is (dx, dt, rho0). In lattice units dx = dt = 1 and rho = 1, so
///   u_lat = u dt/dx,  nu_lat = nu dt/dx^2,  F_lat(per cell) = F dt^2/(rho0 dx^4),  p = rho c_s^2.
/// The speed limit guards the low-Mach assumption of the LBM (c_s = 1/sqrt(3) in lattice units;
/// u_lat = 0.1 is Ma = 0.17).
#include <string>

namespace gyro::core {

inline constexpr double kLatticeCs2 = 1.0 / 3.0;  // lattice speed of sound squared

struct LatticeUnits {
  double dx_m = 1.0;
  double dt_s = 1.0;
  double rho0_kg_m3 = 1.0;

  double to_lattice_velocity(double u_m_s) const { return u_m_s * dt_s / dx_m; }
  double to_si_velocity(double u_lat) const { return u_lat * dx_m / dt_s; }
  double to_lattice_viscosity(double nu_m2_s) const { return nu_m2_s * dt_s / (dx_m * dx_m); }
  double to_si_time(double steps) const { return steps * dt_s; }
  /// A force (N) in lattice units: rho0 dx^4 / dt^2 per unit.
  double to_si_force(double f_lat) const {
    return f_lat * rho0_kg_m3 * dx_m * dx_m * dx_m * dx_m / (dt_s * dt_s);
  }
  double to_lattice_force(double f_n) const { return f_n / to_si_force(1.0); }
  /// Force per unit volume (N/m^3) in lattice units, as Guo forcing takes it.
  double to_lattice_force_density(double f_n_m3) const { return f_n_m3 * dt_s * dt_s / (rho0_kg_m3 * dx_m); }
  /// Pressure difference (Pa) from a lattice density difference: dp = c_s^2 drho.
  double to_si_pressure(double drho_lat) const {
    return kLatticeCs2 * drho_lat * rho0_kg_m3 * dx_m * dx_m / (dt_s * dt_s);
  }
  /// BGK relaxation time for a kinematic viscosity: tau = 3 nu_lat + 1/2.
  double tau_for_viscosity(double nu_m2_s) const { return 3.0 * to_lattice_viscosity(nu_m2_s) + 0.5; }

  /// Checked construction: throws ConfigError naming the speed, dx and dt when
  /// max_speed_m_s * dt/dx exceeds u_lattice_limit. `what` names the speed ("far-field speed").
  static LatticeUnits make(double dx_m, double dt_s, double rho0_kg_m3, double max_speed_m_s,
                           const std::string& what, double u_lattice_limit = 0.1);
  /// Choose dt so that max_speed_m_s maps to u_lattice (e.g. 0.1).
  static LatticeUnits from_speed(double dx_m, double max_speed_m_s, double u_lattice, double rho0_kg_m3);
};

}  // namespace gyro::core
