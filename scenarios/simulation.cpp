#include "scenarios/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "actuator/lattice_rotor.hpp"
#include "core/archive.hpp"
#include "core/atmosphere.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/log.hpp"
#include "lbm/bodies.hpp"
#include "scenarios/flight_checkpoint.hpp"
#include "scenarios/flight_frames.hpp"
#include "scenarios/flight_metrics.hpp"
#include "scenarios/flight_movie.hpp"
#include "scenarios/flight_plots.hpp"
#include "scenarios/flight_volume.hpp"

namespace gyro::scenarios {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {
using core::kDeg;
using core::kRpm;
using core::kStandardGravity;

/// The history columns (SI; the unit is the suffix of each name). Height is that of the lowest gear
/// contact point above the runway (0 when standing on it), world z is the c.g.'s. Attitude: pitch
/// nose up, roll right side down, yaw nose left (positive); pitch rate and the pitching moments
/// about the c.g. nose up (−ω_y, −M_y in body axes, y to the left).
constexpr const char* kHistoryHeader =
    "t_s,x_m,z_m,height_m,vx_m_s,vz_m_s,airspeed_m_s,rotor_rpm,prop_rpm,rotor_thrust_n,rotor_fx_n,rotor_fz_n,"
    "rotor_torque_n_m,prop_thrust_n,prop_fx_n,prop_fz_n,prop_torque_n_m,fuselage_fx_n,fuselage_fz_n,fuselage_"
    "flow_fx_n,"
    "fuselage_flow_fz_n,tail_fx_n,tail_fz_n,gear_fx_n,gear_fz_n,rolling_resistance_n,phi_r_deg,theta_r_deg,"
    "teeter_a1_deg,teeter_"
    "b1_deg,"
    "theta_p_deg,throttle,clutch,brake,ground_z_cells,pitch_deg,roll_deg,yaw_deg,pitch_rate_deg_s,rotor_"
    "pitch_moment_n_m,prop_pitch_moment_n_m,tail_pitch_moment_n_m,fuselage_pitch_moment_n_m,gear_pitch_"
    "moment_n_m,rotor_bank_deg";

constexpr std::size_t count_columns(const char* h) {
  std::size_t n = 1;
  for (; *h; ++h) n += *h == ',';
  return n;
}
constexpr std::size_t kHistoryColumns = count_columns(kHistoryHeader);

struct EventState {
  bool armed = false;  // BelowHeight: the height has been above the threshold
  std::optional<double> due_s;
  bool done = false;
};

/// A disc's rim in picture axes.
DiscOutline disc_outline(const PictureAxes& axes, const actuator::HubPose& pose, double radius_m) {
  return {axes.from_lattice_m(pose.centre_m), radius_m * (pose.hub_to_world * Vec3::UnitX()),
          radius_m * (pose.hub_to_world * Vec3::UnitY())};
}

/// Pitch (nose up), roll (right side down) and yaw (nose left) of a body-to-world attitude, rad.
Vec3 attitude_angles(const core::Quat& a) {
  const Vec3 x = a * Vec3::UnitX(), y = a * Vec3::UnitY(), z = a * Vec3::UnitZ();
  return {std::asin(std::clamp(x.z(), -1.0, 1.0)), std::atan2(y.z(), z.z()), std::atan2(x.y(), x.x())};
}

/// Height of the lowest gear point above the runway z = 0.
double gear_height_m(const Aircraft& a, const dynamics::BodyState& s) {
  double h = 1e30;
  for (const auto& g : a.gear) h = std::min(h, s.position_m.z() + (s.attitude * g.position_body_m).z());
  return h;
}

template <class L>
json fly(const FlightScenario& f, const RunOutput& out, bool resume) {
  const Aircraft& ac = f.aircraft;
  const DomainSpec& d = f.domain;
  const auto atm = core::isa(0.0);
  const actuator::AirProperties air{atm.density_kg_m3, atm.dynamic_viscosity_pa_s, atm.speed_of_sound_m_s};
  const double radius = ac.rotor.geometry.radius_m;
  const double dx = radius / d.cells_per_radius;
  const auto units =
      core::LatticeUnits::from_speed(dx, d.max_speed_m_s, d.u_lattice_limit, air.density_kg_m3);
  const double dt = units.dt_s;
  const double mass = ac.mass.mass_kg, weight = mass * kStandardGravity;

  // --- initial state -------------------------------------------------------------------------------
  dynamics::BodyState st;
  st.attitude = core::axis_angle(Vec3::UnitY(), -f.initial.pitch_rad);  // nose up: about −y
  st.velocity_m_s = Vec3(f.initial.speed_m_s, 0, 0);
  double k_sum = 0;
  for (const auto& g : ac.gear) k_sum += g.stiffness_n_m;
  {
    dynamics::BodyState probe = st;
    probe.position_m.setZero();
    const double resting = -gear_height_m(ac, probe) - weight / k_sum;  // static compression of the gear
    st.position_m = Vec3(0, 0, f.initial.height_m ? *f.initial.height_m : resting);
  }
  st.spin_rad_s = {f.initial.rotor_rpm * kRpm};
  const double x0 = st.position_m.x();

  // --- the lattice around the rotor hub (DESIGN.md §8) --------------------------------------------
  const double cpr = d.cells_per_radius;
  const Vec3 hub_w = st.attitude * ac.rotor.hub_m;
  const double hub_height_cells = (st.position_m.z() + hub_w.z()) / dx;
  const int nx = int(std::lround((d.ahead_r + d.behind_r) * cpr));
  const int ny = int(std::lround(2 * d.side_r * cpr)) | 1;  // odd: the hub on a cell centre
  // On the gear the lattice reaches down to the runway (and ground_cells into it). Started in the air
  // with the runway farther down than below_r, it reaches below_r under the hub only: the z− face is
  // far field and the runway comes into the lattice when the aircraft descends to it.
  const double ground_k = hub_height_cells + d.ground_cells - 0.5;
  const bool runway_below = f.initial.height_m && ground_k > d.below_r * cpr;
  const double hub_k = runway_below ? d.below_r * cpr : std::max(d.below_r * cpr, ground_k);
  const int nz = int(std::ceil(hub_k + d.above_r * cpr)) + 1;
  const Vec3 hub_lat(std::round(d.behind_r * cpr), 0.5 * (ny - 1), hub_k);
  const Vec3 cg_lat = hub_lat - hub_w / dx;

  lbm::SolverConfig cfg;
  cfg.extent = {nx, ny, nz};
  const double tau_air = units.tau_for_viscosity(atm.kinematic_viscosity_m2_s);
  cfg.tau = std::max(d.tau, tau_air);
  cfg.collision = d.collision;
  cfg.smagorinsky_c = d.smagorinsky_c;
  cfg.faces.fill(lbm::FaceKind::FarField);
  cfg.sponge_cells = d.sponge_cells;
  cfg.sponge_inflow = d.sponge_inflow;
  cfg.sponge_keeps_momentum = d.sponge_keeps_momentum;
  auto to_lat = [&](const Vec3& v) {
    return std::array<double, 3>{units.to_lattice_velocity(v.x()), units.to_lattice_velocity(v.y()),
                                 units.to_lattice_velocity(v.z())};
  };
  const Vec3 u_inf0 = f.wind_m_s - st.velocity_m_s;
  cfg.u_inf = to_lat(u_inf0);
  lbm::Solver<L> s(cfg);

  // Fuselage: the cells whose centre lies inside a part at the attitude `a`. In 3-DOF (attitude held)
  // voxelised once; in 6-DOF again whenever its turn since the last time has moved its farthest cell
  // by domain.revoxelise_cells (below), its wall moving at ω × r in between.
  const bool six_dof = f.freedom == dynamics::Freedom::SixDof;
  auto fuselage_at = [&ac, cg_lat, dx](const core::Quat& a) {
    return std::function<bool(const lbm::Point3&)>([&ac, a, cg_lat, dx](const lbm::Point3& p) {
      const Vec3 body = a.conjugate() * ((Vec3(p[0], p[1], p[2]) - cg_lat) * dx);
      return ac.fuselage_contains(body);
    });
  };
  core::Quat voxel_attitude = st.attitude;
  const long fuselage_cells = lbm::voxelize(s, fuselage_at(voxel_attitude), kFuselageMaterial);
  // the box a turning fuselage stays in: its farthest cell from the c.g. (plus one) in every direction
  double reach_cells = 0.0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const lbm::Flag fl = s.host_flags()[std::size_t(s.grid().linear(i, j, k))];
        if (lbm::flag_type(fl) == lbm::kSolid && lbm::flag_material(fl) == kFuselageMaterial)
          reach_cells = std::max(reach_cells, (Vec3(i, j, k) - cg_lat).norm());
      }
  const std::array<int, 3> box_lo{int(std::floor(cg_lat.x() - reach_cells - 1.5)),
                                  int(std::floor(cg_lat.y() - reach_cells - 1.5)),
                                  int(std::floor(cg_lat.z() - reach_cells - 1.5))};
  const std::array<int, 3> box_hi{int(std::ceil(cg_lat.x() + reach_cells + 1.5)),
                                  int(std::ceil(cg_lat.y() + reach_cells + 1.5)),
                                  int(std::ceil(cg_lat.z() + reach_cells + 1.5))};
  long revoxelisations = 0;
  double pitch_integral = 0.0, roll_integral = 0.0;  // the pilot's attitude holds (rad s)
  double revoxelise_wall = 0.0;                      // this process's, not checkpointed
  typename lbm::Solver<L>::BodyMove fuselage_moves;  // summed: cells covered and uncovered, mass budget
  auto ground_z = [&](const dynamics::BodyState& b) { return cg_lat.z() - b.position_m.z() / dx; };
  // The runway moves at −V_cg in the lattice, its normal (vertical) part included: without it the wall
  // would hold the air still in z while its position moves, and a runway coming into the lattice under
  // a descending aircraft would stop the air rising with it at once (a pressure pulse of ρ c_s v_z that
  // took the rotor's thrust from 4.3 kN to 17 N in one output interval of an engine-off glide at 7 m/s).
  auto ground_velocity = [&](const dynamics::BodyState& b) { return to_lat(Vec3(-b.velocity_m_s)); };
  s.set_ground(ground_z(st), ground_velocity(st));
  s.commit_geometry();
  s.initialize_uniform(1.0, cfg.u_inf);

