#include "core/units.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/format.hpp"

namespace gyro::core {

LatticeUnits LatticeUnits::make(double dx_m, double dt_s, double rho0_kg_m3, double max_speed_m_s,
                                const std::string& what, double u_lattice_limit) {
  if (!(dx_m > 0.0) || !std::isfinite(dx_m))
    throw ConfigError(fmt("lattice scaling: dx = {} m; allowed: dx > 0", dx_m));
  if (!(dt_s > 0.0) || !std::isfinite(dt_s))
    throw ConfigError(fmt("lattice scaling: dt = {} s; allowed: dt > 0", dt_s));
  if (!(rho0_kg_m3 > 0.0))
    throw ConfigError(fmt("lattice scaling: rho0 = {} kg/m^3; allowed: > 0", rho0_kg_m3));
  if (!(u_lattice_limit > 0.0) || u_lattice_limit > 0.3)
    throw ConfigError(fmt("lattice scaling: lattice speed limit {}; allowed: (0, 0.3]", u_lattice_limit));
  const double u_lat = std::abs(max_speed_m_s) * dt_s / dx_m;
  if (u_lat > u_lattice_limit)
    throw ConfigError(fmt(
        "lattice scaling: {} {} m/s with dx = {} m and dt = {} s gives lattice speed {:.4f}, above the "
        "limit {} (allowed: dt <= {:.4g} s at this dx, or a larger dx, or raise u_lattice_limit up to 0.3)",
        what, max_speed_m_s, dx_m, dt_s, u_lat, u_lattice_limit,
        u_lattice_limit * dx_m / std::abs(max_speed_m_s)));
  return LatticeUnits{dx_m, dt_s, rho0_kg_m3};
}

LatticeUnits LatticeUnits::from_speed(double dx_m, double max_speed_m_s, double u_lattice,
                                      double rho0_kg_m3) {
  if (!(max_speed_m_s > 0.0))
    throw ConfigError(fmt("lattice scaling: reference speed {} m/s; allowed: > 0", max_speed_m_s));
  if (!(u_lattice > 0.0))
    throw ConfigError(fmt("lattice scaling: lattice speed {}; allowed: > 0", u_lattice));
  return LatticeUnits{dx_m, u_lattice * dx_m / max_speed_m_s, rho0_kg_m3};
}

}  // namespace gyro::core
