#include "scenarios/tailplane_study.hpp"

#include <omp.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/log.hpp"
#include "dynamics/linearisation.hpp"
#include "dynamics/longitudinal.hpp"
#include "scenarios/flight_scenario.hpp"
#include "scenarios/run_output.hpp"
#include "scenarios/tailplane_figures.hpp"

namespace gyro::scenarios {

using Eigen::VectorXd;
using nlohmann::json;

namespace {
using core::kDeg;
using core::kPi;
using core::kRpm;
constexpr double kMph = 0.44704;  // m/s
using core::kStandardGravity;

bool starts_with(const std::string& s, const std::string& prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[i])) != std::tolower(static_cast<unsigned char>(prefix[i])))
      return false;
  return true;
}

/// The tailplane's horizontal panels (those of the prefix whose span is mostly along y).
bool is_horizontal(const actuator::SurfacePanel& p) {
  const Vec3 span = p.tip_m - p.root_m;
  return std::abs(span.y()) > 2 * std::abs(span.z());
}
}  // namespace

TailplaneStudySpec read_tailplane_study(toml::table& table, const std::string& file) {
  TailplaneStudySpec s;
  s.file = file;
  ParamReader top(table, file, "");
  s.description = top.text("description", "");
  s.aircraft = read_named_aircraft(top, file, s.aircraft_table);
  {
    ParamReader d(top.table("domain"), file, "domain.");
    s.flow.domain.ahead_r = 2.0, s.flow.domain.behind_r = 3.0, s.flow.domain.side_r = 2.0;
    s.flow.domain.above_r = 2.0, s.flow.domain.below_r = 2.0;
    s.flow.domain.sponge_cells = 4, s.flow.domain.sponge_inflow = true;
    read_domain(d, s.flow.domain);
  }
  {
    ParamReader f(top.table("flow"), file, "flow.");
    s.flow.first_settle_s = f.number("first_settle_s", s.flow.first_settle_s, 0.0, 100);
    s.flow.settle_s = f.number("settle_s", s.flow.settle_s, 0.0, 100);
    s.flow.average_s = f.number("average_s", s.flow.average_s, 1e-3, 100);
    f.finish();
  }
  {
    ParamReader st(top.table("study"), file, "study.");
    for (double v : st.numbers("airspeeds_mph", {40, 50, 60, 70}, 10, 200))
      s.airspeeds_m_s.push_back(v * kMph);
    if (s.airspeeds_m_s.empty()) st.reject("airspeeds_mph", "needs at least one airspeed");
    s.configurations = st.choices("configurations", {"standard", "half", "hub", "none"},
                                  {"standard", "half", "hub", "none"});
    if (s.configurations.empty()) st.reject("configurations", "needs at least one configuration");
    s.tail_prefix = st.text("tail_prefix", s.tail_prefix);
    s.propeller_rpm = st.number("propeller_rpm", s.propeller_rpm, 100, 20000);
    s.rotor_collective_rad = st.number("rotor_collective_deg", s.rotor_collective_rad / kDeg, -5, 15) * kDeg;
    st.finish();
  }
  {
    ParamReader t(top.table("trim"), file, "trim.");
    s.tolerance = t.number("tolerance", s.tolerance, 1e-6, 0.2);
    s.torque_scale_n_m = t.number("torque_scale_n_m", s.torque_scale_n_m, 1e-3, 1e6);
    s.max_iterations = t.integer("max_iterations", s.max_iterations, 1, 100);
    s.theta0_rad = t.number("theta_deg", s.theta0_rad / kDeg, -30, 30) * kDeg;
    s.shaft_pitch0_rad = t.number("shaft_pitch_deg", s.shaft_pitch0_rad / kDeg, -10, 40) * kDeg;
    s.propeller_pitch0_rad = t.number("propeller_pitch_deg", s.propeller_pitch0_rad / kDeg, -10, 60) * kDeg;
    s.rotor_rpm0 = t.number("rotor_rpm", s.rotor_rpm0, 50, 2000);
    t.finish();
  }
  {
    ParamReader l(top.table("linearisation"), file, "linearisation.");
    s.du_m_s = l.number("du_m_s", s.du_m_s, 1e-4, 10);
    s.dw_m_s = l.number("dw_m_s", s.dw_m_s, 1e-4, 10);
    s.dq_rad_s = l.number("dq_deg_s", s.dq_rad_s / kDeg, 1e-3, 30) * kDeg;
    s.domega_rad_s = l.number("domega_rpm", s.domega_rad_s / kRpm, 1e-3, 100) * kRpm;
    l.finish();
  }
  {
    ParamReader p(top.table("profile"), file, "profile.");
    s.profile_from_rp = p.number("from_rp", s.profile_from_rp, -10, 10);
    s.profile_to_rp = p.number("to_rp", s.profile_to_rp, -10, 10);
    s.profile_points = p.integer("points", s.profile_points, 2, 1000);
    if (s.profile_to_rp <= s.profile_from_rp) p.reject("to_rp", "must be above from_rp");
    p.finish();
  }
  top.finish();
  with_tailplane(s.aircraft, "standard", s.tail_prefix);  // it has a tailplane to move
  return s;
}

