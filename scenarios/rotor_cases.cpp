#include "scenarios/rotor_cases.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "actuator/lattice_rotor.hpp"
#include "actuator/rotor_speed.hpp"
#include "core/constants.hpp"
#include "core/format.hpp"

namespace gyro::scenarios {

using actuator::Vec3;
using nlohmann::json;

namespace {
using core::kPi;

/// Hover thrust of the disc with uniform inflow from momentum theory, λ = √(C_T/2), by fixed point:
/// only to choose the time step before the lattice knows the answer.
double estimate_hover_inflow_m_s(const actuator::BladeElementDisc& disc, double omega, double collective,
                                 const actuator::AirProperties& air) {
  const double r = disc.geometry().radius_m, area = kPi * r * r;
  double v = 0.05 * omega * r;
  for (int it = 0; it < 50; ++it) {
    const std::vector<Vec3> u(std::size_t(disc.point_count()), Vec3(0, 0, -v));
    const double t = disc.loads(u, omega, {collective, 0, 0}, {}, air).thrust_n;
    v = 0.5 * v + 0.5 * std::sqrt(std::max(t, 1e-9) / (2 * air.density_kg_m3 * area));
  }
  return v;
}

/// F_z on the fluid inside the box [i0, i1) × [j0, j1) × [k0, k1) of cell centres from the flux of
/// momentum through its faces, ∮ (ρ u_z (u·n) + p n_z) dS, lattice units (p = ρ/3).
double box_momentum_flux_z(const std::vector<lbm::Macro>& f, const lbm::Grid& g, int i0, int i1, int j0,
                           int j1, int k0, int k1) {
  auto at = [&](int i, int j, int k) -> const lbm::Macro& { return f[std::size_t(g.linear(i, j, k))]; };
  double sum = 0.0;
  for (int j = j0; j < j1; ++j)
    for (int i = i0; i < i1; ++i) {
      const auto& top = at(i, j, k1);
      const auto& bot = at(i, j, k0);
      sum += top.rho * top.uz * top.uz + top.rho / 3.0;
      sum -= bot.rho * bot.uz * bot.uz + bot.rho / 3.0;
    }
  for (int k = k0; k < k1; ++k) {
    for (int j = j0; j < j1; ++j) {
      const auto& a = at(i1, j, k);
      const auto& b = at(i0, j, k);
      sum += a.rho * a.uz * a.ux - b.rho * b.uz * b.ux;
    }
    for (int i = i0; i < i1; ++i) {
      const auto& a = at(i, j1, k);
      const auto& b = at(i, j0, k);
      sum += a.rho * a.uz * a.uy - b.rho * b.uz * b.uy;
    }
  }
  return sum;
}

/// What a hover run needs: the rotor, the lattice, the ground (if any) and the thrust trim.
struct HoverSetup {
  std::string airfoil_file;
  double radius = 4.2, chord = 0.2, root_cutout = 0.15, collective = 8.0 * kPi / 180, omega = 40;
  double twist = 0.0;  // linear twist, tip pitch minus hub pitch (negative: washout), rad
  int blades = 2, radial = 12, azimuthal = 36, r_cells = 8;
  double width_r = 5.0, above_r = 5.0, below_r = 5.0, climb_ratio = 0.0, u_wake = 0.1, tau = 0.51;
  int sponge_cells = 0;                // absorbing layer in front of the outflow faces
  double sponge_strength = 0.1;        // its relaxation rate at the face
  bool sponge_keeps_momentum = false;  // the sponge damps density and stress only (SolverConfig)
  long steps = 4000, average = 1500;
  double ground_z_r = 0.0;   // disc height above the ground in radii; 0: no ground (out of ground effect)
  double trim_thrust_n = 0;  // > 0: collective trimmed to hold this thrust (integral law)
  double trim_gain = 1e-4;   // rad of collective per step per unit relative thrust error
};

constexpr int kBlocks = 4;  // blocks of the averaging window for the batch-means standard error

/// Standard error of the mean of a time series from its block means (batch means: it holds if the
/// blocks are longer than the flow's correlation time); 0 without blocks.
double batch_means_error(const std::vector<double>& blocks) {
  const double n = double(blocks.size());
  if (n < 2) return 0.0;
  double mean = 0, var = 0;
  for (double b : blocks) mean += b / n;
  for (double b : blocks) var += (b - mean) * (b - mean);
  return std::sqrt(var / (n - 1) / n);
}

struct HoverResult {
  double thrust_n = 0, induced_velocity_m_s = 0, collective_rad = 0, power_w = 0, momentum_flux_thrust_n = 0;
  double induced_power_w = 0;  // the rotor's work rate on the air, Σ F·u over the disc points
  // the means of kBlocks consecutive blocks of the average, in time order (drift shows here; empty
  // for an average shorter than kBlocks steps)
  std::vector<double> induced_power_blocks_w;
  double ground_load_n = 0, climb_speed_m_s = 0, spread_sum_error = 0, dx_m = 0, dt_s = 0;
  json timing;
};

/// The rotor and lattice keys shared by the rotor cases; `h` holds the case's defaults on entry.
void read_rotor(ParamReader& p, const Common& c, HoverSetup& h) {
  h.airfoil_file =
      path_beside(c.file, p.text("airfoil", "../../data/airfoils/naca0015_sheldahl_klimas_1981.txt"));
  h.radius = p.number("radius_m", h.radius, 0.1, 50);
  h.chord = p.number("chord_m", h.chord, 0.01, 5);
  h.blades = p.integer("blades", h.blades, 1, 12);
  h.root_cutout = p.number("root_cutout_r", h.root_cutout, 0.0, 0.5);
  h.collective = p.number("collective_deg", h.collective * 180 / kPi, -10, 30) * kPi / 180;
  h.twist = p.number("twist_deg", h.twist * 180 / kPi, -30, 30) * kPi / 180;
  h.omega = p.number("rotor_rpm", h.omega * 60 / (2 * kPi), 10, 5000) * 2 * kPi / 60;
  h.radial = p.integer("disc_radial", h.radial, 2, 200);
  h.azimuthal = p.integer("disc_azimuthal", h.azimuthal, 8, 720);
  h.r_cells = p.integer("radius_cells", h.r_cells, 3, 200);
  h.width_r = p.number("width_r", h.width_r, 2.5, 50);
  h.above_r = p.number("above_r", h.above_r, 1.0, 50);
  h.u_wake = p.number("wake_speed_lattice", h.u_wake, 0.01, 0.2);
  h.tau = p.number("tau", h.tau, 0.5001, 2.0);
  h.sponge_cells = p.integer("sponge_cells", h.sponge_cells, 0, 64);
  h.sponge_strength = p.number("sponge_strength", h.sponge_strength, 0.0, 1.0);
  h.sponge_keeps_momentum = p.choice("sponge_target", h.sponge_keeps_momentum ? "momentum" : "far_field",
                                     {"far_field", "momentum"}) == "momentum";
  h.steps = p.integer("steps", h.steps, 10, 10000000);
  h.average = p.integer("average_steps", h.average, 1, 10000000);
  if (h.average >= h.steps) p.reject("average_steps", "must be smaller than steps");
}

actuator::RotorGeometry rotor_geometry(const HoverSetup& h, std::shared_ptr<const actuator::Polar> polar) {
  actuator::RotorGeometry geo;
  geo.radius_m = h.radius;
  geo.root_cutout_m = h.root_cutout * h.radius;
  geo.blades = h.blades;
  geo.stations = {{0.0, h.chord, 0.0}, {h.radius, h.chord, h.twist}};
  geo.airfoil = std::move(polar);
  return geo;
}

std::shared_ptr<const actuator::Polar> table_polar(const HoverSetup& h) {
  return std::make_shared<actuator::AirfoilTable>(actuator::load_airfoil_table(h.airfoil_file));
}

template <class L>
HoverResult simulate_hover(const HoverSetup& h, const Common& c, const std::string& label) {
  const actuator::AirProperties air{1.225, 1.789e-5, 340.3};
  actuator::BladeElementDisc disc(rotor_geometry(h, table_polar(h)), {h.radial, h.azimuthal});

  // Scaling: dx from the radius; dt so the fully developed wake (2 v_h) moves at u_wake lattice units.
  const double v_h_est = estimate_hover_inflow_m_s(disc, h.omega, h.collective, air);
  const double dx = h.radius / h.r_cells;
  const core::LatticeUnits units{dx, h.u_wake * dx / (2 * v_h_est), air.density_kg_m3};
  const double v_climb = h.climb_ratio * v_h_est;
  const bool ground = h.ground_z_r > 0;
  // With a ground the lattice ends 1.5 cells below it (its links then cut at q = ½, the robust case
  // of the interpolated bounce-back); without, `below_r` radii below the disc.
  const double below_cells = ground ? h.ground_z_r * h.r_cells + 1.5 : h.below_r * h.r_cells;
  const int nxy = int(std::lround(h.width_r * h.r_cells));
  const int nz = int(std::lround(h.above_r * h.r_cells + below_cells));
  lbm::SolverConfig cfg = base_config(c, {nxy, nxy, nz}, h.tau);
  cfg.faces.fill(lbm::FaceKind::FarField);  // u∞ = (0, 0, −V_c): in at the top, out at the bottom
  cfg.u_inf = {0, 0, -units.to_lattice_velocity(v_climb)};
  cfg.sponge_cells = h.sponge_cells;
  cfg.sponge_strength = h.sponge_strength;
  cfg.sponge_keeps_momentum = h.sponge_keeps_momentum;
  lbm::Solver<L> s(cfg);
  const double cxy = 0.5 * (nxy - 1), chub = below_cells;
  if (ground) s.set_ground(chub - h.ground_z_r * h.r_cells, {0, 0, 0});
  s.commit_geometry();
  s.initialize_uniform(1.0, cfg.u_inf);
  actuator::HubPose pose;
  pose.centre_m = Vec3(cxy, cxy, chub) * dx;
  actuator::LatticeRotor rotor(std::move(disc), units, air, std::nullopt);
  actuator::SourceSpreader spreader(s.grid());
  const auto sampler = actuator::lattice_sampler(s);

  // Box for the momentum balance (out of ground effect): 1.5 R around the axis, 1 R above and 2 R below.
  const int hb = int(std::lround(1.5 * h.r_cells));
  const int i0 = int(std::lround(cxy)) - hb, i1 = int(std::lround(cxy)) + hb;
  const int k0 = int(std::lround(chub - 2.0 * h.r_cells)), k1 = int(std::lround(chub + 1.0 * h.r_cells));
  const bool box = !ground && i0 >= 1 && i1 <= nxy - 2 && k0 >= 1 && k1 <= nz - 2;

  const auto t0 = Clock::now();
  core::Progress progress(label, double(h.steps), double(s.grid().n_cells));
  HoverResult r;
  double thrust_sum = 0, vi_sum = 0, flux_sum = 0, power_sum = 0, ground_sum = 0, theta_sum = 0, air_sum = 0;
  long n_avg = 0, n_flux = 0;
  double air_block[kBlocks] = {}, n_block[kBlocks] = {};
  double theta = h.collective;
  const auto& d = rotor.disc();
  double annulus = 0;  // Σ r over the radial points: the area weight of a ring of points
  for (int i = 0; i < d.grid().radial; ++i) annulus += d.radius_m(i);
  for (long n = 0; n < h.steps; ++n) {
    spreader.clear();
    const auto& st = rotor.update(sampler, pose, h.omega, {theta, 0, 0}, spreader, s.host_flags());
    spreader.apply(s);
    const double t_lat = spreader.spread_total()[2] + spreader.lost_total()[2];
    r.spread_sum_error =
        std::max(r.spread_sum_error, std::abs(-units.to_si_force(t_lat) - st.loads.thrust_n) /
                                         std::max(std::abs(st.loads.thrust_n), 1e-30));
    if (n >= h.steps - h.average) {
      thrust_sum += st.loads.thrust_n;
      power_sum += st.loads.power_w;
      air_sum += st.loads.air_power_w;
      const long b = (n - (h.steps - h.average)) * kBlocks / h.average;
      air_block[b] += st.loads.air_power_w, n_block[b] += 1;
      theta_sum += theta;
      // area-weighted mean of the induced velocity at the disc: −(u_z + V_c) in hub axes
      const auto u = sampler(rotor.sample_points(pose));
      double acc = 0;
      for (int j = 0; j < d.grid().azimuthal; ++j)
        for (int i = 0; i < d.grid().radial; ++i)
          acc += d.radius_m(i) * -(units.to_si_velocity(u[std::size_t(d.index(i, j))][2]) + v_climb);
      vi_sum += acc / (annulus * d.grid().azimuthal);
      ++n_avg;
      if ((h.steps - n) % 10 == 0) {
        if (box) flux_sum += box_momentum_flux_z(s.macroscopic_field(), s.grid(), i0, i1, i0, i1, k0, k1);
        if (ground) ground_sum += -units.to_si_force(s.ground_loads().force[2]);
        ++n_flux;
      }
    }
    if (h.trim_thrust_n > 0) theta += h.trim_gain * (1.0 - st.loads.thrust_n / h.trim_thrust_n);
    s.step();
    if (n % 100 == 0) progress.update(double(n), s.step_count());
  }
  progress.finish(double(h.steps), s.step_count());
  r.thrust_n = thrust_sum / n_avg;
  r.induced_velocity_m_s = vi_sum / n_avg;
  r.power_w = power_sum / n_avg;
  r.induced_power_w = air_sum / n_avg;
  if (h.average >= kBlocks)
    for (int b = 0; b < kBlocks; ++b) r.induced_power_blocks_w.push_back(air_block[b] / n_block[b]);
  r.collective_rad = theta_sum / n_avg;
  r.momentum_flux_thrust_n = box ? -units.to_si_force(flux_sum / std::max(n_flux, 1L)) : 0.0;
  r.ground_load_n = ground ? ground_sum / std::max(n_flux, 1L) : 0.0;
  r.climb_speed_m_s = v_climb;
  r.dx_m = dx;
  r.dt_s = units.dt_s;
  finish_timing(r.timing, s, t0);
  return r;
}
}  // namespace

/// Hover out of ground effect. Momentum theory (Glauert; Leishman 2006, §2.2): the induced velocity
/// at an actuator disc of area A carrying thrust T in axial climb at V_c is
///   v_i = −V_c/2 + √((V_c/2)² + T/(2ρA)),
/// the hover value v_h = √(T/2ρA) at V_c = 0. The disc-averaged (area-weighted) induced velocity of the
/// lattice is compared with it (issue 4: within 10 %), and the blade-element thrust with the momentum
/// flux through a box around the disc (issue 4: within 5 %; Newton's law for the control volume,
/// exact in steady state up to the viscous stress neglected on the box).
template <class L>
json rotor_hover(ParamReader& p, const Common& c) {
  HoverSetup h;
  read_rotor(p, c, h);
  h.below_r = p.number("below_r", 5.0, 3.0, 50);
  h.climb_ratio = p.number("climb_ratio", 0.0, 0.0, 2.0);
  p.finish();
  const HoverResult r = simulate_hover<L>(h, c, "rotor hover");
  const double area = kPi * h.radius * h.radius, rho = 1.225;
  const double vc = r.climb_speed_m_s;
  const double v_mt = -0.5 * vc + std::sqrt(0.25 * vc * vc + r.thrust_n / (2 * rho * area));
  json out = {{"passed", true},
              {"dx_m", r.dx_m},
              {"dt_s", r.dt_s},
              {"thrust_n", r.thrust_n},
              {"c_t", actuator::thrust_coefficient(r.thrust_n, rho, h.radius, h.omega)},
              {"power_w", r.power_w},
              {"induced_power_w", r.induced_power_w},
              {"induced_power_standard_error_w", batch_means_error(r.induced_power_blocks_w)},
              // the power given to the air over momentum theory's T (V_c + v_i) (κ, Leishman 2006, §3.3)
              {"induced_power_factor", r.induced_power_w / (r.thrust_n * (vc + v_mt))},
              {"induced_velocity_m_s", r.induced_velocity_m_s},
              {"momentum_theory_m_s", v_mt},
              {"climb_speed_m_s", vc},
              {"momentum_flux_thrust_n", r.momentum_flux_thrust_n},
              {"spread_sum_error", r.spread_sum_error}};
  metric(out, "induced_velocity", r.induced_velocity_m_s, v_mt, std::abs(r.induced_velocity_m_s / v_mt - 1),
         0.10, "momentum theory v_i = −V_c/2 + √((V_c/2)² + T/2ρA) (issue 4: within 10 %)");
  metric(out, "thrust_vs_momentum_flux", r.momentum_flux_thrust_n, r.thrust_n,
         std::abs(r.momentum_flux_thrust_n / r.thrust_n - 1), 0.05,
         "control-volume momentum balance around the disc (issue 4: within 5 %)");
  metric(out, "spread_forces_sum", r.spread_sum_error, 0.0, r.spread_sum_error, 1e-9,
         "cell forces sum to the blade-element load (exact up to round-off)");
  out.update(r.timing);
  return out;
}

/// Hover in ground effect at heights z/R, the collective trimmed to the thrust out of ground effect.
/// The induced power is the rotor's work rate on the air, P_i = Σ F·u over the disc points (∫ v dT in
/// hover; BladeElementDisc's air_power_w), and the criterion is on P_i,IGE/P_i,OGE at constant thrust.
/// The area-weighted mean inflow ratio v_IGE/v_OGE is reported beside it: the two agree only for a
/// uniform inflow, which the image model assumes and the lattice's disc does not have. References:
/// Cheeseman & Bennett (ARC R&M 3021, 1955), image method: v_IGE/v_OGE = 1 − (R/4z)², the same as
/// T_IGE/T_OGE = 1/(1 − (R/4z)²) at constant power; Hayden (J. AHS 21(4), 1976), fit to flight data:
/// P_IGE/P_OGE = 1/(0.9926 + 0.0379 (2R/z)²). Criteria (issue 4): within 5 % of Cheeseman–Bennett at
/// z/R ≥ 1, and the ratio increasing with height. The sponge in front of the faces keeps momentum
/// by default here (SolverConfig::sponge_keeps_momentum): one that relaxes towards the air at rest
/// drags the wall jet leaving through the side faces and the OGE wake through the bottom one, which
/// raised the ground's load to 1.2–1.4 T and moved the ratio at z/R = 1 by 2–4 points with the box.
template <class L>
json rotor_ground_effect(ParamReader& p, const Common& c) {
  HoverSetup h;
  h.sponge_keeps_momentum = true;  // the wall jet and the OGE wake cross the faces: no drag on them
  read_rotor(p, c, h);
  const std::vector<double> heights = p.numbers("heights_r", {0.5, 0.75, 1.0, 1.5, 2.0}, 0.3, 20.0);
  h.trim_gain = p.number("trim_gain", 1e-4, 1e-7, 1e-2);
  p.finish();
  json out = {{"passed", true}};
  const HoverResult oge = simulate_hover<L>(h, c, "hover OGE");
  out["oge"] = {{"thrust_n", oge.thrust_n},
                {"induced_velocity_m_s", oge.induced_velocity_m_s},
                {"power_w", oge.power_w},
                {"induced_power_w", oge.induced_power_w},
                {"induced_power_standard_error_w", batch_means_error(oge.induced_power_blocks_w)},
                {"induced_power_blocks_w", oge.induced_power_blocks_w},
                {"collective_deg", oge.collective_rad * 180 / kPi},
                // P_i over momentum theory's T v_h: 1 for uniform inflow, the image model's assumption
                {"induced_power_factor",
                 oge.induced_power_w /
                     (oge.thrust_n * std::sqrt(oge.thrust_n / (2 * 1.225 * kPi * h.radius * h.radius)))}};
  const double oge_rel_error = batch_means_error(oge.induced_power_blocks_w) / oge.induced_power_w;
  h.trim_thrust_n = oge.thrust_n;
  double previous = 0.0, worst = 0.0;
  bool monotone = true;
  json timing = oge.timing;
  for (double z : heights) {
    h.ground_z_r = z;
    const HoverResult r = simulate_hover<L>(h, c, core::fmt("hover IGE z/R {:.2f}", z));
    const double inflow_ratio = r.induced_velocity_m_s / oge.induced_velocity_m_s;
    const double power_ratio = r.induced_power_w / oge.induced_power_w;
    const double cb = 1.0 - 1.0 / (16.0 * z * z);
    const double hayden = 1.0 / (0.9926 + 0.0379 * 4.0 / (z * z));
    const double err_cb = std::abs(power_ratio / cb - 1);
    const double rel_error = batch_means_error(r.induced_power_blocks_w) / r.induced_power_w;
    out["table"].push_back(
        {{"z_over_r", z},
         {"inflow_ratio", inflow_ratio},
         {"induced_power_ratio", power_ratio},
         // batch-means standard error of the ratio, both runs' errors combined
         {"induced_power_ratio_standard_error", power_ratio * std::hypot(rel_error, oge_rel_error)},
         {"cheeseman_bennett", cb},
         {"hayden", hayden},
         {"induced_power_blocks_w", r.induced_power_blocks_w},
         {"thrust_ratio", r.thrust_n / oge.thrust_n},
         {"total_power_ratio", r.power_w / oge.power_w},
         {"collective_deg", r.collective_rad * 180 / kPi},
         {"ground_gauge_load_over_thrust", r.ground_load_n / r.thrust_n},
         {"error_vs_cheeseman_bennett", err_cb},
         {"error_vs_hayden", std::abs(power_ratio / hayden - 1)}});
    if (z >= 1.0) worst = std::max(worst, err_cb);
    if (previous > 0 && power_ratio <= previous) monotone = false;
    previous = power_ratio;
    timing["wall_time_s"] = timing["wall_time_s"].get<double>() + r.timing["wall_time_s"].get<double>();
  }
  metric(out, "cheeseman_bennett_z_ge_r", worst, 0.0, worst, 0.05,
         "Cheeseman & Bennett 1955, P_IGE/P_OGE = 1 − (R/4z)² at constant thrust, P the induced power Σ F·u "
         "(issue 4: within 5 % at z/R ≥ 1)");
  metric(out, "monotone_in_height", monotone ? 1.0 : 0.0, 1.0, monotone ? 0.0 : 1.0, 0.0,
         "the induced-power ratio increases with height: ground effect fades (issue 4)");
  out["wall_time_s"] = timing["wall_time_s"];
  return out;
}

namespace {

/// Uniform-inflow (Glauert) autorotation of the same blade-element rotor: at airspeed V with the disc
/// tilted back by α, the air reaches the disc at V (cos α, 0, sin α) in hub axes plus the induced
/// velocity −v_i along the shaft, v_i = T / (2ρA V′) with V′ = √((V cos α)² + (V sin α − v_i)²)
/// (Glauert 1926; Leishman 2006, §2.14); the teeter angles are solved as in the lattice; the rotor
/// speed is the root of the mean aerodynamic torque, found by the secant method.
struct GlauertAutorotation {
  double omega_rad_s = 0, thrust_n = 0, induced_m_s = 0;
  bool converged = false;
};

GlauertAutorotation glauert_autorotation(const actuator::BladeElementDisc& disc, double v, double alpha,
                                         double collective, double precone,
                                         const actuator::AirProperties& air, double omega_guess) {
  const double r = disc.geometry().radius_m, area = kPi * r * r;
  const Vec3 stream(v * std::cos(alpha), 0, v * std::sin(alpha));  // air at the hub, hub axes
  struct Eval {
    double q, t, vi;
  };
  auto at = [&](double omega) {
    double vi = 0.0, t = 0.0, q = 0.0;
    actuator::FlapState flap;
    for (int it = 0; it < 60; ++it) {
      const std::vector<Vec3> u(std::size_t(disc.point_count()), stream - Vec3(0, 0, vi));
      const auto sol = actuator::solve_teeter(disc, u, omega, {collective, 0, 0}, precone, flap, air);
      flap = sol.flap;
      t = sol.loads.thrust_n;
      q = sol.loads.aero_torque_n_m;
      const double vp = std::hypot(stream.x(), stream.z() - vi);
      vi = 0.5 * vi + 0.5 * t / (2 * air.density_kg_m3 * area * std::max(vp, 1e-6));
    }
    return Eval{q, t, vi};
  };
  GlauertAutorotation g;
  double w0 = omega_guess, w1 = 1.1 * omega_guess;
  Eval e0 = at(w0), e1 = at(w1);
  for (int it = 0; it < 40; ++it) {
    if (std::abs(e1.q - e0.q) < 1e-14) break;
    const double w2 = std::clamp(w1 - e1.q * (w1 - w0) / (e1.q - e0.q), 0.3 * omega_guess, 3.0 * omega_guess);
    w0 = w1, e0 = e1;
    w1 = w2, e1 = at(w1);
    if (std::abs(w1 - w0) < 1e-7 * w1) {
      g.converged = true;
      break;
    }
  }
  g.omega_rad_s = w1;
  g.thrust_n = e1.t;
  g.induced_m_s = e1.vi;
  return g;
}

}  // namespace

/// Autorotation: a teetering rotor with its disc tilted back in a uniform stream, its speed free
/// (I dΩ/dt = Q_aero, no drive or friction), settles where the mean aerodynamic torque vanishes.
/// Criterion (issue 4): the rotor speed becomes steady, i.e. Q_aero → 0; its speed and thrust are
/// compared with the uniform-inflow (Glauert) solution of the same rotor and the difference reported.
template <class L>
json rotor_autorotation(ParamReader& p, const Common& c) {
  HoverSetup h;
  h.collective = 2.0 * kPi / 180;
  h.omega = 300 * 2 * kPi / 60;  // start: about the pre-rotation speed
  h.above_r = 2.5;
  h.steps = 12000;
  h.average = 2000;
  read_rotor(p, c, h);
  const double v = p.number("airspeed_m_s", 25.0, 1.0, 150.0);
  const double alpha = p.number("disc_tilt_deg", 10.0, 0.0, 45.0) * kPi / 180;
  const double precone = p.number("precone_deg", 2.0, 0.0, 10.0) * kPi / 180;
  const double inertia = p.number("rotor_inertia_kg_m2", 60.0, 0.1, 1e6);
  const double u_lat = p.number("far_field_lattice", 0.08, 0.01, 0.15);
  const double ahead_r = p.number("ahead_r", 3.0, 1.5, 50), behind_r = p.number("behind_r", 5.0, 1.5, 50);
  const double below_r = p.number("below_r", 2.5, 1.0, 50);
  const long ramp = p.integer("start_ramp_steps", 400, 0, 1000000);
  const std::string p_tangential = p.choice("tangential_faces", "far_field", {"far_field", "equilibrium"});
  p.finish();
  const actuator::AirProperties air{1.225, 1.789e-5, 340.3};
  actuator::BladeElementDisc disc(rotor_geometry(h, table_polar(h)), {h.radial, h.azimuthal});
  const GlauertAutorotation ref = glauert_autorotation(disc, v, alpha, h.collective, precone, air, h.omega);

  const double dx = h.radius / h.r_cells;
  const core::LatticeUnits units{dx, u_lat * dx / v, air.density_kg_m3};
  const int nx = int(std::lround((ahead_r + behind_r) * h.r_cells));
  const int ny = int(std::lround(h.width_r * h.r_cells));
  const int nz = int(std::lround((h.above_r + below_r) * h.r_cells));
  lbm::SolverConfig cfg = base_config(c, {nx, ny, nz}, h.tau);
  cfg.faces.fill(lbm::FaceKind::FarField);
  const std::string tangential = p_tangential;
  if (tangential == "equilibrium")
    for (int f = 2; f < 6; ++f) cfg.faces[std::size_t(f)] = lbm::FaceKind::Equilibrium;
  cfg.u_inf = {-u_lat, 0, 0};  // the aircraft flies along +x
  cfg.sponge_cells = h.sponge_cells;
  cfg.sponge_strength = h.sponge_strength;
  cfg.sponge_keeps_momentum = h.sponge_keeps_momentum;
  lbm::Solver<L> s(cfg);
  s.commit_geometry();
  s.initialize_uniform(1.0, cfg.u_inf);
  actuator::HubPose pose;
  pose.centre_m = Vec3(behind_r * h.r_cells, 0.5 * (ny - 1), below_r * h.r_cells) * dx;
  pose.hub_to_world = core::axis_angle(Vec3::UnitY(), -alpha);  // nose-up rotation: disc tilted back
  actuator::LatticeRotor rotor(std::move(disc), units, air, precone);
  actuator::SourceSpreader spreader(s.grid());
  const auto sampler = actuator::lattice_sampler(s);

  const auto t0 = Clock::now();
  core::Progress progress("rotor autorotation", double(h.steps), double(s.grid().n_cells));
  double omega = h.omega, omega_sum = 0, thrust_sum = 0, torque_sum = 0, omega_start = 0, profile_sum = 0;
  long n_avg = 0;
  json history = json::array();  // (t_s, rotor_rpm, thrust_n) every 200 steps
  for (long n = 0; n < h.steps; ++n) {
    spreader.clear();
    const auto& st = rotor.update(sampler, pose, omega, {h.collective, 0, 0}, spreader, s.host_flags());
    spreader.apply(s, ramp > 0 ? std::min(1.0, double(n + 1) / double(ramp)) : 1.0);
    if (n == h.steps - h.average) omega_start = omega;
    if (n >= h.steps - h.average) {
      omega_sum += omega, thrust_sum += st.loads.thrust_n, torque_sum += st.loads.aero_torque_n_m;
      profile_sum += st.loads.profile_torque_n_m;
      ++n_avg;
    }
    if (n % 200 == 0) history.push_back({n * units.dt_s, omega * 60 / (2 * kPi), st.loads.thrust_n});
    omega += units.dt_s * st.loads.aero_torque_n_m / inertia;  // explicit: the LBM step is ~1 ms
    s.step();
    if (n % 100 == 0) progress.update(double(n), s.step_count());
  }
  progress.finish(double(h.steps), s.step_count());
  const double w = omega_sum / n_avg, t = thrust_sum / n_avg, q = torque_sum / n_avg;
  const double q_profile = profile_sum / n_avg;
  const double drift = std::abs(omega - omega_start) / w;
  const double imbalance = std::abs(q) / std::max(std::abs(q_profile), 1e-30);
  const auto& f = rotor.state().flap;
  json out = {{"passed", true},
              {"dx_m", dx},
              {"dt_s", units.dt_s},
              {"rotor_rpm", w * 60 / (2 * kPi)},
              {"thrust_n", t},
              {"mean_aero_torque_n_m", q},
              {"teeter_a1_deg", f.a1_rad * 180 / kPi},
              {"teeter_b1_deg", f.b1_rad * 180 / kPi},
              {"glauert",
               {{"converged", ref.converged},
                {"rotor_rpm", ref.omega_rad_s * 60 / (2 * kPi)},
                {"thrust_n", ref.thrust_n},
                {"induced_velocity_m_s", ref.induced_m_s}}},
              {"rotor_speed_vs_glauert", w / ref.omega_rad_s - 1},
              {"thrust_vs_glauert", t / ref.thrust_n - 1},
              {"history_t_s_rpm_thrust_n", history}};
  out["rotor_speed_drift"] = drift;
  out["mean_profile_torque_n_m"] = q_profile;
  metric(out, "torque_balance", imbalance, 0.0, imbalance, 0.02,
         "autorotation: mean aerodynamic torque over the window ≤ 2 % of the profile-drag torque it balances "
         "(issue 4: Q_aero → 0; the flow is unsteady, so the window must span its slow oscillation)");
  finish_timing(out, s, t0);
  return out;
}

/// Spin-up and run-down in still air at flat pitch (zero thrust) with a constant profile drag δ0:
/// the drive takes the rotor to its limit speed (criterion: within the 1 % governor band), then the
/// clutch is released and the rotor decelerates under its profile torque alone,
///   Q = −N_b c δ0 ρ Ω² (R⁴ − r0⁴) / 8   ⇒   Ω(t) = Ω0 / (1 + K Ω0 t),  K = N_b c δ0 ρ (R⁴ − r0⁴) / (8 I)
/// (blade-element profile torque, Johnson 1980 §2.6). Criterion (issue 4): within 2 % over the run-down;
/// what the lattice adds is the swirl the drag itself sets up, which lowers the torque slightly.
template <class L>
json rotor_spin(ParamReader& p, const Common& c) {
  HoverSetup h;
  h.collective = 0.0;
  h.omega = 10 * 2 * kPi / 60;
  h.above_r = 2.5;
  h.steps = 6000;
  h.average = 1;
  read_rotor(p, c, h);
  const double delta0 = p.number("profile_drag", 0.01, 1e-4, 0.1);
  const double inertia = p.number("rotor_inertia_kg_m2", 50.0, 0.1, 1e6);
  actuator::RotorSpeedModel model;
  model.inertia_kg_m2 = inertia;
  model.drive.max_torque_n_m = p.number("drive_torque_n_m", 400, 1, 1e5);
  model.drive.max_power_w = p.number("drive_power_w", 15000, 1, 1e7);
  model.drive.limit_speed_rad_s = p.number("drive_limit_rpm", 200, 10, 1000) * 2 * kPi / 60;
  const double release_s = p.number("release_time_s", 4.0, 0.1, 1e4);
  const double scale = p.number("speed_scale_m_s", 20.0, 1.0, 300.0);  // maps to 0.1 lattice: sets dt
  const double below_r = p.number("below_r", 2.5, 1.0, 50);
  p.finish();
  model.validate("params");
  actuator::AnalyticPolarParams ap;
  ap.delta0 = delta0, ap.delta1 = 0, ap.delta2 = 0;
  const actuator::AirProperties air{1.225, 1.789e-5, 340.3};
  actuator::BladeElementDisc disc(rotor_geometry(h, std::make_shared<actuator::AnalyticPolar>(ap)),
                                  {h.radial, h.azimuthal});
  const double dx = h.radius / h.r_cells;
  const core::LatticeUnits units{dx, 0.1 * dx / scale, air.density_kg_m3};
  const int nxy = int(std::lround(h.width_r * h.r_cells));
  const int nz = int(std::lround((h.above_r + below_r) * h.r_cells));
  lbm::SolverConfig cfg = base_config(c, {nxy, nxy, nz}, h.tau);
  cfg.faces.fill(lbm::FaceKind::FarField);
  cfg.sponge_cells = h.sponge_cells;
  cfg.sponge_strength = h.sponge_strength;
  cfg.sponge_keeps_momentum = h.sponge_keeps_momentum;
  lbm::Solver<L> s(cfg);
  s.commit_geometry();
  s.initialize_uniform(1.0, {0, 0, 0});
  actuator::HubPose pose;
  pose.centre_m = Vec3(0.5 * (nxy - 1), 0.5 * (nxy - 1), below_r * h.r_cells) * dx;
  actuator::LatticeRotor rotor(std::move(disc), units, air, std::nullopt);
  actuator::SourceSpreader spreader(s.grid());
  const auto sampler = actuator::lattice_sampler(s);
  const double r4 = std::pow(h.radius, 4) - std::pow(h.root_cutout * h.radius, 4);
  const double k = h.blades * h.chord * delta0 * air.density_kg_m3 * r4 / (8 * inertia);

  const auto t0 = Clock::now();
  core::Progress progress("rotor spin-up/run-down", double(h.steps), double(s.grid().n_cells));
  double omega = h.omega, omega_release = 0, worst = 0;
  long n_release = -1;
  for (long n = 0; n < h.steps; ++n) {
    const double time = n * units.dt_s;
    const bool engaged = time < release_s;
    if (!engaged && n_release < 0) n_release = n, omega_release = omega;
    if (n_release >= 0) {
      const double exact = omega_release / (1 + k * omega_release * (n - n_release) * units.dt_s);
      worst = std::max(worst, std::abs(omega / exact - 1));
    }
    spreader.clear();
    const auto& st = rotor.update(sampler, pose, omega, {h.collective, 0, 0}, spreader, s.host_flags());
    spreader.apply(s);
    omega += units.dt_s * model.acceleration(omega, st.loads.aero_torque_n_m, engaged);
    s.step();
    if (n % 100 == 0) progress.update(double(n), s.step_count());
  }
  progress.finish(double(h.steps), s.step_count());
  const double limit = model.drive.limit_speed_rad_s;
  const double spin_err = std::abs(omega_release / limit - 1);
  json out = {{"passed", true},
              {"dx_m", dx},
              {"dt_s", units.dt_s},
              {"speed_at_release_rpm", omega_release * 60 / (2 * kPi)},
              {"final_rpm", omega * 60 / (2 * kPi)},
              {"run_down_s", (h.steps - n_release) * units.dt_s}};
  if (n_release < 0) p.reject("release_time_s", "must come before the end of the run (steps × dt)");
  metric(out, "spin_up_to_limit", omega_release, limit, spin_err, 0.01,
         "the drive's limit speed, held within its 1 % governor band (issue 4)");
  metric(out, "run_down_vs_profile_torque", worst, 0.0, worst, 0.02,
         "Ω0/(1 + KΩ0 t) from the blade-element profile torque (issue 4: within 2 %)");
  finish_timing(out, s, t0);
  return out;
}

template json rotor_hover<lbm::D3Q19>(ParamReader&, const Common&);
template json rotor_hover<lbm::D3Q27>(ParamReader&, const Common&);
template json rotor_ground_effect<lbm::D3Q19>(ParamReader&, const Common&);
template json rotor_ground_effect<lbm::D3Q27>(ParamReader&, const Common&);
template json rotor_autorotation<lbm::D3Q19>(ParamReader&, const Common&);
template json rotor_autorotation<lbm::D3Q27>(ParamReader&, const Common&);
template json rotor_spin<lbm::D3Q19>(ParamReader&, const Common&);
template json rotor_spin<lbm::D3Q27>(ParamReader&, const Common&);

}  // namespace gyro::scenarios
