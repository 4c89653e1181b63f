#include "actuator/flapping.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace gyro::actuator {

TeeterSolution solve_teeter(const BladeElementDisc& disc, const std::vector<Vec3>& air_velocity, double omega,
                            const DiscControls& controls, double precone_rad, const FlapState& guess,
                            const AirProperties& air, const HubRotation& hub) {
  TeeterSolution s;
  s.flap = guess;
  s.flap.coning_rad = precone_rad;
  // first harmonics of the Coriolis flap moment, (1/π)∮ M cos ψ and (1/π)∮ M sin ψ
  const double coriolis = 2.0 * hub.blade_flap_inertia_kg_m2 * omega;
  const Eigen::Vector2d coriolis_harmonics(coriolis * disc.geometry().sense * hub.rate_rad_s.x(),
                                           coriolis * hub.rate_rad_s.y());
  auto residual = [&](const FlapState& f, DiscLoads* keep) {
    DiscLoads l = disc.loads(air_velocity, omega, controls, f, air, hub.rate_rad_s);
    Eigen::Vector2d r = Eigen::Vector2d(l.flap_moment_cos_n_m, l.flap_moment_sin_n_m) + coriolis_harmonics;
    if (keep) *keep = std::move(l);
    return r;
  };
  const double h = 1e-5;  // rad: finite-difference step of the Jacobian
  Eigen::Vector2d r = residual(s.flap, &s.loads);
  for (s.iterations = 0; s.iterations < 20; ++s.iterations) {
    FlapState fa = s.flap, fb = s.flap;
    fa.a1_rad += h;
    fb.b1_rad += h;
    Eigen::Matrix2d jac;
    jac.col(0) = (residual(fa, nullptr) - r) / h;
    jac.col(1) = (residual(fb, nullptr) - r) / h;
    const Eigen::Vector2d step = -jac.fullPivLu().solve(r);
    s.flap.a1_rad += step(0);
    s.flap.b1_rad += step(1);
    r = residual(s.flap, &s.loads);
    if (step.norm() < 1e-8) {
      ++s.iterations;
      break;
    }
  }
  s.residual_n_m = r.norm();
  return s;
}

FlapState hover_rate_flapping(const HubRotation& hub, double omega, double lock, int sense) {
  const double p = hub.rate_rad_s.x() / omega, q = hub.rate_rad_s.y() / omega;
  FlapState f;
  f.a1_rad = sense * p + 16.0 * q / lock;
  f.b1_rad = q - 16.0 * sense * p / lock;
  return f;
}

FlapState closed_form_flapping(double mu, double lambda, double theta0, double twist, double coning) {
  FlapState f;
  f.coning_rad = coning;
  f.a1_rad = 2.0 * mu * (4.0 / 3.0 * theta0 + twist - lambda) / (1.0 - 0.5 * mu * mu);
  f.b1_rad = 4.0 / 3.0 * mu * coning / (1.0 + 0.5 * mu * mu);
  return f;
}

}  // namespace gyro::actuator
