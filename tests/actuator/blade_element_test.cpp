// Blade-element disc against closed-form rotor theory with a prescribed uniform inflow (no lattice):
// hover thrust and torque (Johnson, Helicopter Theory 1980, §2.6.2; Leishman, Principles of
// Helicopter Aerodynamics 2006, §3.3) and teetering-rotor flapping in forward flight (Bramwell,
// Helicopter Dynamics 2001, §4.2; Johnson §5.6).
#include "actuator/blade_element.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "actuator/flapping.hpp"

using namespace gyro::actuator;

namespace {
constexpr double kLiftSlope = 5.73;

/// Linear lift without stall in the range met here; constant profile drag δ0.
std::shared_ptr<const Polar> linear_polar(double delta0) {
  AnalyticPolarParams p;
  p.lift_slope_per_rad = kLiftSlope;
  p.cl_max = 10.0;  // stall angle 100°: lift stays linear wherever the flow meets the leading edge
  p.delta0 = delta0;
  p.delta1 = p.delta2 = 0.0;
  return std::make_shared<AnalyticPolar>(p);
}

RotorGeometry rotor(double delta0, double twist_rad = 0.0) {
  RotorGeometry g;
  g.radius_m = 4.2;
  g.blades = 2;
  g.stations = {{0.0, 0.2, 0.0}, {4.2, 0.2, twist_rad}};
  g.airfoil = linear_polar(delta0);
  return g;
}

std::vector<Vec3> uniform(const BladeElementDisc& d, const Vec3& v) {
  return std::vector<Vec3>(std::size_t(d.point_count()), v);
}
}  // namespace

// Hover, uniform inflow λ down through the disc, untwisted blade, no root cut-out or tip loss:
//   C_T = σa/2 (θ0/3 − λ/2),   C_Q = λ C_T + σ δ0 / 8.
// The closed forms take small inflow angles (φ ≈ u_P/u_T, cos φ ≈ 1, U ≈ u_T) and drop drag from
// thrust; the blade-element sum keeps the exact angles, which differ at O(φ²) — a few tenths of a
// percent for these λ. Hence the 1 % (C_T) and 2 % (C_Q) bounds are tight enough to fail on
// a wrong weight, sign or velocity, and loose enough for the small-angle terms.
TEST(BladeElementHover, ThrustAndTorqueMatchClosedForm) {
  const double omega = 40.0, rho = 1.225, delta0 = 0.01;
  const BladeElementDisc disc(rotor(delta0), {40, 36});
  const double sigma = disc.geometry().solidity();
  EXPECT_NEAR(sigma, 2 * 0.2 / (std::numbers::pi * 4.2), 1e-12);
  const double tip = omega * 4.2;
  for (double theta0 : {0.08, 0.12, 0.16}) {
    for (double lambda : {0.01, 0.02, 0.035}) {  // θ0/3 − λ/2 ≥ 0.009: no cancellation
      const auto v = uniform(disc, Vec3(0, 0, -lambda * tip));
      const DiscLoads l = disc.loads(v, omega, {theta0, 0, 0}, {}, AirProperties{rho, 1.8e-5, 340.0});
      const double ct = thrust_coefficient(l.thrust_n, rho, 4.2, omega);
      const double cq = torque_coefficient(-l.aero_torque_n_m, rho, 4.2, omega);
      const double ct_ref = sigma * kLiftSlope / 2 * (theta0 / 3 - lambda / 2);
      const double cq_ref = lambda * ct_ref + sigma * delta0 / 8;
      EXPECT_NEAR(ct / ct_ref, 1.0, 0.01) << "theta0 " << theta0 << " lambda " << lambda;
      EXPECT_NEAR(cq / cq_ref, 1.0, 0.02) << "theta0 " << theta0 << " lambda " << lambda;
      std::printf("[hover] theta0 %.2f lambda %.3f: C_T %.3e (closed %+.2f %%)  C_Q %.3e (closed %+.2f %%)\n",
                  theta0, lambda, ct, 100 * (ct / ct_ref - 1), cq, 100 * (cq / cq_ref - 1));
      // Axisymmetric: no in-plane force, no hub moment, no first-harmonic flap moment.
      EXPECT_LT(std::hypot(l.force_n.x(), l.force_n.y()), 1e-9 * l.thrust_n);
      EXPECT_LT(std::abs(l.flap_moment_cos_n_m) + std::abs(l.flap_moment_sin_n_m), 1e-9 * l.thrust_n);
      // What the air receives is what the rotor feels, reversed (Newton's third law, point by point).
      Vec3 on_air = Vec3::Zero();
      for (const auto& f : l.point_force_n) on_air += f;
      EXPECT_LT((on_air + l.force_n).norm(), 1e-9 * l.thrust_n);
      EXPECT_NEAR(l.power_w, -l.aero_torque_n_m * omega, 1e-9 * std::abs(l.power_w));
      // Where the power goes, against the same closed form: the induced part λ C_T (the rotor's
      // force on air moving at the uniform inflow: exact) and the profile part σ δ0 / 8 (U ≈ u_T;
      // 2 % as for C_Q); no flapping, no flap work.
      const double p_scale = rho * std::numbers::pi * 4.2 * 4.2 * tip * tip * tip;
      EXPECT_NEAR(l.air_power_w, lambda * tip * l.thrust_n, 1e-9 * l.thrust_n * tip);
      EXPECT_NEAR(l.profile_power_w / p_scale / (sigma * delta0 / 8), 1.0, 0.02);
      EXPECT_EQ(l.flap_power_w, 0.0);
    }
  }
}

