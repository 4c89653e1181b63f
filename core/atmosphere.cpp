#include "core/atmosphere.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/format.hpp"

namespace gyro::core {

namespace {
constexpr double kT0 = 288.15;      // K, sea level
constexpr double kP0 = 101325.0;    // Pa
constexpr double kLapse = -0.0065;  // K/m, troposphere
constexpr double kR = 287.05287;    // J/(kg K), dry air
constexpr double kGamma = 1.4;
constexpr double kHTropopause = 11000.0;
constexpr double kSutherlandC1 = 1.458e-6;  // kg/(m s K^0.5)
constexpr double kSutherlandS = 110.4;      // K
}  // namespace

AtmosphereState isa(double h, double delta_isa_k) {
  if (!(h >= -500.0 && h <= 20000.0))
    throw ConfigError(fmt("atmosphere: altitude {} m; allowed: -500 … 20000 m", h));
  double t_std, p;
  if (h <= kHTropopause) {
    t_std = kT0 + kLapse * h;
    p = kP0 * std::pow(t_std / kT0, -kStandardGravity / (kLapse * kR));
  } else {
    const double t11 = kT0 + kLapse * kHTropopause;
    const double p11 = kP0 * std::pow(t11 / kT0, -kStandardGravity / (kLapse * kR));
    t_std = t11;
    p = p11 * std::exp(-kStandardGravity * (h - kHTropopause) / (kR * t11));
  }
  const double t = t_std + delta_isa_k;
  const double rho = p / (kR * t);
  const double mu = kSutherlandC1 * std::pow(t, 1.5) / (t + kSutherlandS);
  return {t, p, rho, std::sqrt(kGamma * kR * t), mu, mu / rho};
}

}  // namespace gyro::core
