#include "scenarios/ground_cases.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/format.hpp"
#include "lbm/bodies.hpp"

namespace gyro::scenarios {

using nlohmann::json;

namespace {

/// A column 1×1×nz with the ground at z_g (at rest) and a lid at the top (solid layer nz − 1, its
/// half-way wall at nz − 1.5) moving at u_lid, driven by a body force g along x. Returns u_x at
/// every fluid cell after the flow is steady.
template <class L>
std::vector<double> channel(const Common& c, int nz, double z_g, double tau, double u_lid, double g,
                            long max_steps, bool& steady) {
  lbm::Solver<L> s(base_config(c, {1, 1, nz}, tau));
  s.set_solid(0, 0, nz - 1, 2);
  s.set_wall_motion(2, {u_lid, 0, 0});
  s.set_ground(z_g, {0, 0, 0});
  s.commit_geometry();
  s.set_uniform_force({g, 0, 0});
  const core::Index mid = (s.ground_layers() + nz - 1) / 2;
  steady = run_until_steady(
      s, [&] { return double(s.macroscopic({mid})[0].ux); }, 500, 1e-10, max_steps, "");
  std::vector<core::Index> cells;
  for (int k = s.ground_layers(); k < nz - 1; ++k) cells.push_back(k);
  std::vector<double> u;
  for (const auto& m : s.macroscopic(cells)) u.push_back(m.ux);
  return u;
}

}  // namespace

/// Couette: u = U (z − z_g)/(z_t − z_g) with z_t = nz − 1.5. Interpolated bounce-back is exact for a
/// linear profile (the interpolation is linear), so the error left is float32 round-off and the
/// residual of the transient; its order of convergence cannot be measured on it. The order is
/// measured on force-driven Poiseuille flow u = g/(2ν)(z − z_g)(z_t − z) between the same walls on
/// three grids at fixed τ: linear Bouzidi interpolation is second order (Bouzidi et al. 2001).
template <class L>
json ground_couette(ParamReader& p, const Common& c) {
  const std::vector<double> fractions = p.numbers("fractions", {0.1, 0.3, 0.5, 0.7, 0.9}, 0.0, 0.999);
  const int width = p.integer("width", 16, 4, 1024);
  const double tau = p.number("tau", 0.8, 0.5001, 5.0);
  const double u_wall = p.number("u_wall", 0.05, 1e-5, 0.2);
  const std::vector<double> grids = p.numbers("poiseuille_widths", {8, 16, 32}, 4, 1024);
  const double fraction_p = p.number("poiseuille_fraction", 0.3, 0.0, 0.999);
  const double u_max = p.number("poiseuille_u_max", 0.02, 1e-5, 0.1);
  const long max_steps = p.integer("max_steps", 400000, 100, 100000000);
  p.finish();
  if (grids.size() != 3) p.reject("poiseuille_widths", "must list three grids");
  const auto t0 = Clock::now();
  json out = {{"passed", true}};
  bool all_steady = true;

  double worst = 0.0;
  for (double frac : fractions) {
    const double z_g = 1.0 + frac;  // two ground layers, the plane frac above the second one's centre
    const int nz = width + 3;
    const double z_t = nz - 1.5;
    bool steady = false;
    const auto u = channel<L>(c, nz, z_g, tau, u_wall, 0.0, max_steps, steady);
    all_steady = all_steady && steady;
    double e2 = 0;
    for (std::size_t m = 0; m < u.size(); ++m) {
      const double z = 2.0 + double(m), exact = u_wall * (z - z_g) / (z_t - z_g);
      e2 += (u[m] - exact) * (u[m] - exact);
    }
    const double l2 = std::sqrt(e2 / double(u.size())) / u_wall;
    out["couette_l2_by_fraction"][core::fmt("{:.2f}", frac)] = l2;
    worst = std::max(worst, l2);
  }
  metric(out, "couette_l2_worst", worst, 0.0, worst, 0.01,
         "analytic linear profile between the ground plane and the lid (issue 3: ≤ 1 % of U)");

  const double nu = (tau - 0.5) / 3.0;
  std::vector<double> errors;
  for (double w : grids) {
    const double z_g = 1.0 + fraction_p;
    const int nz = int(w) + 3;
    const double z_t = nz - 1.5, h = z_t - z_g;
    const double g = 8.0 * nu * u_max / (h * h);
    bool steady = false;
    const auto u = channel<L>(c, nz, z_g, tau, 0.0, g, max_steps, steady);
    all_steady = all_steady && steady;
    double e2 = 0, a2 = 0;
    for (std::size_t m = 0; m < u.size(); ++m) {
      const double z = 2.0 + double(m), exact = g / (2 * nu) * (z - z_g) * (z_t - z);
      e2 += (u[m] - exact) * (u[m] - exact), a2 += exact * exact;
    }
    errors.push_back(std::sqrt(e2 / a2));
  }
  out["poiseuille_l2"] = errors;
  const double order = std::log(errors[0] / errors[2]) / std::log(grids[2] / grids[0]);
  out["poiseuille_order_pairs"] = {std::log(errors[0] / errors[1]) / std::log(grids[1] / grids[0]),
                                   std::log(errors[1] / errors[2]) / std::log(grids[2] / grids[1])};
  metric(out, "poiseuille_order", order, 2.0, std::abs(order - 2.0), 0.5,
         "second order of linear interpolated bounce-back (Bouzidi, Firdaouss & Lallemand 2001)");
  out["converged"] = all_steady;
  out["grid"] = {1, 1, width + 3};
  out["wall_time_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

/// The lattice moves with the aircraft; with no wind the air is at rest in the ground frame, so the
/// far field blows at u∞ = −V and the ground slides at −V under it: the exact solution is uniform
/// flow u = u∞ everywhere, with no boundary layer on the ground.
template <class L>
json ground_frame(ParamReader& p, const Common& c) {
  const int nx = p.integer("nx", 48, 8, 1024), ny = p.integer("ny", 24, 4, 1024),
            nz = p.integer("nz", 24, 6, 1024);
  const double speed = p.number("speed", 0.05, 1e-4, 0.15);
  const double z_g = p.number("ground_z", 2.3, 0.0, 1e6);
  const double tau = p.number("tau", 0.56, 0.5001, 5.0);
  const long steps = p.integer("steps", 2000, 1, 100000000);
  p.finish();
  if (z_g >= nz - 3)
    p.reject("ground_z", core::fmt("{} leaves no flow above it; allowed below {}", z_g, nz - 3));
  lbm::SolverConfig cfg = base_config(c, {nx, ny, nz}, tau);
  cfg.faces.fill(lbm::FaceKind::FarField);
  cfg.u_inf = {-speed, 0, 0};
  lbm::Solver<L> s(cfg);
  s.set_ground(z_g, {-speed, 0, 0});
  s.commit_geometry();
  s.initialize_uniform(1.0, {-speed, 0, 0});
  const auto t0 = Clock::now();
  core::Progress progress("ground_frame", double(steps), double(s.grid().n_cells));
  for (long n = 0; n < steps; n += 100) {
    s.run(std::min(100L, steps - n));
    progress.update(double(s.step_count()), s.step_count());
  }
  progress.finish(double(s.step_count()), s.step_count());
  const double worst = max_velocity_deviation(s, {-speed, 0, 0}, false) / speed;
  json out = {{"passed", true}};
  metric(out, "max_deviation", worst, 0.0, worst, 1e-3,
         "uniform flow u = u∞ (air at rest over the ground; issue 3: max |u − u∞| ≤ 1e-3 |u∞|)");
  finish_timing(out, s, t0);
  return out;
}

/// The aircraft accelerates: u∞(t) = −V_cg(t) ramps linearly from 0 to u_final, and the frame's
/// fictitious force −ρ a_cg = ρ du∞/dt acts on every cell. In an inertial frame the air stays at rest,
/// so in the aircraft frame the whole interior (every cell but the far-field face cells) must follow
/// u∞(t).
template <class L>
json accelerating_frame(ParamReader& p, const Common& c) {
  const int nx = p.integer("nx", 32, 8, 1024), ny = p.integer("ny", 16, 4, 1024),
            nz = p.integer("nz", 16, 4, 1024);
  const double u_final = p.number("u_final", 0.08, 1e-4, 0.15);
  const long ramp = p.integer("ramp_steps", 2000, 1, 100000000);
  const long hold = p.integer("hold_steps", 500, 0, 100000000);
  const double tau = p.number("tau", 0.6, 0.5001, 5.0);
  p.finish();
  lbm::SolverConfig cfg = base_config(c, {nx, ny, nz}, tau);
  cfg.faces.fill(lbm::FaceKind::FarField);
  lbm::Solver<L> s(cfg);
  const auto t0 = Clock::now();
  const double du = u_final / double(ramp);  // per step
  double worst = 0.0;
  for (long n = 0; n < ramp + hold; ++n) {
    const bool ramping = n < ramp;
    // far field at the end of this step; a_cg = −du∞/dt
    const double u_inf = std::min(double(n + 1), double(ramp)) * du;
    s.set_frame({u_inf, 0, 0}, {ramping ? -du : 0.0, 0, 0});
    s.step();
    if ((n + 1) % 100 == 0 || n + 1 == ramp + hold) {
      // Guo's velocity includes half the force of the step: u = u∞ + ½ du while ramping; the
      // far-field face cells themselves are left out
      const double expect = u_inf + (ramping ? 0.5 * du : 0.0);
      worst = std::max(worst, max_velocity_deviation(s, {expect, 0, 0}, true) / u_final);
    }
  }
  json out = {{"passed", true}};
  metric(out, "max_deviation", worst, 0.0, worst, 1e-3,
         "u = u∞(t) everywhere (air at rest in the inertial frame; issue 3: within 1e-3 of the final speed)");
  finish_timing(out, s, t0);
  return out;
}

/// A sphere in cross flow over the ground (no wind: the ground slides with the far field), then the
/// aircraft climbs: the ground falls by `drop` cells at `rate` cells per step. Each layer the ground
/// uncovers is refilled from the fluid above; the mass that refill adds beyond the refilled cells'
/// own mass is the budget error. The sphere's drag must not jump as the ground crosses cell centres.
template <class L>
json rising_ground(ParamReader& p, const Common& c) {
  const int d = p.integer("diameter_cells", 8, 4, 64);
  const double speed = p.number("speed", 0.05, 1e-3, 0.15);
  const double re = p.number("reynolds", 20.0, 1.0, 500.0);
  const double z0 = p.number("ground_z", 12.3, 0.0, 1e6);
  const double drop = p.number("drop_cells", 10.0, 0.0, 1e6);
  const double rate = p.number("rate", 0.01, 1e-5, 0.5);
  const long settle = p.integer("settle_steps", 1500, 0, 100000000);
  p.finish();
  const int nx = 8 * d, ny = 4 * d, nz = int(std::ceil(z0)) + 3 * d;
  const double tau = 3.0 * speed * d / re + 0.5;
  lbm::SolverConfig cfg = base_config(c, {nx, ny, nz}, tau);
  cfg.faces.fill(lbm::FaceKind::FarField);
  cfg.u_inf = {speed, 0, 0};
  lbm::Solver<L> s(cfg);
  const double zc = z0 + 1.5 * d;
  lbm::voxelize(s, lbm::SphereShape{{2.5 * d, 0.5 * (ny - 1), zc}, 0.5 * d}, 1);
  s.set_ground(z0, {speed, 0, 0});
  s.commit_geometry();
  s.initialize_uniform(1.0, {speed, 0, 0});
  const auto t0 = Clock::now();
  s.run(settle);
  const double mass0 = s.total_mass();
  const auto budget0 = s.ground_mass_budget();  // the ground's first placement is not part of the fall
  const long fall = long(std::ceil(drop / rate));
  core::Progress progress("rising_ground", double(fall), double(s.grid().n_cells));
  double last = s.body_loads(1).force[0], worst_jump = 0.0, mean = 0.0;
  for (long n = 1; n <= fall; ++n) {
    s.set_ground(z0 - std::min(drop, double(n) * rate), {speed, 0, 0});
    s.step();
    const double drag = s.body_loads(1).force[0];
    worst_jump = std::max(worst_jump, std::abs(drag - last) / std::abs(last));
    mean += drag / double(fall);
    last = drag;
    if (n % 100 == 0) progress.update(double(n), s.step_count());
  }
  progress.finish(double(fall), s.step_count());
  auto budget = s.ground_mass_budget();
  budget.measured -= budget0.measured, budget.expected -= budget0.expected;
  const double unaccounted = std::abs(budget.measured - budget.expected) / mass0;
  const double area = std::numbers::pi * d * d / 4.0;
  json out = {{"passed", true},
              {"tau", tau},
              {"mass_refilled_minus_covered", budget.expected},
              {"mass_change_at_layer_changes", budget.measured},
              {"domain_mass_before_fall", mass0},
              {"domain_mass_after_fall", s.total_mass()},
              {"mean_drag_coefficient", mean / (0.5 * speed * speed * area)}};
  metric(out, "mass_budget_error", unaccounted, 0.0, unaccounted, 1e-3,
         "mass created or lost by the ground's layer changes beyond the refilled cells' own mass "
         "(issue 3: ≤ 1e-3 of the domain mass)");
  metric(out, "drag_max_step_jump", worst_jump, 0.0, worst_jump, 0.01,
         "drag change between consecutive steps (issue 3: no jump above 1 %)");
  finish_timing(out, s, t0);
  return out;
}

/// A round jet of radius b and speed W enters through a nozzle in the top face (an Equilibrium face:
/// a reservoir at ρ∞ and rest around the nozzle) and impinges on the ground; it leaves through the
/// side faces (pressure outlets at ρ∞). The ground load by momentum exchange, p − p∞ integrated over
/// the ground, is checked against the z-momentum flux into a control box measured in the flow: its
/// top a plane 3 cells under the top face, its sides planes 2 cells inside the side faces, the
/// Navier–Stokes flux p − p∞ + ρ u u − μ (∇u + ∇uᵀ) summed over them. That box flux is not the
/// nozzle's ρ W² π b²: the reservoir face holds the top at rest, and the entrained flow running
/// inwards under it lowers the pressure there (a confined jet's suction); both are reported.
template <class L>
json ground_stagnation(ParamReader& p, const Common& c) {
  const int nxy = p.integer("width", 64, 16, 1024), nz = p.integer("height", 28, 8, 1024);
  const double b = p.number("jet_radius", 6.0, 2.0, 1e3);
  const double w = p.number("speed", 0.05, 1e-3, 0.15);
  const double z_g = p.number("ground_z", 2.5, 0.0, 1e6);
  const double tau = p.number("tau", 0.52, 0.5001, 5.0);
  const long max_steps = p.integer("max_steps", 20000, 100, 100000000);
  p.finish();
  if (2.0 * b + 4.0 > nxy)
    p.reject("jet_radius",
             core::fmt("the nozzle (2 × {}) must fit in the width {} with 2 cells either side", b, nxy));
  if (z_g + 4.0 > nz)
    p.reject("ground_z", core::fmt("must lie at least 4 cells below the top of the domain (height {})", nz));
  lbm::SolverConfig cfg = base_config(c, {nxy, nxy, nz}, tau);
  cfg.faces.fill(lbm::FaceKind::Outflow);
  cfg.faces[5] = lbm::FaceKind::Equilibrium;
  lbm::Solver<L> s(cfg);
  s.set_ground(z_g, {0, 0, 0});
  s.commit_geometry();
  const double cx = 0.5 * (nxy - 1);
  double flux = 0.0;  // Σ ρ∞ u_z² over the nozzle's face cells (cell area 1)
  s.set_inflow_profile(5, [&](int i, int j, int) {
    const double r = std::hypot(i - cx, j - cx);
    // top hat with a one-cell linear edge, so the jet's area is π b² to first order
    const double shape = std::clamp(b + 0.5 - r, 0.0, 1.0);
    flux += cfg.rho_inf * (w * shape) * (w * shape);
    return std::array<double, 3>{0, 0, -w * shape};
  });
  const auto t0 = Clock::now();
  const bool steady = run_until_steady(
      s, [&] { return s.ground_loads().force[2]; }, 250, 1e-5, max_steps, "ground_stagnation");
  const auto loads = s.ground_loads();
  const double load = -loads.force[2];  // the jet pushes the ground down
  double peak = 0.0;
  for (float v : loads.pressure) peak = std::max(peak, double(v));

  // the control box [lo, hi]² × [z_g, kp], cell-centred planes, trapezoid weights at its edges
  const auto field = s.macroscopic_field();
  auto at = [&](int i, int j, int k) -> const lbm::Macro& {
    return field[std::size_t(i) + std::size_t(nxy) * (std::size_t(j) + std::size_t(nxy) * std::size_t(k))];
  };
  const double mu = cfg.rho_inf * (tau - 0.5) / 3.0, p_inf = cfg.rho_inf / 3.0;
  const int lo = 2, hi = nxy - 3, kp = nz - 4, k0 = int(std::floor(z_g)) + 1;
  auto edge = [&](int a) { return (a == lo || a == hi) ? 0.5 : 1.0; };
  double box_load = 0.0, top_in = 0.0, top_pressure = 0.0;
  for (int j = lo; j <= hi; ++j)
    for (int i = lo; i <= hi; ++i) {
      const double wt = edge(i) * edge(j);
      box_load += wt * double(loads.pressure[std::size_t(i + nxy * j)]);
      const auto& m = at(i, j, kp);
      const double dwdz = 0.5 * (double(at(i, j, kp + 1).uz) - double(at(i, j, kp - 1).uz));
      top_pressure += wt * (double(m.rho) / 3.0 - p_inf);
      // downward momentum brought in through the top: pressure, convection, viscous normal stress
      top_in += wt * (double(m.rho) / 3.0 - p_inf + double(m.rho) * m.uz * m.uz - 2.0 * mu * dwdz);
    }
  double side_out = 0.0;  // downward momentum carried out through the four sides
  for (int axis = 0; axis < 2; ++axis)
    for (int at_c = lo; at_c <= hi; at_c += hi - lo) {
      const double n = at_c == lo ? -1.0 : 1.0;  // the outward normal along the axis
      for (int t = lo; t <= hi; ++t) {
        auto cell = [&](int along, int k) -> const lbm::Macro& {
          return axis == 0 ? at(along, t, k) : at(t, along, k);
        };
        auto normal = [&](const lbm::Macro& m) { return double(axis == 0 ? m.ux : m.uy); };
        double column = 0.0;
        for (int k = k0; k <= kp; ++k) {
          // the cell's share of [z_g, kp]: the first reaches down to the wall, the last is half
          const double dz = k == k0 ? k0 + 0.5 - z_g : (k == kp ? 0.5 : 1.0);
          const auto& m = cell(at_c, k);
          const double dwdn = 0.5 * (double(cell(at_c + 1, k).uz) - double(cell(at_c - 1, k).uz));
          column += dz * (-double(m.rho) * m.uz * normal(m) + mu * dwdn);
        }
        // μ ∂u_n/∂z integrates exactly to μ (u_n(kp) − u_n(wall)), the wall's u_n being 0
        column += mu * normal(cell(at_c, kp));
        side_out += edge(t) * n * column;
      }
    }
  const double box_flux = top_in - side_out;
  const double err = std::abs(box_load - box_flux) / box_flux;
  json out = {{"passed", true},
              {"converged", steady},
              {"nozzle_momentum_flux", flux},
              {"ground_load", load},
              {"box_ground_load", box_load},
              {"box_momentum_flux", box_flux},
              {"box_top_in", top_in},
              {"box_top_pressure_part", top_pressure},
              {"box_sides_out", side_out},
              {"ground_load_over_nozzle_flux", load / flux},
              {"peak_pressure_over_dynamic", peak / (0.5 * cfg.rho_inf * w * w)},
              {"reynolds", w * 2 * b / ((tau - 0.5) / 3.0)}};
  metric(out, "load_vs_momentum_flux", box_load, box_flux, err, 0.03,
         "momentum balance: ground pressure integral = z-momentum flux into the box over it (issue 3: "
         "within 3 %)");
  finish_timing(out, s, t0);
  return out;
}

#define GYRO_GROUND_CASES(L)                                        \
  template json ground_couette<L>(ParamReader&, const Common&);     \
  template json ground_frame<L>(ParamReader&, const Common&);       \
  template json accelerating_frame<L>(ParamReader&, const Common&); \
  template json rising_ground<L>(ParamReader&, const Common&);      \
  template json ground_stagnation<L>(ParamReader&, const Common&);
GYRO_GROUND_CASES(lbm::D3Q19)
GYRO_GROUND_CASES(lbm::D3Q27)
#undef GYRO_GROUND_CASES

}  // namespace gyro::scenarios