// The power split is exact in any flow: −Q Ω = (force on the air)·(air velocity) + drag·(relative
// speed) + (normal force)·(flapping velocity), because lift is normal to the relative velocity. A
// teetering disc in forward flight with a non-uniform inflow, twist, tip loss and all three flap
// angles set: the three parts add up to the shaft power to rounding (1e-9), and each is of a size
// that makes the check matter (none negligible against the sum).
TEST(BladeElementPower, SplitAddsUpToTheShaftPower) {
  RotorGeometry g = rotor(0.012, -0.1);
  g.tip_loss = true;
  const BladeElementDisc disc(g, {24, 36});
  std::vector<Vec3> v(std::size_t(disc.point_count()));
  for (int j = 0; j < 36; ++j)
    for (int i = 0; i < 24; ++i)
      v[std::size_t(disc.index(i, j))] =
          Vec3(-25.0, 0.5 * std::sin(0.3 * j), -2.0 - 0.1 * i + std::cos(0.2 * j));
  FlapState flap;
  flap.coning_rad = 0.02, flap.a1_rad = 0.04, flap.b1_rad = -0.03;
  const double omega = 40.0;
  const DiscLoads l = disc.loads(v, omega, {0.05, 0.01, -0.02}, flap, AirProperties{});
  const double sum = l.air_power_w + l.profile_power_w + l.flap_power_w;
  EXPECT_NEAR(sum, l.power_w,
              1e-9 * (std::abs(l.air_power_w) + l.profile_power_w + std::abs(l.flap_power_w)));
  EXPECT_GT(l.profile_power_w, 0.0);  // drag always dissipates
  EXPECT_GT(std::abs(l.air_power_w), 0.05 * l.profile_power_w);
  EXPECT_GT(std::abs(l.flap_power_w), 1e-6 * l.profile_power_w);
}

// Teetering rotor in forward flight, uniform inflow, linear lift, no drag: the teeter angles found
// from the blade-element hinge moment match the closed-form first-harmonic solution
//   a1 = 2μ(4/3 θ0 + θ_tw − λ)/(1 − μ²/2),  b1 = (4/3) μ β_p /(1 + μ²/2)
// within 5 % (the bound). The closed form is linear in the small angles and integrates the
// linear lift law through the reverse-flow circle; the blade-element sum does neither, which is worth
// a few percent at μ = 0.3, less at lower μ.
TEST(TeeteringFlapping, MatchesClosedFormFirstHarmonic) {
  const double omega = 40.0, rho = 1.225, precone = 0.03;
  const double tip = omega * 4.2;
  for (double twist : {0.0, -0.1}) {
    const BladeElementDisc disc(rotor(0.0, twist), {24, 72});
    for (double mu : {0.1, 0.2, 0.3}) {
      for (double lambda : {-0.02, 0.03}) {  // autogyro upflow, helicopter-like downflow
        const double theta0 = 0.05;
        const auto v = uniform(disc, Vec3(-mu * tip, 0, -lambda * tip));
        const TeeterSolution s =
            solve_teeter(disc, v, omega, {theta0, 0, 0}, precone, {}, AirProperties{rho, 1.8e-5, 340.0});
        const FlapState ref = closed_form_flapping(mu, lambda, theta0, twist, precone);
        const std::string what = "mu " + std::to_string(mu) + " lambda " + std::to_string(lambda) +
                                 " twist " + std::to_string(twist);
        EXPECT_LT(s.residual_n_m, 1e-6 * std::abs(s.loads.thrust_n)) << what;
        EXPECT_NEAR(s.flap.a1_rad / ref.a1_rad, 1.0, 0.05)
            << what << " a1 " << s.flap.a1_rad << " vs " << ref.a1_rad;
        EXPECT_NEAR(s.flap.b1_rad / ref.b1_rad, 1.0, 0.05)
            << what << " b1 " << s.flap.b1_rad << " vs " << ref.b1_rad;
        std::printf("[teeter] %s: a1 %.5f (closed %.5f, %+.2f %%)  b1 %.5f (closed %.5f, %+.2f %%)\n",
                    what.c_str(), s.flap.a1_rad, ref.a1_rad, 100 * (s.flap.a1_rad / ref.a1_rad - 1),
                    s.flap.b1_rad, ref.b1_rad, 100 * (s.flap.b1_rad / ref.b1_rad - 1));
      }
    }
  }
}

