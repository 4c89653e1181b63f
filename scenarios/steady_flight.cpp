#include "scenarios/steady_flight.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "actuator/lattice_rotor.hpp"
#include "core/atmosphere.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/log.hpp"
#include "lbm/bodies.hpp"
#include "lbm/lattice.hpp"
#include "lbm/solver.hpp"

namespace gyro::scenarios {

using Clock = std::chrono::steady_clock;

struct SteadyFlight::Impl {
  const Aircraft& ac;
  SteadyFlightOptions opt;
  std::vector<int> tail;
  actuator::AirProperties air;
  core::LatticeUnits units;
  Vec3 cg_lat;
  std::unique_ptr<lbm::Solver<lbm::D3Q19>> solver;
  std::unique_ptr<actuator::LatticeRotor> rotor, prop;
  std::unique_ptr<actuator::LiftingSurfaces> surfaces;
  std::unique_ptr<actuator::SourceSpreader> spreader;
  bool first = true;
  double wall = 0.0;

  Impl(const Aircraft& a, const SteadyFlightOptions& o, std::vector<int> t)
      : ac(a), opt(o), tail(std::move(t)), units(make_units(a, o, air)) {
    const DomainSpec& d = opt.domain;
    if (d.lattice != "D3Q19")
      throw core::ConfigError("steady flight: the tailplane study runs on D3Q19 (domain.lattice)");
    const double cpr = d.cells_per_radius, dx = units.dx_m;
    const int nx = int(std::lround((d.ahead_r + d.behind_r) * cpr));
    const int ny = int(std::lround(2 * d.side_r * cpr)) | 1;
    const int nz = int(std::ceil((d.below_r + d.above_r) * cpr)) + 1;
    const Vec3 hub_lat(std::round(d.behind_r * cpr), 0.5 * (ny - 1), std::round(d.below_r * cpr));
    cg_lat = hub_lat - ac.rotor.hub_m / dx;
    lbm::SolverConfig cfg;
    cfg.extent = {nx, ny, nz};
    const auto atm = core::isa(0.0);
    cfg.tau = std::max(d.tau, units.tau_for_viscosity(atm.kinematic_viscosity_m2_s));
    cfg.collision = d.collision;
    cfg.smagorinsky_c = d.smagorinsky_c;
    cfg.faces.fill(lbm::FaceKind::FarField);
    cfg.sponge_cells = d.sponge_cells;
    cfg.sponge_inflow = d.sponge_inflow;
    cfg.sponge_keeps_momentum = d.sponge_keeps_momentum;
    solver = std::make_unique<lbm::Solver<lbm::D3Q19>>(cfg);
    const Vec3 cg = cg_lat;
    const long cells =
        lbm::voxelize(*solver, std::function<bool(const lbm::Point3&)>([&](const lbm::Point3& p) {
          return ac.fuselage_contains((Vec3(p[0], p[1], p[2]) - cg) * dx);
        }),
                      kFuselageMaterial);
    solver->commit_geometry();
    solver->initialize_uniform(1.0, {0, 0, 0});
    const double blade_inertia = ac.rotor_speed.inertia_kg_m2 / ac.rotor.geometry.blades;
    rotor =
        std::make_unique<actuator::LatticeRotor>(actuator::BladeElementDisc(ac.rotor.geometry, ac.rotor.grid),
                                                 units, air, ac.rotor_precone_rad, blade_inertia);
    prop = std::make_unique<actuator::LatticeRotor>(
        actuator::BladeElementDisc(ac.propeller.geometry, ac.propeller.grid), units, air, std::nullopt);
    surfaces = std::make_unique<actuator::LiftingSurfaces>(ac.surfaces, units, air);
    spreader = std::make_unique<actuator::SourceSpreader>(solver->grid());
    core::log_info(
        "steady flight: lattice {}x{}x{} = {:.2f} M cells, dx {:.3f} m (R/{}), dt {:.3f} ms, tau {:.4f}, "
        "{} fuselage cells",
        nx, ny, nz, double(nx) * ny * nz * 1e-6, dx, d.cells_per_radius, 1e3 * units.dt_s, cfg.tau, cells);
  }

