// Validation of the tailplane study's trim and linearisation on a coarse grid (issue 8): trim in
// steady level flight with the flow in the loop converges to residual forces below 0.5 % of weight
// and a residual moment below 0.5 % of weight × rotor radius (the bounds); the rotor
// autorotates (zero torque) at a plausible speed; and the linearised model is statically stable in
// angle of attack with rotor-dominated pitch damping — the dominant-term signs of the VPM M16 model
// data quoted in the issue (M_w −0.084, M_q −2.055, Z_w −1.05, X_u −0.205 per unit mass/inertia).
// Removing the tailplane changes M_w far more than M_q (the seed's finding, §4.3).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "core/log.hpp"
#include "scenarios/params.hpp"
#include "scenarios/tailplane_study.hpp"

using namespace gyro;
using namespace gyro::scenarios;

TEST(TailplaneStudyValidation, CoarseTrimAndTheTailsEffect) {
  const std::string file = std::string(GYRO_SOURCE_DIR) + "/scenarios/tailplane_study.toml";
  toml::table t = load_toml(file);
  // R/6 and one airspeed (63 mph, the model data's) keep it under a minute on 2 cores
  for (const char* a : {"domain.cells_per_radius=6", "study.airspeeds_mph=[63]",
                        "study.configurations=[\"standard\", \"none\"]", "profile.points=8"})
    apply_override(t, a);
  const TailplaneStudySpec spec = read_tailplane_study(t, file);
  const std::string dir = "/tmp/gyrosim_tailplane_" + std::to_string(::getpid());
  core::set_log_level(core::LogLevel::Quiet);
  const auto sum = run_tailplane_study(spec, dir, true);
  ASSERT_EQ(sum["cases"].size(), 2u);
  double m_w[2], m_q[2];
  for (int k = 0; k < 2; ++k) {
    const auto& c = sum["cases"][k];
    const auto& tr = c["trim"];
    ASSERT_TRUE(tr["converged"].get<bool>()) << c["configuration"];
    const auto r = tr["residual"];
    EXPECT_LT(std::abs(r[0].get<double>()), 0.005);  // X / W
    EXPECT_LT(std::abs(r[1].get<double>()), 0.005);  // Z / W
    EXPECT_LT(std::abs(r[2].get<double>()), 0.005);  // M / (W R)
    EXPECT_LT(std::abs(r[3].get<double>()), 0.005);  // Q / 200 N m: autorotation
    const double rpm = tr["rotor_rpm"], mu = tr["mu"];
    EXPECT_GT(rpm, 250.0);  // light-gyroplane rotors turn at 290–400 rpm in cruise (DESIGN.md §11)
    EXPECT_LT(rpm, 450.0);
    EXPECT_GT(mu, 0.1);
    EXPECT_LT(mu, 0.3);
    const auto& d = c["derivatives"];
    m_w[k] = d["m_w"], m_q[k] = d["m_q"];
    EXPECT_LT(d["z_w"].get<double>(), 0.0);  // heave damping
    EXPECT_LT(d["x_u"].get<double>(), 0.0);  // drag damping
    EXPECT_LT(m_q[k], 0.0);                  // pitch damping, dominated by the rotor
  }
  EXPECT_LT(m_w[0], 0.0);  // with the tailplane: statically stable in angle of attack
  const double dw = std::abs(m_w[0] - m_w[1]) / std::abs(m_w[0]),
               dq = std::abs(m_q[0] - m_q[1]) / std::abs(m_q[0]);
  EXPECT_GT(dw, 2 * dq) << "M_w " << m_w[0] << " -> " << m_w[1] << ", M_q " << m_q[0] << " -> " << m_q[1];
  std::printf(
      "[tailplane] R/6, 63 mph: M_w %.4f -> %.4f without the tailplane (%.0f %%), M_q %.3f -> %.3f (%.0f "
      "%%)\n",
      m_w[0], m_w[1], 100 * dw, m_q[0], m_q[1], 100 * dq);
  std::filesystem::remove_all(dir);
}