  const double nu_eff = (cfg.tau - 0.5) / 3.0 * dx * dx / dt;
  core::log_info("aircraft {}: {:.0f} kg, rotor R {} m, {} fuselage cells; {} {}", ac.name, mass, radius,
                 fuselage_cells, f.file, six_dof ? "6-DOF" : "3-DOF");
  core::log_info("lattice {} {}x{}x{} = {:.2f} M cells, dx {:.3f} m (R/{}), dt {:.3f} ms; {} m/s = u_lat {}",
                 d.lattice, nx, ny, nz, double(nx) * ny * nz * 1e-6, dx, d.cells_per_radius, 1e3 * dt,
                 d.max_speed_m_s, d.u_lattice_limit);
  core::log_info("tau {:.4f} (air alone {:.7f}), C_s {}: grid viscosity {:.3g} m²/s, Re(2R, {} m/s) = {:.0f}",
                 cfg.tau, tau_air, d.smagorinsky_c, nu_eff, 30, 2 * radius * 30 / nu_eff);

  // --- actuators and dynamics ---------------------------------------------------------------------
  // one blade's flap inertia: the rotor's inertia shared by its blades (hinge on the shaft axis)
  actuator::LatticeRotor rotor(actuator::BladeElementDisc(ac.rotor.geometry, ac.rotor.grid), units, air,
                               ac.rotor_precone_rad, ac.rotor_speed.inertia_kg_m2 / ac.rotor.geometry.blades);
  actuator::LatticeRotor prop(actuator::BladeElementDisc(ac.propeller.geometry, ac.propeller.grid), units,
                              air, std::nullopt);
  actuator::LiftingSurfaces surfaces(ac.surfaces, units, air);
  actuator::PropellerDrive drive(ac.engine, f.initial.propeller_rpm * kRpm, f.initial.propeller_pitch_rad);
  actuator::SourceSpreader spreader(s.grid());
  const auto sampler = actuator::lattice_sampler(s);
  const dynamics::RigidBody body(ac.mass, f.freedom);
  dynamics::GearEventTracker tracker;
  std::vector<EventState> ev_state(f.events.size());
  Controls live = f.controls;
  std::optional<actuator::EngineFailure> engine_override;
  std::optional<bool> clutch_override;
  std::optional<double> brake_override;
  json events = json::array();