// The sense of rotation mirrors the rotor: a clockwise rotor in the same stream has the same thrust
// and torque, its side force and b1 reversed.
TEST(BladeElementDisc, SenseOfRotationMirrors) {
  RotorGeometry ccw = rotor(0.01), cw = rotor(0.01);
  cw.sense = -1;
  const BladeElementDisc a(ccw, {16, 48}), b(cw, {16, 48});
  const double omega = 40.0, tip = omega * 4.2;
  const auto v = uniform(a, Vec3(-0.2 * tip, 0, 0.02 * tip));
  const AirProperties air{1.225, 1.8e-5, 340.0};
  const auto sa = solve_teeter(a, v, omega, {0.05, 0, 0}, 0.03, {}, air);
  const auto sb = solve_teeter(b, v, omega, {0.05, 0, 0}, 0.03, {}, air);
  EXPECT_NEAR(sa.loads.thrust_n, sb.loads.thrust_n, 1e-9 * sa.loads.thrust_n);
  EXPECT_NEAR(sa.loads.aero_torque_n_m, sb.loads.aero_torque_n_m, 1e-6 * std::abs(sa.loads.aero_torque_n_m));
  EXPECT_NEAR(sa.loads.force_n.y(), -sb.loads.force_n.y(), 1e-6 * sa.loads.thrust_n);
  EXPECT_NEAR(sa.flap.a1_rad, sb.flap.a1_rad, 1e-9);
  EXPECT_NEAR(sa.flap.b1_rad, sb.flap.b1_rad, 1e-9);  // b1 is defined in the sense of rotation
}

// A hub turning in pitch and roll (hover, uniform inflow, linear lift, no drag or precone): the
// teeter lags the shaft by the closed form of Bramwell §4.4 / Johnson §5.7,
//   a1 = s p̄ + 16 q̄_h/γ,  b1 = q̄_h − 16 s p̄/γ,
// which holds to first order in the rates (they are 0.5 % of Ω here) and with the exact integrals of
// r³ (the midpoint sum over 40 strips is 0.02 % low); 2 % covers both and the small inflow angles.
// A nose-up pitch rate (q_h < 0) tilts the disc forward relative to the shaft.
TEST(TeeteringFlapping, HubRatesMatchTheHoverClosedForm) {
  const double omega = 40.0, rho = 1.225, tip = omega * 4.2;
  for (int sense : {+1, -1}) {
    RotorGeometry g = rotor(0.0);
    g.sense = sense;
    const BladeElementDisc disc(g, {40, 72});
    const double lock = 8.0, inertia = rho * kLiftSlope * 0.2 * std::pow(4.2, 4) / lock;
    const auto v = uniform(disc, Vec3(0, 0, -0.02 * tip));
    for (const Vec3& rate : {Vec3(0, -0.2, 0), Vec3(0.15, 0, 0), Vec3(-0.1, 0.12, 0)}) {
      const HubRotation hub{rate, inertia};
      const TeeterSolution s =
          solve_teeter(disc, v, omega, {0.1, 0, 0}, 0.0, {}, AirProperties{rho, 1.8e-5, 340.0}, hub);
      const FlapState ref = hover_rate_flapping(hub, omega, lock, sense);
      const double scale = std::hypot(ref.a1_rad, ref.b1_rad);
      EXPECT_NEAR(s.flap.a1_rad, ref.a1_rad, 0.02 * scale)
          << "sense " << sense << " rate " << rate.transpose();
      EXPECT_NEAR(s.flap.b1_rad, ref.b1_rad, 0.02 * scale)
          << "sense " << sense << " rate " << rate.transpose();
      if (rate.x() == 0 && rate.y() < 0) {
        EXPECT_LT(s.flap.a1_rad, 0.0);  // disc forward of the shaft
      }
      std::printf("[teeter rate] sense %+d rate (%.2f, %.2f): a1 %.6f (closed %.6f)  b1 %.6f (closed %.6f)\n",
                  sense, rate.x(), rate.y(), s.flap.a1_rad, ref.a1_rad, s.flap.b1_rad, ref.b1_rad);
      // the power split still adds up with the hub's rotation in it
      const DiscLoads& l = s.loads;
      EXPECT_NEAR(l.air_power_w + l.profile_power_w + l.flap_power_w, l.power_w,
                  1e-9 * (std::abs(l.air_power_w) + std::abs(l.flap_power_w) + 1.0));
    }
  }
}