Aircraft with_tailplane(const Aircraft& a, const std::string& configuration, const std::string& prefix) {
  const actuator::SurfacePanel* ref = nullptr;
  for (const auto& p : a.surfaces)
    if (starts_with(p.name, prefix) && is_horizontal(p)) {
      ref = &p;
      break;
    }
  if (!ref)
    throw core::ConfigError(
        core::fmt("{}: no horizontal [[surfaces]] panel named \"{}…\": the tailplane study "
                  "moves those (study.tail_prefix)",
                  a.file, prefix));
  Aircraft b = a;
  const double frac = configuration == "standard" ? 0.0
                      : configuration == "half"   ? 0.5
                      : configuration == "hub"    ? 1.0
                                                  : -1.0;
  std::vector<actuator::SurfacePanel> kept;
  const double dz = frac > 0 ? frac * (a.propeller.hub_m.z() - ref->root_m.z()) : 0.0;
  for (auto p : a.surfaces) {
    if (starts_with(p.name, prefix)) {
      if (frac < 0) continue;  // removed
      p.root_m.z() += dz;
      p.tip_m.z() += dz;
    }
    kept.push_back(p);
  }
  b.surfaces = kept;
  return b;
}

namespace {

struct TrimPoint {
  double airspeed = 0, theta = 0, shaft_pitch = 0, prop_pitch = 0, omega = 0;
  FlightAverages loads;
  VectorXd residual;  // scaled: X, Z (of W), M (of W R), Q (of the torque scale)
  bool converged = false;
  int iterations = 0, evaluations = 0;
};

FlightCondition condition(double v, double theta, double phi, double prop_pitch, double omega,
                          double prop_omega, double collective) {
  FlightCondition c;
  c.rotor_collective_rad = collective;
  c.u_m_s = v * std::cos(theta);
  c.w_m_s = v * std::sin(theta);
  c.rotor_omega_rad_s = omega;
  c.shaft_pitch_rad = phi;
  c.propeller_pitch_rad = prop_pitch;
  c.propeller_omega_rad_s = prop_omega;
  return c;
}

std::string csv_row(const std::vector<std::string>& cells) {
  std::string line;
  for (const auto& c : cells) line += c + ",";
  line.back() = '\n';
  return line;
}
std::string num(double v, int decimals = 6) { return core::fmt("{:.{}f}", v, decimals); }

}  // namespace