  const std::filesystem::path history_file = out.dir() / "history.csv";
  std::ofstream history;
  if (!resume) {  // a resumed run cuts the history back to its checkpoint's length, below
    history.open(history_file, std::ios::trunc);
    if (!history) throw core::ConfigError("cannot write " + history_file.string());
    history << kHistoryHeader << "\n";
  }

  const auto t0 = Clock::now();
  core::Progress progress("flight", f.stop.time_s, double(s.grid().n_cells));
  double t = 0.0, next_history = 0.0, max_height = gear_height_m(ac, st), max_airspeed = 0.0;
  Vec3 accel = Vec3::Zero();
  std::optional<dynamics::GearEvent> liftoff, touchdown;
  std::optional<double> liftoff_rotor_rpm, liftoff_airspeed;
  int liftoffs = 0;
  std::string stop_reason = "time limit stop.time_s";
  bool event_stop = false;
  std::vector<std::pair<double, double>> rotor_rpm_trace;  // (t, rpm) after liftoff, for the climb figure
  json status = "completed";
  std::string error;
  const std::string scenario_name = std::filesystem::path(f.file).stem().string();
  std::size_t next_frame = 0;
  double frame_wall_max = 0.0;
  json frame_files = json::array();
  std::map<std::string, std::vector<double>> iso_levels;  // 3-D views: the level each frame used
  VolumeSeries volumes(out.dir());
  double next_volume = 0.0, volume_wall = 0.0;

  // One set of pictures of the flow as it is after this step, named by `label_t`.
  auto capture = [&](double label_t, const actuator::HubPose& rp, const actuator::HubPose& pp,
                     const std::string& why) {
    const auto w0 = Clock::now();
    const PictureAxes axes{cg_lat, dx, st.position_m.z()};
    const Vec3 frame_v = f.frames.ground_velocity ? Vec3(st.velocity_m_s) : Vec3::Zero();
    const double tip = st.spin_rad_s[0] * radius;
    std::vector<FlowPlane> planes;
    for (const std::string& p : f.frames.planes)
      planes.push_back(read_plane(s, p, rp.centre_m / dx, axes, units, frame_v, tip, kFuselageMaterial));
    const FrameScene scene{
        scenario_name,
        t,
        {disc_outline(axes, rp, radius), disc_outline(axes, pp, ac.propeller.geometry.radius_m)},
        axes.from_lattice_m(rp.centre_m),
        radius};
    write_frames(f.frames, planes, scene, label_t, out.dir() / "frames");
    if (!f.frames.view_fields.empty()) {
      const auto levels = write_views(f.frames, read_volume(s, axes, units, frame_v, tip, kFuselageMaterial),
                                      scene, label_t, out.dir() / "frames");
      for (const auto& [field, level] : levels) iso_levels[field].push_back(level);
    }
    const double took = std::chrono::duration<double>(Clock::now() - w0).count();
    frame_wall_max = std::max(frame_wall_max, took);
    for (const auto& p : f.frames.planes)
      for (const auto& fld : f.frames.fields)
        frame_files.push_back(core::fmt("frames/{}_{}_t{:.2f}.png", fld, p, label_t));
    for (const auto& fld : f.frames.view_fields)
      frame_files.push_back(core::fmt("frames/{}_3d_t{:.2f}.png", fld, label_t));
    core::log_info("frame t = {:.2f} s{}: {} picture(s) in {:.2f} s", t, why.empty() ? "" : " (" + why + ")",
                   f.frames.planes.size() * f.frames.fields.size() + f.frames.view_fields.size(), took);
  };
  std::vector<std::string> fired;  // the events of this step, by name
  double prev_vz = 0.0;
  std::optional<double> failure_time;
  std::vector<FlightSample> trace;
  RotorEnergy energy;  // the rotor's energy account, cumulative (J)

