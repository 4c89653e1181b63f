// Linearisation, trim and modes (issue 8): central differences recover a linear system's A and B to
// rounding and a nonlinear one's to the truncation error h² f‴/6; the phugoid of Lanchester's
// point-mass model comes out at its closed form; modes are named by their eigenvectors; the
// derivatives come back from the equations of motion.
#include "dynamics/linearisation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "dynamics/longitudinal.hpp"

using namespace gyro::dynamics;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {
using gyro::core::kStandardGravity;

TEST(Linearisation, RecoversALinearSystemToRounding) {
  // ẋ = A x + B u + c: every difference is exact, so only rounding is left (issue 8: "to 1e-8").
  std::srand(7);
  const MatrixXd a = MatrixXd::Random(5, 5) * 3.0, b = MatrixXd::Random(5, 2);
  const VectorXd c = VectorXd::Random(5);
  const StateFunction f = [&](const VectorXd& x, const VectorXd& u) -> VectorXd { return a * x + b * u + c; };
  const VectorXd x0 = VectorXd::Random(5) * 10, u0 = VectorXd::Random(2);
  const Linearisation lin = linearise(f, x0, u0, VectorXd::Constant(5, 0.1), VectorXd::Constant(2, 0.01));
  EXPECT_LT((lin.a - a).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((lin.b - b).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((lin.f0 - (a * x0 + b * u0 + c)).norm(), 1e-12);
  EXPECT_EQ(lin.evaluations, 1 + 2 * 5 + 2 * 2);
}

TEST(Linearisation, NonlinearErrorIsTheTruncationTerm) {
  // g(z) = (sin z0 · e^{z1}, z0³ + cos z1): the central difference of column 0 of row 0 errs by
  // h²/6 ∂³g/∂z0³ + O(h⁴) = −h²/6 cos z0 e^{z1}; halving h quarters the error.
  const auto g = [](const VectorXd& z) -> VectorXd {
    VectorXd r(2);
    r << std::sin(z[0]) * std::exp(z[1]), z[0] * z[0] * z[0] + std::cos(z[1]);
    return r;
  };
  VectorXd z(2);
  z << 0.3, -0.2;
  MatrixXd exact(2, 2);
  exact << std::cos(z[0]) * std::exp(z[1]), std::sin(z[0]) * std::exp(z[1]), 3 * z[0] * z[0], -std::sin(z[1]);
  double previous = 0;
  for (double h : {0.04, 0.02, 0.01}) {
    const MatrixXd j = central_jacobian(g, z, VectorXd::Constant(2, h));
    const double err = j(0, 0) - exact(0, 0), predicted = -h * h / 6 * std::cos(z[0]) * std::exp(z[1]);
    EXPECT_NEAR(err / predicted, 1.0, 2e-3) << "h = " << h;  // the O(h⁴) rest: h²/20 relative
    EXPECT_NEAR(j(1, 0), exact(1, 0) + h * h, 1e-9);         // ∂³(z0³) = 6: error h² exactly
    if (previous != 0) {
      EXPECT_NEAR(previous / err, 4.0, 0.01);
    }
    previous = err;
  }
}

TEST(Linearisation, LanchesterPhugoid) {
  // Point mass at constant lift and drag coefficients, thrust = the trim drag (Lanchester 1908):
  // V̇ = (T − D)/m − g sin γ, γ̇ = (L − m g cos γ)/(m V). Linearised about level flight it has
  // ω = √2 g/V and ζ = 1/(√2 L/D) exactly (e.g. Etkin & Reid 1996, §6.6).
  const double m = 450, v0 = 28, e = 4.0, rho = 1.225;
  const double cl_s = 2 * m * kStandardGravity / (rho * v0 * v0), cd_s = cl_s / e,
               thrust = m * kStandardGravity / e;
  const StateFunction f = [&](const VectorXd& x, const VectorXd&) -> VectorXd {
    const double v = x[0], gam = x[1], q = 0.5 * rho * v * v;
    VectorXd r(2);
    r << (thrust - q * cd_s) / m - kStandardGravity * std::sin(gam),
        (q * cl_s - m * kStandardGravity * std::cos(gam)) / (m * v);
    return r;
  };
  VectorXd x0(2);
  x0 << v0, 0.0;
  const Linearisation lin = linearise(f, x0, VectorXd(), Eigen::Vector2d(1e-3, 1e-4), VectorXd());
  EXPECT_LT(lin.f0.norm(), 1e-12);  // it is the equilibrium
  // The 2×2 eigenvalues in closed form, λ = tr/2 ± √(tr²/4 − det) (no EigenSolver in this file: it
  // doubles the file's compile time).
  const double tr = lin.a.trace(), det = lin.a.determinant();
  const std::complex<double> l = tr / 2 + std::sqrt(std::complex<double>(tr * tr / 4 - det));
  const Mode mode = mode_of(l.imag() > 0 ? l : std::conj(l));
  EXPECT_TRUE(mode.oscillatory);
  EXPECT_NEAR(mode.natural_frequency_rad_s / (std::sqrt(2.0) * kStandardGravity / v0), 1.0, 1e-7);
  EXPECT_NEAR(mode.damping_ratio * std::sqrt(2.0) * e, 1.0, 1e-6);
  EXPECT_NEAR(mode.time_to_half_s, std::numbers::ln2 / (mode.damping_ratio * mode.natural_frequency_rad_s),
              1e-9);
  EXPECT_EQ(mode.time_to_double_s, 0.0);
}

TEST(Trim, NewtonFindsTheRoot) {
  // g = (z0² + z1² − 4, z0 − z1 e^{z0 − √2}): root (√2, √2); quadratic convergence from (1, 0.5).
  const auto g = [](const VectorXd& z) -> VectorXd {
    VectorXd r(2);
    r << z[0] * z[0] + z[1] * z[1] - 4, z[0] - z[1] * std::exp(z[0] - std::sqrt(2.0));
    return r;
  };
  TrimOptions opt;
  opt.steps = VectorXd::Constant(2, 1e-5);
  opt.tolerance = 1e-12;
  const TrimResult r = solve_trim(g, Eigen::Vector2d(1.0, 0.5), opt);
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(r.unknowns[0], std::sqrt(2.0), 1e-10);
  EXPECT_NEAR(r.unknowns[1], std::sqrt(2.0), 1e-10);
  EXPECT_LE(r.iterations, 8);
  // a step limit slows it down but it still gets there
  opt.max_change = VectorXd::Constant(2, 0.1);
  const TrimResult slow = solve_trim(g, Eigen::Vector2d(1.0, 0.5), opt);
  ASSERT_TRUE(slow.converged);
  EXPECT_GT(slow.iterations, r.iterations);
  EXPECT_NEAR(slow.unknowns[0], std::sqrt(2.0), 1e-10);
  // mismatched sizes are refused
  opt.steps = VectorXd::Constant(3, 1e-5);
  EXPECT_THROW(solve_trim(g, Eigen::Vector2d(1.0, 0.5), opt), gyro::core::ConfigError);
}

/// A = P J P⁻¹ with J holding the chosen eigenvalues (2×2 real blocks for the pairs) and P the chosen
/// eigenvectors: the modes are known exactly.
MatrixXd constructed(double v, double omega) {
  MatrixXd j = MatrixXd::Zero(5, 5), p(5, 5);
  j.block<2, 2>(0, 0) << -0.05, 0.4, -0.4, -0.05;  // phugoid: ζ = 0.124, ω = 0.403
  j.block<2, 2>(2, 2) << -2.0, 2.5, -2.5, -2.0;    // short period: ζ = 0.625, ω = 3.20
  j(4, 4) = -0.3;                                  // rotor speed
  // columns: phugoid (re, im), short period (re, im), rotor; rows u, w, q, θ, Ω
  p << 0.5 * v, 0.1 * v, 0.01 * v, 0.0, 0.02 * v,  //
      0.02 * v, 0.0, 0.3 * v, 0.1 * v, 0.05 * v,   //
      0.02, 0.1, 0.5, 0.8, 0.01,                   //
      0.3, 0.3, 0.2, 0.1, 0.01,                    //
      0.01 * omega, 0.0, 0.02 * omega, 0.01 * omega, 0.9 * omega;
  return p * j * p.inverse();
}

TEST(Modes, NamedByTheirEigenvectors) {
  const double v = 28, omega = 30;
  const auto modes = longitudinal_modes(constructed(v, omega), v, omega);
  ASSERT_EQ(modes.size(), 3u);  // two pairs and one real root
  EXPECT_EQ(modes[0].name, "rotor speed");
  EXPECT_NEAR(modes[0].eigenvalue.real(), -0.3, 1e-10);
  EXPECT_FALSE(modes[0].oscillatory);
  EXPECT_NEAR(modes[0].time_to_half_s, std::numbers::ln2 / 0.3, 1e-9);
  EXPECT_EQ(modes[1].name, "phugoid");
  EXPECT_NEAR(modes[1].natural_frequency_rad_s, std::hypot(0.05, 0.4), 1e-10);
  EXPECT_NEAR(modes[1].damping_ratio, 0.05 / std::hypot(0.05, 0.4), 1e-10);
  EXPECT_NEAR(modes[1].period_s, 2 * std::numbers::pi / 0.4, 1e-9);
  EXPECT_EQ(modes[2].name, "short period");
  EXPECT_NEAR(modes[2].natural_frequency_rad_s, std::hypot(2.0, 2.5), 1e-10);
  double sum = 0;
  for (double s : modes[2].share) sum += s;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_THROW(longitudinal_modes(MatrixXd::Identity(4, 4), v, omega), gyro::core::ConfigError);
}

TEST(Modes, RotorSpeedHeldLeavesTheOtherFourAlone) {
  // Four states with a phugoid −0.05 ± 0.4i and a short period −2 ± 2.5i by construction (real
  // Jordan form, A4 = P J P⁻¹: the phugoid's eigenvector mostly u and θ, the short period's w and q),
  // the rotor speed coupled both ways with the sizes the tailplane study finds at 63 mph. Holding the
  // rotor speed must give back the constructed modes exactly and λ = A_ΩΩ; the coupled A must not
  // (it moves the phugoid: the check that this test can fail).
  const double v = 28, omega = 35;
  MatrixXd p(4, 4), j = MatrixXd::Zero(4, 4);
  p << 20, 5, 1, 0.5,   //
      1, 0.5, 15, 5,    //
      0.05, 0.2, 1, 2,  //
      0.5, 1.0, 0.3, 0.5;
  j.block(0, 0, 2, 2) << -0.05, 0.4, -0.4, -0.05;
  j.block(2, 2, 2, 2) << -2.0, 2.5, -2.5, -2.0;
  MatrixXd a = MatrixXd::Zero(5, 5);
  a.topLeftCorner(4, 4) = p * j * p.inverse();
  a.row(kOmega) << 0.17, 1.13, -3.65, 0.0, -0.155;
  a.col(kOmega).head(4) << -0.021, -0.477, 0.0104, 0.0;
  const auto held = longitudinal_modes(with_rotor_speed_held(a), v, omega);
  ASSERT_EQ(held.size(), 3u);
  EXPECT_EQ(held[0].name, "rotor speed");
  EXPECT_NEAR(held[0].eigenvalue.real(), -0.155, 1e-12);
  EXPECT_NEAR(held[0].share[3], 1.0, 1e-12);
  EXPECT_EQ(held[1].name, "phugoid");
  EXPECT_NEAR(held[1].eigenvalue.real(), -0.05, 1e-10);
  EXPECT_NEAR(held[1].eigenvalue.imag(), 0.4, 1e-10);
  EXPECT_NEAR(held[1].share[3], 0.0, 1e-12);
  EXPECT_EQ(held[2].name, "short period");
  EXPECT_NEAR(held[2].eigenvalue.real(), -2.0, 1e-10);
  EXPECT_NEAR(held[2].eigenvalue.imag(), 2.5, 1e-10);
  const auto free = longitudinal_modes(a, v, omega);
  const auto phugoid =
      std::find_if(free.begin(), free.end(), [](const Mode& m) { return m.name == "phugoid"; });
  ASSERT_NE(phugoid, free.end());
  EXPECT_GT(std::abs(phugoid->eigenvalue - std::complex<double>(-0.05, 0.4)), 1e-3);
  EXPECT_THROW(with_rotor_speed_held(MatrixXd::Identity(4, 4)), gyro::core::ConfigError);
}

TEST(Modes, UnstableRootDoubles) {
  const Mode m = mode_of({0.2, 0.0});
  EXPECT_EQ(m.time_to_half_s, 0.0);
  EXPECT_NEAR(m.time_to_double_s, std::numbers::ln2 / 0.2, 1e-12);
  EXPECT_NEAR(m.damping_ratio, -1.0, 1e-12);
}

TEST(Longitudinal, DerivativesComeBackFromTheEquations) {
  // Loads linear in the perturbations with the VPM M16-like derivatives of the issue (per unit mass
  // and inertia, 63 mph) plus some q and Ω terms; linearising the nonlinear equations of motion about
  // a trim with θ0 = 0.05 and recovering the derivatives removes the kinematic and gravity terms
  // exactly (they are linear in q, and θ enters only the gravity rows).
  const LongitudinalInertia in{451, 900, 120, kStandardGravity};
  const LongitudinalDerivatives ref{-0.205, -0.268, 0.3,    0.01, -0.128, -1.05, -0.5, -0.2,
                                    0.021,  -0.084, -2.055, 0.05, 0.002,  0.03,  0.4,  -0.1};
  const double th0 = 0.05, u0 = 28.2 * std::cos(th0), w0 = 28.2 * std::sin(th0), om0 = 30;
  const StateFunction f = [&](const VectorXd& x, const VectorXd&) -> VectorXd {
    const double du = x[kU] - u0, dw = x[kW] - w0, q = x[kQ], dom = x[kOmega] - om0;
    LongitudinalLoads l;
    l.x_n = in.mass_kg * (kStandardGravity * std::sin(th0) + ref.x_u * du + ref.x_w * dw + ref.x_q * q +
                          ref.x_omega * dom);
    l.z_n = in.mass_kg * (-kStandardGravity * std::cos(th0) + ref.z_u * du + ref.z_w * dw + ref.z_q * q +
                          ref.z_omega * dom);
    l.m_n_m = in.iyy_kg_m2 * (ref.m_u * du + ref.m_w * dw + ref.m_q * q + ref.m_omega * dom);
    l.rotor_torque_n_m =
        in.rotor_inertia_kg_m2 * (ref.q_u * du + ref.q_w * dw + ref.q_q * q + ref.q_omega * dom);
    return longitudinal_rates(x, l, in);
  };
  VectorXd x0(5);
  x0 << u0, w0, 0, th0, om0;
  const Linearisation lin = linearise(f, x0, VectorXd(), VectorXd::Constant(5, 1e-3), VectorXd());
  EXPECT_LT(lin.f0.norm(), 1e-12);
  // truncation of the central difference of −g sin θ: g cos θ0 h²/6 = 1.6e-6
  EXPECT_NEAR(lin.a(kU, kTheta), -kStandardGravity * std::cos(th0) * (1 - 1e-6 / 6), 1e-9);
  const LongitudinalDerivatives d = longitudinal_derivatives(lin.a, u0, w0);
  const double got[] = {d.x_u, d.x_w, d.x_q, d.x_omega, d.z_u, d.z_w, d.z_q, d.z_omega,
                        d.m_u, d.m_w, d.m_q, d.m_omega, d.q_u, d.q_w, d.q_q, d.q_omega};
  const double want[] = {ref.x_u, ref.x_w, ref.x_q, ref.x_omega, ref.z_u, ref.z_w, ref.z_q, ref.z_omega,
                         ref.m_u, ref.m_w, ref.m_q, ref.m_omega, ref.q_u, ref.q_w, ref.q_q, ref.q_omega};
  for (int k = 0; k < 16; ++k) EXPECT_NEAR(got[k], want[k], 1e-8) << "derivative " << k;
}

}  // namespace

namespace {
TEST(Trim, BroydenNeedsFewerEvaluations) {
  // The same root by Broyden's updates: more iterations than Newton, far fewer evaluations of g.
  const auto g = [](const VectorXd& z) -> VectorXd {
    VectorXd r(3);
    r << z[0] * z[0] + z[1] - 3, z[1] * z[2] - 2, z[0] + z[1] + z[2] * z[2] - 4;  // root (1, 2, 1)
    return r;
  };
  TrimOptions opt;
  opt.steps = VectorXd::Constant(3, 1e-6);
  opt.tolerance = 1e-10;
  const Eigen::Vector3d start(1.2, 1.7, 1.3);
  const TrimResult newton = solve_trim(g, start, opt);
  opt.broyden = true;
  const TrimResult broyden = solve_trim(g, start, opt);
  ASSERT_TRUE(newton.converged);
  ASSERT_TRUE(broyden.converged);
  EXPECT_LT((broyden.unknowns - newton.unknowns).norm(), 1e-8);
  EXPECT_LT(broyden.evaluations, newton.evaluations);
  EXPECT_LT(broyden.residual.cwiseAbs().maxCoeff(), 1e-10);
}
}  // namespace