json run_tailplane_study(const TailplaneStudySpec& spec, const std::string& out_dir, bool overwrite) {
  RunOutput out(out_dir, overwrite, "summary.json");
  core::set_log_file((out.dir() / "log.txt").string());
  core::log_info("gyrosim study tailplane {} -> {} ({} OpenMP threads)", spec.file, out_dir,
                 omp_get_max_threads());
  {
    std::ostringstream a;
    a << "# resolved aircraft: " << spec.aircraft.file << " with every default that was used\n"
      << spec.aircraft_table << "\n";
    out.write_atomic("aircraft.resolved.toml", a.str());
  }
  const Aircraft& base = spec.aircraft;
  const double mass = base.mass.mass_kg, weight = mass * kStandardGravity,
               radius = base.rotor.geometry.radius_m;
  const dynamics::LongitudinalInertia inertia{mass, base.mass.inertia_kg_m2(1, 1),
                                              base.rotor_speed.inertia_kg_m2, kStandardGravity};
  const double prop_omega = spec.propeller_rpm * kRpm, rho = 1.225;
  // tail geometry (standard position)
  double tail_area = 0, tail_x = 0, tail_z = 0;
  for (const auto& p : base.surfaces)
    if (starts_with(p.name, spec.tail_prefix) && is_horizontal(p)) {
      const double a = (p.tip_m - p.root_m).norm() * p.chord_m;
      tail_area += a;
      tail_x += a * 0.5 * (p.root_m.x() + p.tip_m.x());
      tail_z += a * 0.5 * (p.root_m.z() + p.tip_m.z());
    }
  tail_x /= tail_area, tail_z /= tail_area;
  // tail volume ratio S_t l_t / (σ A R) with σ = N_b c / (π R) over the whole blade (no cut-out)
  const double blade_area = base.rotor.geometry.blades * base.rotor.geometry.chord_at(0.75 * radius) * radius;
  const double volume_ratio = tail_area * -tail_x / (blade_area * radius);
  const double prop_r = base.propeller.geometry.radius_m;

  std::string trim_csv = csv_row(
      {"configuration",      "airspeed_mph",        "airspeed_m_s",     "theta_deg", "shaft_pitch_deg",
       "disc_tilt_deg",      "propeller_pitch_deg", "rotor_rpm",        "mu",        "rotor_thrust_n",
       "propeller_thrust_n", "tail_normal_n",       "a1_deg",           "b1_deg",    "residual_x_w",
       "residual_z_w",       "residual_m_wr",       "residual_q_scale", "converged", "iterations",
       "evaluations"});
  std::string deriv_csv = csv_row({"configuration",
                                   "airspeed_mph",
                                   "x_u",
                                   "x_w",
                                   "x_q",
                                   "x_omega",
                                   "z_u",
                                   "z_w",
                                   "z_q",
                                   "z_omega",
                                   "m_u",
                                   "m_w",
                                   "m_q",
                                   "m_omega",
                                   "q_u",
                                   "q_w",
                                   "q_q",
                                   "q_omega",
                                   "tail_dz_dalpha_n_rad",
                                   "qs_over_q",
                                   "m_w_tail"});
  std::string modes_csv =
      csv_row({"configuration", "airspeed_mph", "mode", "real_1_s", "imag_rad_s", "natural_frequency_rad_s",
               "damping_ratio", "period_s", "time_to_half_s", "time_to_double_s", "share_u", "share_w",
               "share_theta", "share_omega", "rotor_speed"});
  std::string a_csv = csv_row({"configuration", "airspeed_mph", "row", "u", "w", "q", "theta", "omega"});
  std::string prof_csv = csv_row({"configuration", "airspeed_mph", "height_rp", "z_m", "induced_axial_m_s",
                                  "induced_vertical_m_s", "q_over_qinf"});
  json cases = json::array();
  std::vector<TailplaneCase> figure_cases;

  for (const std::string& config : spec.configurations) {
    const Aircraft ac = with_tailplane(base, config, spec.tail_prefix);
    std::vector<int> tail_idx;
    for (std::size_t k = 0; k < ac.surfaces.size(); ++k)
      if (starts_with(ac.surfaces[k].name, spec.tail_prefix)) tail_idx.push_back(int(k));
    SteadyFlight sf(ac, spec.flow, tail_idx);
    VectorXd z(4);
    z << spec.theta0_rad, spec.shaft_pitch0_rad, spec.propeller_pitch0_rad, spec.rotor_rpm0 * kRpm;
    for (const double v : spec.airspeeds_m_s) {
      const double mph = v / kMph;
      core::log_info("[{} tailplane, {:.0f} mph = {:.2f} m/s] trim", config, mph, v);
      // --- trim: (θ, φ_R, θ_P, Ω) such that the mean forces, moment and rotor torque vanish ----------
      const auto residual = [&](const VectorXd& zz, FlightAverages* keep) {
        const FlightCondition c =
            condition(v, zz[0], zz[1], zz[2], zz[3], prop_omega, spec.rotor_collective_rad);
        const FlightAverages l = sf.evaluate(c);
        if (keep) *keep = l;
        VectorXd r(4);
        r << (l.aero.x_n - weight * std::sin(zz[0])) / weight,
            (l.aero.z_n + weight * std::cos(zz[0])) / weight, l.aero.m_n_m / (weight * radius),
            l.aero.rotor_torque_n_m / spec.torque_scale_n_m;
        return r;
      };
      dynamics::TrimOptions opt;
      opt.steps = Eigen::Vector4d(0.01, 0.01, 0.01, 0.5);
      // half the bound inside the solver: the check below re-evaluates the flow, whose unsteadiness
      // moves the averages by a few 0.1 % of weight between windows
      opt.tolerance = 0.5 * spec.tolerance;
      opt.max_iterations = spec.max_iterations;
      opt.max_change = Eigen::Vector4d(0.06, 0.06, 0.08, 4.0);
      opt.broyden = true;
      opt.on_iteration = [&](int it, const VectorXd& zz, double norm) {
        core::log_info(
            "  trim iteration {}: θ {:.2f}°, φ_R {:.2f}°, θ_P {:.2f}°, rotor {:.1f} rpm: residual {:.4f}", it,
            zz[0] / kDeg, zz[1] / kDeg, zz[2] / kDeg, zz[3] / kRpm, norm);
      };
      const dynamics::TrimResult tr =
          dynamics::solve_trim([&](const VectorXd& zz) { return residual(zz, nullptr); }, z, opt);
      TrimPoint tp;
      tp.airspeed = v;
      tp.theta = tr.unknowns[0], tp.shaft_pitch = tr.unknowns[1], tp.prop_pitch = tr.unknowns[2];
      tp.omega = tr.unknowns[3];
      tp.residual = residual(tr.unknowns, &tp.loads);  // once more at the solution: the flow it leaves
      tp.converged = tp.residual.cwiseAbs().maxCoeff() <= spec.tolerance;
      tp.iterations = tr.iterations, tp.evaluations = tr.evaluations + 1;
      z = tr.unknowns;  // the next airspeed starts here
      const double mu = v * std::cos(tp.theta + tp.shaft_pitch) / (tp.omega * radius);
      core::log_info(
          "  trim {}: θ {:.2f}°, φ_R {:.2f}°, θ_P {:.2f}°, rotor {:.1f} rpm, μ {:.3f}; residual X {:.2e} W, "
          "Z {:.2e} W, M {:.2e} WR, Q {:.1f} N m; {} evaluations",
          tp.converged ? "converged" : "NOT converged", tp.theta / kDeg, tp.shaft_pitch / kDeg,
          tp.prop_pitch / kDeg, tp.omega / kRpm, mu, tp.residual[0], tp.residual[1], tp.residual[2],
          tp.residual[3] * spec.torque_scale_n_m, tp.evaluations);
      trim_csv += csv_row({config,
                           num(mph, 1),
                           num(v, 4),
                           num(tp.theta / kDeg, 4),
                           num(tp.shaft_pitch / kDeg, 4),
                           num((tp.theta + tp.shaft_pitch) / kDeg, 4),
                           num(tp.prop_pitch / kDeg, 4),
                           num(tp.omega / kRpm, 3),
                           num(mu, 5),
                           num(tp.loads.rotor_thrust_n, 2),
                           num(tp.loads.propeller_thrust_n, 2),
                           num(tp.loads.tail_normal_n, 2),
                           num(tp.loads.a1_rad / kDeg, 4),
                           num(tp.loads.b1_rad / kDeg, 4),
                           num(tp.residual[0], 6),
                           num(tp.residual[1], 6),
                           num(tp.residual[2], 6),
                           num(tp.residual[3], 6),
                           tp.converged ? "1" : "0",
                           std::to_string(tp.iterations),
                           std::to_string(tp.evaluations)});

      // --- the flow along the vertical line through the tailplane's quarter chord (trim flow) --------
      TailplaneProfile profile;
      {
        std::vector<Vec3> pts;
        for (int k = 0; k < spec.profile_points; ++k) {
          const double h = spec.profile_from_rp +
                           (spec.profile_to_rp - spec.profile_from_rp) * k / double(spec.profile_points - 1);
          pts.emplace_back(tail_x, 0.0, tail_z + h * prop_r);
          profile.height_rp.push_back(h);
        }
        const auto air = sf.air_velocity(pts);
        const Vec3 a_inf(-v * std::cos(tp.theta), 0.0, -v * std::sin(tp.theta));  // aerospace axes
        for (std::size_t k = 0; k < air.size(); ++k) {
          const Vec3 d = air[k] - a_inf;
          profile.induced_axial_m_s.push_back(-d.x());
          profile.q_ratio.push_back(air[k].squaredNorm() / (v * v));
          prof_csv += csv_row({config, num(mph, 1), num(profile.height_rp[k], 4), num(pts[k].z(), 4),
                               num(-d.x(), 4), num(d.z(), 4), num(profile.q_ratio.back(), 5)});
        }
      }

      // --- linearisation about the trim: x = (u, w, q, θ, Ω), controls held ---------------------------
      core::log_info("  linearisation: 8 evaluations (u, w, q, Ω ± a step; θ enters through gravity alone)");
      std::map<std::array<double, 4>, FlightAverages> cache;
      const FlightCondition c0 = condition(v, tp.theta, tp.shaft_pitch, tp.prop_pitch, tp.omega, prop_omega,
                                           spec.rotor_collective_rad);
      cache[{c0.u_m_s, c0.w_m_s, 0.0, tp.omega}] = tp.loads;
      const dynamics::StateFunction f = [&](const VectorXd& x, const VectorXd&) -> VectorXd {
        const std::array<double, 4> key{x[dynamics::kU], x[dynamics::kW], x[dynamics::kQ],
                                        x[dynamics::kOmega]};
        auto it = cache.find(key);
        if (it == cache.end()) {
          FlightCondition c = c0;
          c.u_m_s = key[0], c.w_m_s = key[1], c.q_rad_s = key[2], c.rotor_omega_rad_s = key[3];
          it = cache.emplace(key, sf.evaluate(c)).first;
        }
        return dynamics::longitudinal_rates(x, it->second.aero, inertia);
      };
      VectorXd x0(5), steps(5);
      x0 << c0.u_m_s, c0.w_m_s, 0.0, tp.theta, tp.omega;
      steps << spec.du_m_s, spec.dw_m_s, spec.dq_rad_s, 0.01, spec.domega_rad_s;
      const dynamics::Linearisation lin = dynamics::linearise(f, x0, VectorXd(), steps, VectorXd());
      const auto d = dynamics::longitudinal_derivatives(lin.a, c0.u_m_s, c0.w_m_s);
      const auto modes = dynamics::longitudinal_modes(lin.a, v, tp.omega);
      // the same four with the rotor speed held at trim: what its degree of freedom does to them
      const auto held = dynamics::longitudinal_modes(dynamics::with_rotor_speed_held(lin.a), v, tp.omega);
      // tail normal-force slope: ∂Z_tail/∂α = u0 ∂Z_tail/∂w (aerospace Z, down), seed eq. (5)
      double dz_dalpha = 0.0, qs_q = 0.0, m_w_tail = 0.0;
      if (config != "none") {
        const auto& lp = cache.at({c0.u_m_s, c0.w_m_s + spec.dw_m_s, 0.0, tp.omega});
        const auto& lm = cache.at({c0.u_m_s, c0.w_m_s - spec.dw_m_s, 0.0, tp.omega});
        const double dzt_dw = (-lp.tail_normal_n + lm.tail_normal_n) / (2 * spec.dw_m_s);
        dz_dalpha = c0.u_m_s * dzt_dw;
        qs_q = -dz_dalpha / (2 * kPi * 0.5 * rho * v * v * tail_area);
        m_w_tail = (lp.tail_pitching_moment_n_m - lm.tail_pitching_moment_n_m) / (2 * spec.dw_m_s) /
                   inertia.iyy_kg_m2;
      }
      deriv_csv += csv_row({config,         num(mph, 1), num(d.x_u),     num(d.x_w),        num(d.x_q),
                            num(d.x_omega), num(d.z_u),  num(d.z_w),     num(d.z_q),        num(d.z_omega),
                            num(d.m_u),     num(d.m_w),  num(d.m_q),     num(d.m_omega),    num(d.q_u),
                            num(d.q_w),     num(d.q_q),  num(d.q_omega), num(dz_dalpha, 2), num(qs_q, 4),
                            num(m_w_tail)});
      const char* names[5] = {"u", "w", "q", "theta", "omega"};
      for (int r = 0; r < 5; ++r)
        a_csv += csv_row({config, num(mph, 1), names[r], num(lin.a(r, 0), 8), num(lin.a(r, 1), 8),
                          num(lin.a(r, 2), 8), num(lin.a(r, 3), 8), num(lin.a(r, 4), 8)});
      json jm = json::array(), jh = json::array();
      for (const auto* set : {&modes, &held})
        for (const auto& m : *set) {
          const bool free = set == &modes;
          modes_csv +=
              csv_row({config, num(mph, 1), m.name, num(m.eigenvalue.real()), num(m.eigenvalue.imag()),
                       num(m.natural_frequency_rad_s), num(m.damping_ratio), num(m.period_s, 3),
                       num(m.time_to_half_s, 3), num(m.time_to_double_s, 3), num(m.share[0], 4),
                       num(m.share[1], 4), num(m.share[2], 4), num(m.share[3], 4), free ? "free" : "held"});
          (free ? jm : jh)
              .push_back({{"name", m.name},
                          {"eigenvalue", {m.eigenvalue.real(), m.eigenvalue.imag()}},
                          {"natural_frequency_rad_s", m.natural_frequency_rad_s},
                          {"damping_ratio", m.damping_ratio},
                          {"time_to_half_s", m.time_to_half_s},
                          {"time_to_double_s", m.time_to_double_s}});
          core::log_info("  mode {:<32} λ = {:+.4f} {:+.4f}i: ω_n {:.3f} rad/s, ζ {:+.3f}{}", m.name,
                         m.eigenvalue.real(), m.eigenvalue.imag(), m.natural_frequency_rad_s, m.damping_ratio,
                         free ? "" : " (rotor speed held)");
        }
      core::log_info(
          "  M_u {:+.4f}, M_w {:+.4f}, M_q {:+.3f}, M_Ω {:+.4f}; X_u {:+.3f}, Z_w {:+.3f}; q_s/q {:.3f}",
          d.m_u, d.m_w, d.m_q, d.m_omega, d.x_u, d.z_w, qs_q);
      cases.push_back(
          {{"configuration", config},
           {"airspeed_mph", mph},
           {"airspeed_m_s", v},
           {"trim",
            {{"theta_deg", tp.theta / kDeg},
             {"shaft_pitch_deg", tp.shaft_pitch / kDeg},
             {"propeller_pitch_deg", tp.prop_pitch / kDeg},
             {"rotor_rpm", tp.omega / kRpm},
             {"mu", mu},
             {"propeller_thrust_n", tp.loads.propeller_thrust_n},
             {"residual", {tp.residual[0], tp.residual[1], tp.residual[2], tp.residual[3]}},
             {"converged", tp.converged}}},
           {"derivatives",
            {{"x_u", d.x_u},
             {"x_w", d.x_w},
             {"z_u", d.z_u},
             {"z_w", d.z_w},
             {"m_u", d.m_u},
             {"m_w", d.m_w},
             {"m_q", d.m_q},
             {"m_omega", d.m_omega}}},
           {"tail", {{"dz_dalpha_n_rad", dz_dalpha}, {"qs_over_q", qs_q}, {"m_w_tail", m_w_tail}}},
           {"modes", jm},
           {"modes_rotor_speed_held", jh}});
      figure_cases.push_back({config, mph, modes, d, profile});
      // every table rewritten after each case: a long study keeps what it has done
      out.write_atomic("trim.csv", trim_csv);
      out.write_atomic("derivatives.csv", deriv_csv);
      out.write_atomic("modes.csv", modes_csv);
      out.write_atomic("a_matrix.csv", a_csv);
      out.write_atomic("profiles.csv", prof_csv);
    }
    core::log_info("[{} tailplane] {} LBM steps in {:.1f} s wall ({:.1f} MLUPS)", config, sf.steps(),
                   sf.wall_time_s(),
                   sf.cells() * double(sf.steps()) / std::max(1e-9, sf.wall_time_s()) * 1e-6);
  }
  // Sizing (seed eqs. 5–8): the tail's share of M_w as the difference from the tailless aircraft at the
  // same airspeed, and the tail volume ratio that share implies, V = −M_w,tail / (ρ V π (q_s/q) N_b c R²)
  // — eq. (8) written dimensionally, with (q_p/q)^½ = 1 because the measured q_s/q already holds the
  // slipstream (the lattice flow at the tail is blockage and slipstream together).
  std::string sizing_csv = csv_row({"configuration", "airspeed_mph", "qs_over_q", "m_w", "m_w_tailless",
                                    "m_w_tail_share", "volume_ratio_eq8", "volume_ratio_actual"});
  json sizing = json::array();
  for (const auto& c : cases) {
    if (c["configuration"] == "none") continue;
    for (const auto& n : cases)
      if (n["configuration"] == "none" &&
          std::abs(n["airspeed_m_s"].get<double>() - c["airspeed_m_s"].get<double>()) < 1e-9) {
        const double v = c["airspeed_m_s"], qs = c["tail"]["qs_over_q"];
        const double mw = c["derivatives"]["m_w"], mw0 = n["derivatives"]["m_w"];
        const double share = (mw - mw0) * inertia.iyy_kg_m2;  // N m per m/s
        const double est = qs > 0 ? -share / (rho * v * kPi * qs * blade_area * radius) : 0.0;
        sizing_csv += csv_row({c["configuration"], num(c["airspeed_mph"].get<double>(), 1), num(qs, 4),
                               num(mw), num(mw0), num(mw - mw0), num(est, 4), num(volume_ratio, 4)});
        sizing.push_back({{"configuration", c["configuration"]},
                          {"airspeed_mph", c["airspeed_mph"]},
                          {"qs_over_q", qs},
                          {"m_w_tail_share", mw - mw0},
                          {"volume_ratio_eq8", est}});
      }
  }
  if (!sizing.empty()) out.write_atomic("sizing.csv", sizing_csv);
  json sum;
  sum["study"] = "tailplane";
  sum["sizing"] = sizing;
  sum["file"] = spec.file;
  sum["aircraft"] = base.name;
  sum["tail"] = {{"area_m2", tail_area},
                 {"arm_m", -tail_x},
                 {"volume_ratio", volume_ratio},
                 {"volume_ratio_definition", "S_t l_t / (N_b c R²) = S_t l_t / (σ A R)"}};
  sum["cases"] = cases;
  try {
    sum["figures"] = write_tailplane_figures(figure_cases, out.dir());
  } catch (const std::exception& e) {
    core::log_info("warning: figures not drawn: {}", e.what());
  }
  out.write_atomic("summary.json", sum.dump(2) + "\n");
  return sum;
}

}  // namespace gyro::scenarios