  // --- checkpoints (issue 9): one list of everything that changes during the flight, written and
  // read by the same visitor; what is not in it is rebuilt from the scenario exactly as at the start
  const std::string fingerprint =
      core::fmt("{} {}x{}x{} dx {:.17g} dt {:.17g}", d.lattice, nx, ny, nz, dx, dt);
  long n_start = 0;
  double next_checkpoint = f.checkpoint_every_s;
  std::uint64_t history_bytes = 0;
  int threads = omp_get_max_threads();
  auto state_fields = [&](auto& ar) {
    constexpr bool reading = std::decay_t<decltype(ar)>::reading;
    ar(threads, n_start, st, t, next_history, max_height, max_airspeed, accel, liftoff, touchdown,
       liftoff_rotor_rpm, liftoff_airspeed, liftoffs, stop_reason, event_stop, rotor_rpm_trace, next_frame,
       frame_wall_max, iso_levels, next_volume, volume_wall, prev_vz, failure_time, trace, energy,
       engine_override, clutch_override, brake_override, ev_state, next_checkpoint, history_bytes,
       voxel_attitude, revoxelisations, pitch_integral, roll_integral, fuselage_moves.covered,
       fuselage_moves.uncovered, fuselage_moves.measured, fuselage_moves.expected);
    for (json* j : {&events, &frame_files}) {  // as text: nlohmann writes doubles round-trip exact
      std::string text = reading ? std::string() : j->dump();
      ar(text);
      if constexpr (reading) *j = json::parse(text);
    }
    for (Schedule* sc : {&live.rotor_pitch, &live.rotor_bank, &live.rotor_collective, &live.cyclic_cos,
                         &live.cyclic_sin, &live.propeller_thrust, &live.propeller_rpm, &live.propeller_pitch,
                         &live.throttle}) {  // events retarget them
      auto points = sc->points();
      ar(points);
      if constexpr (reading) *sc = Schedule(std::move(points));
    }
    actuator::FlapState rotor_flap = rotor.state().flap, prop_flap = prop.state().flap;
    ar(rotor_flap, prop_flap);  // the teeter solver starts from the last step's flapping
    if constexpr (reading) rotor.set_flap(rotor_flap), prop.set_flap(prop_flap);
    drive.serialize(ar);
    tracker.serialize(ar);
    volumes.serialize(ar);
    if constexpr (reading) {
      s.set_surface(kFuselageMaterial, fuselage_at(voxel_attitude));  // the wall of the restored cells
      s.load_state(ar);
    } else {
      s.save_state(ar);
    }
  };
  if (resume) {
    const LoadedCheckpoint ck = read_newest_checkpoint(out.dir(), fingerprint);
    std::string payload = ck.payload;
    core::ArchiveIn ar(payload, ck.file.string());
    const int threads_now = threads;
    state_fields(ar);
    if (!ar.at_end())
      throw core::ConfigError(ck.file.string() + ": bytes left over (another version of gyrosim)");
    if (threads != threads_now)
      core::log_info(
          "warning: the checkpoint was written with {} threads, this run has {}: it goes on, but the "
          "sums' last bits (and so the results') differ from an uninterrupted run",
          threads, threads_now);
    threads = threads_now;
    std::error_code ec;
    if (std::filesystem::file_size(history_file, ec) < history_bytes || ec)
      throw core::ConfigError(history_file.string() + " is shorter than at the checkpoint " +
                              ck.file.string() + ": it was changed or lost; start the run afresh");
    std::filesystem::resize_file(history_file, history_bytes);
    history.open(history_file, std::ios::app);
    if (!history) throw core::ConfigError("cannot write " + history_file.string());
    core::log_info("resumed from {} at t = {:.3f} s (step {})", ck.file.string(), t, s.step_count());
  }