  static core::LatticeUnits make_units(const Aircraft& a, const SteadyFlightOptions& o,
                                       actuator::AirProperties& air) {
    const auto atm = core::isa(0.0);
    air = {atm.density_kg_m3, atm.dynamic_viscosity_pa_s, atm.speed_of_sound_m_s};
    const double dx = a.rotor.geometry.radius_m / o.domain.cells_per_radius;
    return core::LatticeUnits::from_speed(dx, o.domain.max_speed_m_s, o.domain.u_lattice_limit,
                                          air.density_kg_m3);
  }

  Vec3 to_si(const lbm::Macro& m) const { return Vec3(m.ux, m.uy, m.uz) * (units.dx_m / units.dt_s); }

  FlightAverages evaluate(const FlightCondition& c) {
    const auto w0 = Clock::now();
    // the air relative to the aircraft in the lattice's (body, z up) axes
    const Vec3 u_inf(-c.u_m_s, 0.0, c.w_m_s);
    if (u_inf.norm() > opt.domain.max_speed_m_s)
      throw core::ConfigError(core::fmt("steady flight: airspeed {:.1f} m/s above domain.max_speed_m_s = {}",
                                        u_inf.norm(), opt.domain.max_speed_m_s));
    const auto to_lat = [&](const Vec3& v) {
      return std::array<double, 3>{units.to_lattice_velocity(v.x()), units.to_lattice_velocity(v.y()),
                                   units.to_lattice_velocity(v.z())};
    };
    auto& s = *solver;
    s.set_frame(to_lat(u_inf), {0, 0, 0});
    if (first) s.initialize_uniform(1.0, to_lat(u_inf));
    const double settle = first ? opt.first_settle_s : opt.settle_s;
    const long n_settle = long(std::ceil(settle / units.dt_s)),
               n_avg = std::max(1L, long(std::ceil(opt.average_s / units.dt_s)));
    const Vec3 rate_body(0.0, -c.q_rad_s, 0.0);  // nose up is about −y in z-up axes
    const Vec3 cg_m = cg_lat * units.dx_m;
    actuator::HubPose rp, pp;
    rp.centre_m = cg_m + ac.rotor.hub_m;
    rp.hub_to_world = actuator::rotor_hub_to_world(core::Quat::Identity(), c.shaft_pitch_rad, 0.0);
    rp.velocity_m_s = rate_body.cross(ac.rotor.hub_m);
    rp.rate_rad_s = rate_body;
    pp.centre_m = cg_m + ac.propeller.hub_m;
    pp.hub_to_world =
        actuator::propeller_hub_to_world(core::Quat::Identity(), ac.propeller_up_rad, ac.propeller_left_rad);
    pp.velocity_m_s = rate_body.cross(ac.propeller.hub_m);
    pp.rate_rad_s = rate_body;
    const auto sampler = actuator::lattice_sampler(s);
    FlightAverages avg;
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero(), tail_force = Vec3::Zero(), tail_moment = Vec3::Zero();
    const double ramp = first ? opt.domain.ease_in_s : 0.0;
    for (long n = 0; n < n_settle + n_avg; ++n) {
      spreader->clear();
      const auto& rs = rotor->update(sampler, rp, c.rotor_omega_rad_s, {c.rotor_collective_rad, 0, 0},
                                     *spreader, s.host_flags());
      const auto& ps = prop->update(sampler, pp, c.propeller_omega_rad_s, {c.propeller_pitch_rad, 0, 0},
                                    *spreader, s.host_flags());
      const auto& tl =
          surfaces->update(sampler, cg_lat, core::Quat::Identity(), *spreader, s.host_flags(), rate_body);
      const double t = double(n) * units.dt_s;
      spreader->apply(s, ramp > 0 ? std::min(1.0, t / ramp) : 1.0);
      s.step();
      if (n < n_settle) continue;
      const Vec3 fus = 0.5 * air.density_kg_m3 * ac.drag_area_m2 * u_inf.norm() * u_inf;
      Vec3 tf = Vec3::Zero(), tm = Vec3::Zero();
      {  // the tail panels' share: the elements come panel by panel
        std::size_t e = 0;
        for (std::size_t p = 0; p < ac.surfaces.size(); ++p) {
          const bool is_tail = std::find(tail.begin(), tail.end(), int(p)) != tail.end();
          for (int k = 0; k < ac.surfaces[p].elements; ++k, ++e) {
            if (!is_tail) continue;
            const auto& el = tl.elements[e];
            tf += el.force_world_n;
            tm += el.point_body_m.cross(el.force_world_n);
          }
        }
      }
      const Vec3 f = rs.force_world_n + ps.force_world_n + tl.force_world_n + fus;
      const Vec3 m = ac.rotor.hub_m.cross(rs.force_world_n) + rs.moment_world_n_m +
                     ac.propeller.hub_m.cross(ps.force_world_n) + ps.moment_world_n_m + tl.moment_world_n_m;
      force += f;
      moment += m;
      tail_force += tf;
      tail_moment += tm;
      avg.rotor_thrust_n += rs.loads.thrust_n;
      avg.rotor_h_force_n += -rs.force_world_n.x();
      avg.rotor_torque_n_m += rs.loads.aero_torque_n_m;
      avg.rotor_power_w += rs.loads.power_w;
      avg.propeller_thrust_n += ps.loads.thrust_n;
      avg.propeller_torque_n_m += ps.loads.aero_torque_n_m;
      avg.fuselage_drag_n += fus.norm();
      avg.a1_rad += rs.flap.a1_rad;
      avg.b1_rad += rs.flap.b1_rad;
    }
    const double inv = 1.0 / double(n_avg);
    force *= inv, moment *= inv, tail_force *= inv, tail_moment *= inv;
    avg.rotor_thrust_n *= inv, avg.rotor_h_force_n *= inv, avg.rotor_torque_n_m *= inv,
        avg.rotor_power_w *= inv;
    avg.propeller_thrust_n *= inv, avg.propeller_torque_n_m *= inv, avg.fuselage_drag_n *= inv;
    avg.a1_rad *= inv, avg.b1_rad *= inv;
    // aerospace axes: x forward, y right, z down; nose-up moment positive about y_right = −y_left
    avg.aero.x_n = force.x();
    avg.aero.z_n = -force.z();
    avg.aero.m_n_m = -moment.y();
    avg.aero.rotor_torque_n_m =
        avg.rotor_torque_n_m - (c.rotor_omega_rad_s > 0 ? ac.rotor_speed.friction_torque_n_m : 0.0);
    avg.tail_normal_n = tail_force.z();
    avg.tail_pitching_moment_n_m = -tail_moment.y();
    avg.steps = n_settle + n_avg;
    first = false;
    wall += std::chrono::duration<double>(Clock::now() - w0).count();
    return avg;
  }
};

SteadyFlight::SteadyFlight(const Aircraft& a, const SteadyFlightOptions& o, std::vector<int> tail)
    : impl_(std::make_unique<Impl>(a, o, std::move(tail))) {}
SteadyFlight::~SteadyFlight() = default;

FlightAverages SteadyFlight::evaluate(const FlightCondition& c) { return impl_->evaluate(c); }

std::vector<core::Vec3> SteadyFlight::air_velocity(const std::vector<core::Vec3>& body_points_m) const {
  std::vector<std::array<double, 3>> pts;
  for (const Vec3& p : body_points_m) {
    const Vec3 l = impl_->cg_lat + p / impl_->units.dx_m;
    pts.push_back({l.x(), l.y(), l.z()});
  }
  const auto m = impl_->solver->sample(pts);
  std::vector<Vec3> out;
  for (const auto& x : m) out.push_back(core::body_to_aero(impl_->to_si(x)));
  return out;
}
double SteadyFlight::dx_m() const { return impl_->units.dx_m; }
double SteadyFlight::dt_s() const { return impl_->units.dt_s; }
double SteadyFlight::cells() const { return double(impl_->solver->grid().n_cells); }
long SteadyFlight::steps() const { return impl_->solver->step_count(); }
double SteadyFlight::wall_time_s() const { return impl_->wall; }

}  // namespace gyro::scenarios