  const long steps_at_start = s.step_count();
  try {
    for (long n = n_start;; ++n) {
      // controls at t (the schedules as events have retargeted them)
      const Controls& c = live;
      // the pilot's attitude holds (6-DOF): nose up is −ω_y, right side down +ω_x in body axes
      const Vec3 angles_now = attitude_angles(st.attitude);
      auto stick = [&](const std::optional<AttitudeHold>& hold, double angle, double rate, double& integral) {
        if (!hold || (hold->from_liftoff && liftoffs == 0)) return 0.0;
        const double change = hold->command_rad(angle, rate, integral);
        hold->integrate(angle, dt, integral);
        return change;
      };
      const double phi_r =
          c.rotor_pitch.at(t) + stick(f.pitch_hold, angles_now[0], -st.omega_body_rad_s.y(), pitch_integral);
      const double bank =
          c.rotor_bank.at(t) + stick(f.roll_hold, angles_now[1], st.omega_body_rad_s.x(), roll_integral);
      const actuator::DiscControls rotor_ctrl{c.rotor_collective.at(t), c.cyclic_cos.at(t),
                                              c.cyclic_sin.at(t)};
      const bool clutch = clutch_override ? *clutch_override : t < c.clutch_release_s;
      const double brake = brake_override ? *brake_override : (t < c.brake_release_s ? 1.0 : 0.0);
      actuator::PropellerControls pc;
      pc.mode = c.propeller == PropellerControl::FixedPitch ? actuator::PropellerMode::FixedPitch
                                                            : actuator::PropellerMode::Governed;
      pc.rpm_target = c.propeller_rpm.at(t);
      pc.throttle = c.throttle.at(t);
      pc.pitch_rad = c.propeller_pitch.at(t);
      if (c.propeller == PropellerControl::Thrust) pc.thrust_target_n = c.propeller_thrust.at(t);
      pc.failure = engine_override.value_or(actuator::EngineFailure::None);

      // kinematics: far field, frame acceleration, ground
      const Vec3 u_inf = f.wind_m_s - st.velocity_m_s;
      if (u_inf.norm() > d.max_speed_m_s)
        throw core::SimulationError(
            core::fmt("t = {:.2f} s: the air moves at {:.1f} m/s relative to the lattice, "
                      "above domain.max_speed_m_s = {} (the lattice speed limit); raise "
                      "it (dt becomes smaller)",
                      t, u_inf.norm(), d.max_speed_m_s));
      const double a_scale = dt * dt / dx;
      s.set_frame(to_lat(u_inf), {accel.x() * a_scale, accel.y() * a_scale, accel.z() * a_scale});
      s.set_ground(ground_z(st), ground_velocity(st));
      // 6-DOF: the lattice keeps world axes, the aircraft turns in it at ω (world axes, rad per step)
      const Vec3 omega_w = st.attitude * st.omega_body_rad_s;
      if (six_dof) {
        const Vec3 w = omega_w * dt;
        s.set_wall_motion(kFuselageMaterial, {0, 0, 0}, {w.x(), w.y(), w.z()},
                          {cg_lat.x(), cg_lat.y(), cg_lat.z()});
        if (st.attitude.angularDistance(voxel_attitude) * reach_cells >= d.revoxelise_cells) {
          const auto w0 = Clock::now();
          const auto m = s.move_body(kFuselageMaterial, fuselage_at(st.attitude), box_lo, box_hi);
          revoxelise_wall += std::chrono::duration<double>(Clock::now() - w0).count();
          voxel_attitude = st.attitude;
          ++revoxelisations;
          fuselage_moves.covered += m.covered, fuselage_moves.uncovered += m.uncovered;
          fuselage_moves.measured += m.measured, fuselage_moves.expected += m.expected;
        }
      }

      // discs
      const core::Quat& att = st.attitude;
      const Vec3 cg_m = cg_lat * dx;
      actuator::HubPose rpose, ppose;
      rpose.centre_m = cg_m + att * ac.rotor.hub_m;
      rpose.hub_to_world = actuator::rotor_hub_to_world(att, phi_r, bank);
      rpose.velocity_m_s = omega_w.cross(att * ac.rotor.hub_m);  // relative to the lattice (0 in 3-DOF)
      rpose.rate_rad_s = omega_w;
      ppose.centre_m = cg_m + att * ac.propeller.hub_m;
      ppose.hub_to_world = actuator::propeller_hub_to_world(att, ac.propeller_up_rad, ac.propeller_left_rad);
      ppose.velocity_m_s = omega_w.cross(att * ac.propeller.hub_m);
      ppose.rate_rad_s = omega_w;
      spreader.clear();
      const actuator::RotorState& rs =
          rotor.update(sampler, rpose, st.spin_rad_s[0], rotor_ctrl, spreader, s.host_flags());
      const actuator::RotorState& ps = prop.update(sampler, ppose, drive.omega_rad_s(),
                                                   {drive.pitch_rad(), 0, 0}, spreader, s.host_flags());
      const actuator::SurfaceLoads& tl =
          surfaces.update(sampler, cg_lat, att, spreader, s.host_flags(), omega_w);
      spreader.apply(s, d.ease_in_s > 0 ? std::min(1.0, t / d.ease_in_s) : 1.0);
      s.step();

      // fuselage
      const lbm::BodyLoads bl = s.body_loads(kFuselageMaterial, {cg_lat.x(), cg_lat.y(), cg_lat.z()});
      const Vec3 flow_force(units.to_si_force(bl.force[0]), units.to_si_force(bl.force[1]),
                            units.to_si_force(bl.force[2]));
      const Vec3 flow_moment = dx * Vec3(units.to_si_force(bl.moment[0]), units.to_si_force(bl.moment[1]),
                                         units.to_si_force(bl.moment[2]));
      const Vec3 v_air = u_inf;  // the air relative to the aircraft
      const Vec3 fus_force = ac.fuselage_loads == FuselageLoads::Flow
                                 ? flow_force
                                 : Vec3(0.5 * air.density_kg_m3 * ac.drag_area_m2 * v_air.norm() * v_air);
      const Vec3 fus_moment = ac.fuselage_loads == FuselageLoads::Flow ? flow_moment : Vec3::Zero();

      // dynamics: aerodynamic loads frozen over the step, gear and rotor speed at every RK stage
      const Vec3 aero_force = rs.force_world_n + ps.force_world_n + tl.force_world_n + fus_force;
      // About the c.g., world axes. The air's torque about a shaft turns the rotor or the propeller
      // (their speeds are states of their own); the airframe feels the reaction of what drives or
      // brakes them: the pre-rotator and the bearing friction, the engine (its torque of the last step).
      const double q_aero = rs.loads.aero_torque_n_m;
      const Vec3 rotor_shaft = rpose.hub_to_world * Vec3(0, 0, ac.rotor.geometry.sense);
      const Vec3 prop_shaft = ppose.hub_to_world * Vec3(0, 0, ac.propeller.geometry.sense);
      const double rotor_internal =
          ac.rotor_speed.drive_torque(st.spin_rad_s[0], clutch) -
          (st.spin_rad_s[0] > 0 ? ac.rotor_speed.friction_torque_n_m : 0.0);  // on the rotor
      const Vec3 rotor_moment = (att * ac.rotor.hub_m).cross(rs.force_world_n) + rs.moment_world_n_m -
                                (q_aero + rotor_internal) * rotor_shaft;
      // The propeller's spin angular momentum H turns with the airframe: the gyroscopic moment −ω × H.
      // (The teetering rotor's disc is free on its hinge: its precession comes from the flapping.)
      const Vec3 prop_spin_momentum = ac.engine.inertia_kg_m2 * drive.omega_rad_s() * prop_shaft;
      const Vec3 prop_moment = (att * ac.propeller.hub_m).cross(ps.force_world_n) + ps.moment_world_n_m -
                               (ps.loads.aero_torque_n_m + drive.engine_torque_n_m()) * prop_shaft -
                               omega_w.cross(prop_spin_momentum);
      const Vec3 aero_moment = rotor_moment + prop_moment + tl.moment_world_n_m + fus_moment;
      const auto loads = [&](double, const dynamics::BodyState& x) {
        const auto gl = dynamics::gear_loads(ac.gear, x, 0.0, brake);
        dynamics::Loads l;
        l.force_world_n = aero_force + gl.force_world_n + Vec3(0, 0, -weight);
        l.moment_body_n_m = x.attitude.conjugate() * aero_moment + gl.moment_body_n_m;
        l.spin_acceleration_rad_s2 = {ac.rotor_speed.acceleration(x.spin_rad_s[0], q_aero, clutch)};
        return l;
      };
      // the rotor's energy account over the step (the aerodynamic loads at its start, as the integrator
      // holds them; drive and friction at the step's mean rotor speed)
      const double omega_now = st.spin_rad_s[0];
      const dynamics::BodyState next = body.step(st, t, dt, loads);
      {
        const double w = 0.5 * (omega_now + next.spin_rad_s[0]);
        const double v_dot_f = rs.force_world_n.dot(st.velocity_m_s);
        energy.drive += ac.rotor_speed.drive_torque(omega_now, clutch) * w * dt;
        energy.aero += rs.loads.power_w * dt;  // −Q Ω at the step's start, as its split below
        energy.thrust += v_dot_f * dt;
        energy.air += (rs.loads.air_power_w - v_dot_f) * dt;
        energy.profile += rs.loads.profile_power_w * dt;
        energy.flap += rs.loads.flap_power_w * dt;
        energy.friction += (w > 0 ? ac.rotor_speed.friction_torque_n_m : 0.0) * w * dt;
      }
      drive.advance(dt, ps.loads.aero_torque_n_m, ps.loads.thrust_n, pc);
      accel = (next.velocity_m_s - st.velocity_m_s) / dt;
      st = next;
      t += dt;
      if (!std::isfinite(st.position_m.z()) || !std::isfinite(st.spin_rad_s[0]))
        throw core::SimulationError(core::fmt("t = {:.3f} s: the aircraft state is not finite", t));

      const auto gl = dynamics::gear_loads(ac.gear, st, 0.0, brake);
      const double height = gear_height_m(ac, st);
      const double airspeed = (f.wind_m_s - st.velocity_m_s).norm();
      max_height = std::max(max_height, height);
      max_airspeed = std::max(max_airspeed, airspeed);
      if (auto e = tracker.update(t, st, gl)) {
        const bool up = e->kind == dynamics::GearEvent::Liftoff;
        events.push_back({{"event", up ? "liftoff" : "touchdown"},
                          {"time_s", e->time_s},
                          {"distance_m", e->distance_m - x0},
                          {"vertical_speed_m_s", e->vertical_speed_m_s},
                          {"ground_speed_m_s", e->ground_speed_m_s},
                          {"rotor_rpm", st.spin_rad_s[0] / kRpm}});
        core::log_info("{} at t = {:.2f} s, x = {:.1f} m, {:.1f} km/h, rotor {:.0f} rpm",
                       up ? "liftoff" : "touchdown", e->time_s, e->distance_m - x0, 3.6 * e->ground_speed_m_s,
                       st.spin_rad_s[0] / kRpm);
        fired.push_back(up ? "liftoff" : "touchdown");
        if (up) {
          liftoff = e;
          liftoff_rotor_rpm = st.spin_rad_s[0] / kRpm;
          liftoff_airspeed = airspeed;
          ++liftoffs;
          touchdown.reset();
          rotor_rpm_trace.clear();
        } else {
          touchdown = e;
        }
      }
      if (liftoff && !touchdown) rotor_rpm_trace.emplace_back(t, st.spin_rad_s[0] / kRpm);

      // scenario events
      for (std::size_t k = 0; k < f.events.size(); ++k) {
        const Event& ev = f.events[k];
        EventState& es = ev_state[k];
        if (es.done) continue;
        if (!es.due_s) {
          bool met = false;
          switch (ev.when) {
            case Event::When::Time:
              met = t >= ev.at;
              break;
            case Event::When::Height:
              met = height >= ev.at;
              break;
            case Event::When::BelowHeight:
              met = es.armed && height <= ev.at;
              es.armed = es.armed || height > ev.at;
              break;
            case Event::When::Airspeed:
              met = airspeed >= ev.at;
              break;
            case Event::When::Liftoff:
              met = liftoff && liftoff->time_s <= t && !touchdown;
              break;
            case Event::When::Touchdown:
              met = bool(touchdown);
              break;
          }
          if (met) es.due_s = t + ev.delay_s;
        }
        if (es.due_s && t >= *es.due_s) {
          es.done = true;
          fired.push_back(ev.name);
          if (ev.engine) {
            engine_override = ev.engine;
            if (!failure_time && *ev.engine != actuator::EngineFailure::None) failure_time = t;
          }
          if (ev.clutch) clutch_override = ev.clutch;
          if (ev.brake) brake_override = ev.brake;
          for (const ControlTarget& target : ev.targets) {
            Schedule* sch = nullptr;
            switch (target.control) {
              case ControlTarget::Control::RotorPitch:
                sch = &live.rotor_pitch;
                break;
              case ControlTarget::Control::RotorCollective:
                sch = &live.rotor_collective;
                break;
              case ControlTarget::Control::PropellerThrust:
                sch = &live.propeller_thrust;
                break;
              case ControlTarget::Control::PropellerRpm:
                sch = &live.propeller_rpm;
                break;
              case ControlTarget::Control::Throttle:
                sch = &live.throttle;
                break;
            }
            *sch = Schedule::ramp(t, ev.ramp_s, sch->at(t), target.value);
          }
          events.push_back({{"event", ev.name},
                            {"time_s", t},
                            {"distance_m", st.position_m.x() - x0},
                            {"height_m", height}});
          core::log_info("event '{}' at t = {:.2f} s", ev.name, t);
          if (ev.stop) {
            stop_reason = "event '" + ev.name + "'";
            event_stop = true;
          }
        }
      }

      // flow pictures at the listed times (the flow after this step, t within dt/2 of the time asked)
      // and at the listed events
      while (next_frame < f.frames.times_s.size() && t + 0.5 * dt >= f.frames.times_s[next_frame])
        capture(f.frames.times_s[next_frame++], rpose, ppose, "");
      // the whole flow for ParaView every volume_every_s
      if (f.volume_every_s > 0 && t + 0.5 * dt >= next_volume) {
        next_volume += f.volume_every_s;
        const PictureAxes axes{cg_lat, dx, st.position_m.z()};
        const Vec3 frame_v = f.frames.ground_velocity ? Vec3(st.velocity_m_s) : Vec3::Zero();
        const double took = volumes.write(
            t, read_volume(s, axes, units, frame_v, st.spin_rad_s[0] * radius, kFuselageMaterial),
            {disc_outline(axes, rpose, radius), disc_outline(axes, ppose, ac.propeller.geometry.radius_m)});
        volume_wall += took;
        core::log_info("volume t = {:.2f} s: flow.pvd + 2 files in {:.2f} s", t, took);
      }
      if (st.velocity_m_s.z() <= 0 && prev_vz > 0 && liftoff && !touchdown) fired.push_back("max_height");
      prev_vz = st.velocity_m_s.z();
      for (const std::string& name : fired)
        if (std::find(f.frames.at_events.begin(), f.frames.at_events.end(), name) !=
            f.frames.at_events.end()) {
          capture(t, rpose, ppose, name);
          break;  // one set of pictures per step, whatever fired in it
        }
      fired.clear();

      if (t + 1e-12 >= next_history) {
        next_history += f.history_interval_s;
        energy.kinetic = 0.5 * ac.rotor_speed.inertia_kg_m2 * st.spin_rad_s[0] * st.spin_rad_s[0];
        trace.push_back({t, st.position_m.x() - x0, height, st.velocity_m_s.x(), st.velocity_m_s.z(),
                         st.spin_rad_s[0] / kRpm, clutch, energy});
        const auto& fl = rs.flap;
        const Vec3 angles = attitude_angles(st.attitude);
        const core::Quat to_body = st.attitude.conjugate();
        auto nose_up = [&](const Vec3& moment_world) { return -(to_body * moment_world).y(); };
        // (value, decimals) in the order of kHistoryHeader
        const std::pair<double, int> row[] = {{t, 4},
                                              {st.position_m.x() - x0, 4},
                                              {st.position_m.z(), 4},
                                              {height, 4},
                                              {st.velocity_m_s.x(), 4},
                                              {st.velocity_m_s.z(), 4},
                                              {airspeed, 4},
                                              {st.spin_rad_s[0] / kRpm, 2},
                                              {drive.omega_rad_s() / kRpm, 1},
                                              {rs.loads.thrust_n, 2},
                                              {rs.force_world_n.x(), 2},
                                              {rs.force_world_n.z(), 2},
                                              {rs.loads.aero_torque_n_m, 2},
                                              {ps.loads.thrust_n, 2},
                                              {ps.force_world_n.x(), 2},
                                              {ps.force_world_n.z(), 2},
                                              {ps.loads.aero_torque_n_m, 3},
                                              {fus_force.x(), 2},
                                              {fus_force.z(), 2},
                                              {flow_force.x(), 2},
                                              {flow_force.z(), 2},
                                              {tl.force_world_n.x(), 2},
                                              {tl.force_world_n.z(), 2},
                                              {gl.force_world_n.x(), 2},
                                              {gl.force_world_n.z(), 2},
                                              {gl.rolling_resistance_n, 2},
                                              {phi_r / kDeg, 3},
                                              {rotor_ctrl.collective_rad / kDeg, 3},
                                              {fl.a1_rad / kDeg, 3},
                                              {fl.b1_rad / kDeg, 3},
                                              {drive.pitch_rad() / kDeg, 3},
                                              {drive.throttle(), 3},
                                              {clutch ? 1.0 : 0.0, 0},
                                              {brake, 2},
                                              {ground_z(st), 3},
                                              {angles[0] / kDeg, 4},
                                              {angles[1] / kDeg, 4},
                                              {angles[2] / kDeg, 4},
                                              {-st.omega_body_rad_s.y() / kDeg, 4},
                                              {nose_up(rotor_moment), 2},
                                              {nose_up(prop_moment), 2},
                                              {nose_up(tl.moment_world_n_m), 2},
                                              {nose_up(fus_moment), 2},
                                              {-gl.moment_body_n_m.y(), 2},
                                              {bank / kDeg, 3}};
        static_assert(std::size(row) == kHistoryColumns, "one value per history column");
        std::string line;
        for (const auto& [v, decimals] : row) line += core::fmt("{:.{}f},", v, decimals);
        line.back() = '\n';
        history << line;
        if (!history)
          throw core::ConfigError(
              core::fmt("cannot write {} at t = {:.3f} s: the disk may be full", history_file.string(), t));
      }
      if (n % 50 == 0) progress.update(t, s.step_count());

      // stop rules
      bool stop = event_stop || t >= f.stop.time_s;
      if (f.stop.after_liftoff_s && liftoff && !touchdown && t >= liftoff->time_s + *f.stop.after_liftoff_s) {
        stop_reason = core::fmt("{} s after liftoff (stop.after_liftoff_s)", *f.stop.after_liftoff_s);
        stop = true;
      }
      if (f.stop.height_m && height >= *f.stop.height_m) {
        stop_reason = core::fmt("height {} m reached (stop.height_m)", *f.stop.height_m);
        stop = true;
      }
      if (f.stop.after_touchdown_s && touchdown && t >= touchdown->time_s + *f.stop.after_touchdown_s) {
        stop_reason = core::fmt("{} s after touchdown (stop.after_touchdown_s)", *f.stop.after_touchdown_s);
        stop = true;
      }
      if (stop) break;
      if (f.checkpoint_every_s > 0 && t + 0.5 * dt >= next_checkpoint) {
        while (next_checkpoint <= t + 0.5 * dt) next_checkpoint += f.checkpoint_every_s;
        history.flush();
        history_bytes = std::uint64_t(history.tellp());
        n_start = n + 1;
        const auto w0 = Clock::now();
        std::string payload;
        core::ArchiveOut ar(payload, "checkpoint");
        state_fields(ar);
        const auto file = write_checkpoint(out.dir(), s.step_count(), fingerprint, payload);
        core::log_info("checkpoint t = {:.3f} s: {} ({:.1f} MB, {:.2f} s)", t, file.filename().string(),
                       payload.size() * 1e-6, std::chrono::duration<double>(Clock::now() - w0).count());
      }
    }
  } catch (const core::SimulationError& e) {
    status = "failed";
    error = e.what();
    stop_reason = "simulation error";
  }
  progress.finish(t, s.step_count());
  history.flush();

  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  json sum;
  sum["status"] = status;
  if (!error.empty()) sum["error"] = error;
  sum["stop_reason"] = stop_reason;
  sum["scenario_file"] = f.file;
  sum["aircraft"] = ac.name;
  sum["aircraft_file"] = ac.file;
  sum["time_s"] = t;
  sum["airborne_at_end"] = liftoff && !touchdown;
  if (liftoff) {
    sum["ground_run_m"] = liftoff->distance_m - x0;
    sum["liftoff_time_s"] = liftoff->time_s;
    sum["liftoff_speed_m_s"] = liftoff->ground_speed_m_s;
    sum["liftoff_airspeed_m_s"] = *liftoff_airspeed;
    sum["liftoff_rotor_rpm"] = *liftoff_rotor_rpm;
    sum["liftoffs"] = liftoffs;
  } else {
    sum["ground_run_m"] = nullptr;
    sum["liftoff_time_s"] = nullptr;
    sum["liftoff_speed_m_s"] = nullptr;
  }
  sum["max_height_m"] = max_height;
  sum["max_airspeed_m_s"] = max_airspeed;
  sum["final"] = {{"x_m", st.position_m.x() - x0},        {"height_m", gear_height_m(ac, st)},
                  {"vx_m_s", st.velocity_m_s.x()},        {"vz_m_s", st.velocity_m_s.z()},
                  {"rotor_rpm", st.spin_rad_s[0] / kRpm}, {"prop_rpm", drive.omega_rad_s() / kRpm}};
  // Climb-out rotor speed: mean over the last second airborne and its rate of change there (a steady
  // autorotation has a rate near zero).
  if (rotor_rpm_trace.size() > 2 && rotor_rpm_trace.back().first - rotor_rpm_trace.front().first > 1.0) {
    const double t_end = rotor_rpm_trace.back().first;
    double sw = 0, st_ = 0, sr = 0, stt = 0, str = 0;
    for (const auto& [ti, r] : rotor_rpm_trace)
      if (ti >= t_end - 1.0) {
        sw += 1;
        st_ += ti;
        sr += r;
        stt += ti * ti;
        str += ti * r;
      }
    const double slope = (sw * str - st_ * sr) / (sw * stt - st_ * st_);
    sum["climb_rotor_rpm"] = sr / sw;
    sum["climb_rotor_rpm_rate_rpm_s"] = slope;
  }
  sum["events"] = events;
  const json metrics = flight_metrics(trace, events, failure_time);  // kept: items() refers to it
  for (const auto& [key, value] : metrics.items()) sum[key] = value;
  sum["wall_time_s"] = wall;
  sum["steps"] = s.step_count();
  // (a resumed run: the steps of this process only, over its own wall time)
  sum["mlups"] =
      wall > 0 ? double(s.grid().n_cells) * double(s.step_count() - steps_at_start) / wall * 1e-6 : 0.0;
  sum["grid"] = {nx, ny, nz};
  sum["dx_m"] = dx;
  sum["dt_s"] = dt;
  sum["tau"] = cfg.tau;
  sum["smagorinsky_c"] = d.smagorinsky_c;
  sum["lattice"] = d.lattice;
  sum["grid_viscosity_m2_s"] = nu_eff;
  sum["fuselage_cells"] = fuselage_cells;
  sum["freedom"] = six_dof ? "6dof" : "3dof";
  if (six_dof) {
    sum["final"]["pitch_deg"] = attitude_angles(st.attitude)[0] / kDeg;
    sum["fuselage_revoxelisations"] = revoxelisations;
    sum["fuselage_revoxelise_wall_time_s"] = revoxelise_wall;
    sum["fuselage_cells_moved"] = {{"covered", fuselage_moves.covered},
                                   {"uncovered", fuselage_moves.uncovered}};
    // the mass the moves added or removed, relative to the domain's (as the ground's budget)
    sum["fuselage_mass_change"] = {{"measured", fuselage_moves.measured},
                                   {"expected", fuselage_moves.expected},
                                   {"relative_to_domain", fuselage_moves.measured / s.total_mass()}};
  }
  sum["fuselage_loads"] = ac.fuselage_loads == FuselageLoads::Flow ? "flow" : "drag_area";
  sum["frames"] = frame_files;
  sum["frame_wall_time_max_s"] = frame_wall_max;
  if (f.volume_every_s > 0) {
    sum["volume_files"] = volumes.files();
    sum["volume_wall_time_s"] = volume_wall;
  }
  if (!iso_levels.empty()) sum["frame_iso_levels"] = iso_levels;
  if (next_frame < f.frames.times_s.size())
    core::log_info("{} frame time(s) from t = {} s on lie after the end of the flight: not drawn",
                   f.frames.times_s.size() - next_frame, f.frames.times_s[next_frame]);
  out.write_atomic("summary.json", sum.dump(2) + "\n");
  if (f.frames.movie && next_frame > 1) {
    auto movies =
        write_movies(out.dir(), f.frames.fields, f.frames.planes, f.frames.times_s, f.frames.movie_fps);
    for (const auto& m :
         write_movies(out.dir(), f.frames.view_fields, {"3d"}, f.frames.times_s, f.frames.movie_fps))
      movies.push_back(m);
    if (!movies.empty()) {
      sum["movies"] = movies;
      out.write_atomic("summary.json", sum.dump(2) + "\n");
    }
  }
  if (f.plots) {  // the numbers are saved already: a picture that cannot be drawn only warns
    try {
      plot_history(out.dir() / "history.csv", out.dir() / "history.png",
                   core::fmt("{} — {} ({})", scenario_name, ac.name, status.get<std::string>()));
    } catch (const std::exception& e) {
      core::log_info("warning: history.png not drawn: {}", e.what());
    }
  }
  if (status == "failed") throw core::SimulationError(error);
  return sum;
}
}  // namespace

json run_flight(const FlightScenario& f, const RunOutput& out, bool resume) {
  return f.domain.lattice == "D3Q27" ? fly<lbm::D3Q27>(f, out, resume) : fly<lbm::D3Q19>(f, out, resume);
}

}  // namespace gyro::scenarios
