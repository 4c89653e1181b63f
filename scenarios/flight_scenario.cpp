#include "scenarios/flight_scenario.hpp"

#include <algorithm>
#include <filesystem>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/format.hpp"

namespace gyro::scenarios {

namespace {
using core::kDeg;

}  // namespace

void read_domain(ParamReader& d, DomainSpec& s) {
  s.lattice = d.choice("lattice", s.lattice, {"D3Q19", "D3Q27"});
  s.collision = d.choice("collision", "TRT", {"BGK", "TRT"}) == "BGK" ? lbm::CollisionKind::Bgk
                                                                      : lbm::CollisionKind::Trt;
  s.smagorinsky_c = d.number("smagorinsky_c", s.smagorinsky_c, 0.0, 0.5);
  s.cells_per_radius = d.integer("cells_per_radius", s.cells_per_radius, 4, 100);
  s.ahead_r = d.number("ahead_r", s.ahead_r, 1.2, 50);
  s.behind_r = d.number("behind_r", s.behind_r, 1.2, 50);
  s.side_r = d.number("side_r", s.side_r, 1.2, 50);
  s.above_r = d.number("above_r", s.above_r, 0.5, 50);
  s.below_r = d.number("below_r", s.below_r, 0.3, 50);
  s.ground_cells = d.integer("ground_cells", s.ground_cells, 1, 50);
  s.max_speed_m_s = d.number("max_speed_m_s", s.max_speed_m_s, 1.0, 300);
  s.u_lattice_limit = d.number("u_lattice_limit", s.u_lattice_limit, 0.01, 0.3);
  s.tau = d.number("tau", s.tau, 0.5001, 2.0);
  s.sponge_cells = d.integer("sponge_cells", s.sponge_cells, 0, 64);
  s.sponge_inflow = d.boolean("sponge_inflow", s.sponge_inflow);
  s.sponge_keeps_momentum = d.choice("sponge_target", s.sponge_keeps_momentum ? "momentum" : "far_field",
                                     {"far_field", "momentum"}) == "momentum";
  s.ease_in_s = d.number("ease_in_s", s.ease_in_s, 0.0, 100);
  s.revoxelise_cells = d.number("revoxelise_cells", s.revoxelise_cells, 0.01, 2.0);
  d.finish();
}

namespace {

void read_controls(ParamReader& c, Controls& k) {
  k.rotor_pitch = read_schedule(c, "rotor_pitch", "deg", 0.0, -10, 45, kDeg);
  k.rotor_bank = read_schedule(c, "rotor_bank", "deg", 0.0, -20, 20, kDeg);
  k.rotor_collective = read_schedule(c, "rotor_collective", "deg", 2.0, -5, 20, kDeg);
  k.cyclic_cos = read_schedule(c, "cyclic_cos", "deg", 0.0, -15, 15, kDeg);
  k.cyclic_sin = read_schedule(c, "cyclic_sin", "deg", 0.0, -15, 15, kDeg);
  const std::string mode = c.choice("propeller_mode", "thrust", {"thrust", "rpm", "fixed_pitch"});
  k.propeller = mode == "thrust" ? PropellerControl::Thrust
                : mode == "rpm"  ? PropellerControl::Rpm
                                 : PropellerControl::FixedPitch;
  k.propeller_thrust = read_schedule(c, "propeller_thrust", "n", 1500.0, -5000, 20000);
  k.propeller_rpm = read_schedule(c, "propeller_rpm", "rpm", 2400.0, 0, 20000);
  k.propeller_pitch = read_schedule(c, "propeller_pitch", "deg", 15.0, -30, 60, kDeg);
  k.throttle = read_schedule(c, "throttle", "", 1.0, 0.0, 1.0);
  k.clutch_release_s = c.number("clutch_release_s", 1.0, 0.0, 1e6);
  k.brake_release_s = c.number("brake_release_s", 1.0, 0.0, 1e6);
  c.finish();
}

Event read_event(ParamReader& e) {
  Event ev;
  const std::string when = e.choice(
      "when", "time_s", {"time_s", "height_m", "below_height_m", "airspeed_m_s", "liftoff", "touchdown"});
  ev.when = when == "time_s"           ? Event::When::Time
            : when == "height_m"       ? Event::When::Height
            : when == "below_height_m" ? Event::When::BelowHeight
            : when == "airspeed_m_s"   ? Event::When::Airspeed
            : when == "liftoff"        ? Event::When::Liftoff
                                       : Event::When::Touchdown;
  if (ev.when != Event::When::Liftoff && ev.when != Event::When::Touchdown)
    ev.at = e.number("at", 0.0, -1e6, 1e6);
  ev.delay_s = e.number("delay_s", 0.0, 0.0, 1e6);
  ev.name = e.text("name", when);
  if (e.has("engine")) {
    const std::string s = e.choice("engine", "running", {"running", "stopped", "windmilling"});
    ev.engine = s == "stopped"       ? actuator::EngineFailure::Stopped
                : s == "windmilling" ? actuator::EngineFailure::Windmilling
                                     : actuator::EngineFailure::None;
  }
  if (e.has("clutch")) ev.clutch = e.boolean("clutch", false);
  if (e.has("brake")) ev.brake = e.number("brake", 0.0, 0.0, 1.0);
  using C = ControlTarget::Control;
  const struct {
    const char* key;
    C control;
    double min, max, scale;
  } settable[] = {{"rotor_pitch_deg", C::RotorPitch, -10, 45, kDeg},
                  {"rotor_collective_deg", C::RotorCollective, -5, 20, kDeg},
                  {"propeller_thrust_n", C::PropellerThrust, -5000, 20000, 1.0},
                  {"propeller_rpm", C::PropellerRpm, 0, 20000, 1.0},
                  {"throttle", C::Throttle, 0, 1, 1.0}};
  for (const auto& k : settable)
    if (e.has(k.key)) ev.targets.push_back({k.control, e.number(k.key, 0.0, k.min, k.max) * k.scale});
  ev.ramp_s = e.number("ramp_s", 0.0, 0.0, 1e6);
  ev.stop = e.boolean("stop", false);
  e.finish();
  return ev;
}
}  // namespace

Aircraft read_named_aircraft(ParamReader& top, const std::string& file, toml::table& aircraft_table) {
  const std::string aircraft_file = path_beside(file, top.text("aircraft", ""));
  std::error_code ec;  // (a name too long for the file system is an error code here, not an exception)
  if (!std::filesystem::is_regular_file(aircraft_file, ec))
    top.reject("aircraft",
               "names " + aircraft_file + ", which is not a file (paths are relative to " + file + ")");
  aircraft_table = load_toml(aircraft_file);
  // "key=value" changes to the aircraft for this file (e.g. a stronger pre-rotator for a jump)
  for (const std::string& a : top.strings("aircraft_set", {})) {
    try {
      apply_override(aircraft_table, a);
    } catch (const core::ConfigError& e) {
      top.reject("aircraft_set", "\"" + a + "\": " + e.what());
    }
  }
  return read_aircraft(aircraft_table, aircraft_file);
}

FlightScenario read_flight_scenario(toml::table& scenario, const std::string& file) {
  FlightScenario f;
  f.file = file;
  ParamReader top(scenario, file, "");
  f.description = top.text("description", "");
  f.aircraft = read_named_aircraft(top, file, f.aircraft_table);
  f.freedom = top.choice("freedom", "3dof", {"3dof", "6dof"}) == "6dof" ? dynamics::Freedom::SixDof
                                                                        : dynamics::Freedom::ThreeDof;
  {
    const auto w = top.numbers("wind_m_s", {0, 0, 0}, -50, 50);
    if (w.size() != 3) top.reject("wind_m_s", "must hold three numbers [x, y, z] (world axes)");
    f.wind_m_s = Vec3(w[0], w[1], w[2]);
  }
  {
    ParamReader d(top.table("domain"), file, "domain.");
    read_domain(d, f.domain);
  }
  {
    ParamReader i(top.table("initial"), file, "initial.");
    f.initial.speed_m_s = i.number("speed_m_s", 0.0, -50, 100);
    if (i.has("height_m")) f.initial.height_m = i.number("height_m", 0.0, 0.0, 1e4);
    f.initial.pitch_rad = i.number("pitch_deg", 0.0, -30, 30) * kDeg;
    f.initial.rotor_rpm = i.number("rotor_rpm", 200.0, 0.0, 2000);
    f.initial.propeller_rpm = i.number("propeller_rpm", 2400.0, 0.0, 20000);
    f.initial.propeller_pitch_rad = i.number("propeller_pitch_deg", 15.0, -30, 60) * kDeg;
    i.finish();
  }
  {
    ParamReader c(top.table("controls"), file, "controls.");
    read_controls(c, f.controls);
  }
  if (top.has("pilot")) {
    ParamReader pl(top.table("pilot"), file, "pilot.");
    auto hold = [&](const char* key, double rate_gain_s, double limit_deg) -> std::optional<AttitudeHold> {
      if (!pl.has(key)) return std::nullopt;
      if (f.freedom != dynamics::Freedom::SixDof)
        pl.reject(key,
                  "holds an attitude, which a 3-DOF flight (attitude held) does not have; set freedom = "
                  "\"6dof\" or leave [pilot] out");
      ParamReader h(pl.table(key), file, std::string("pilot.") + key + ".");
      AttitudeHold a;
      a.target_rad = h.number("target_deg", 0.0, -30, 30) * kDeg;
      a.gain = h.number("gain", a.gain, 0.0, 10.0);
      a.rate_gain_s = h.number("rate_gain_s", rate_gain_s, 0.0, 10.0);
      a.integral_gain_per_s = h.number("integral_gain_per_s", a.integral_gain_per_s, 0.0, 10.0);
      a.limit_rad = h.number("limit_deg", limit_deg, 0.0, 30.0) * kDeg;
      a.from_liftoff = h.choice("from", "start", {"start", "liftoff"}) == "liftoff";
      h.finish();
      return a;
    };
    f.roll_hold = hold("roll_hold", 0.3, 10.0);
    f.pitch_hold = hold("pitch_hold", 0.5, 20.0);
    pl.finish();
  }
  for (toml::table* t : top.tables("events")) {
    ParamReader e(*t, file, "events.");
    f.events.push_back(read_event(e));
  }
  {
    ParamReader s(top.table("stop"), file, "stop.");
    f.stop.time_s = s.number("time_s", 30.0, 1e-3, 1e6);
    if (s.has("after_liftoff_s")) f.stop.after_liftoff_s = s.number("after_liftoff_s", 0.0, 0.0, 1e6);
    if (s.has("height_m")) f.stop.height_m = s.number("height_m", 0.0, 0.0, 1e5);
    if (s.has("after_touchdown_s")) f.stop.after_touchdown_s = s.number("after_touchdown_s", 0.0, 0.0, 1e6);
    s.finish();
  }
  {
    ParamReader o(top.table("outputs"), file, "outputs.");
    f.history_interval_s = o.number("history_interval_s", 0.05, 1e-6, 1e3);
    f.plots = o.boolean("plots", true);
    f.volume_every_s = o.number("volume_every_s", 0.0, 0.0, 1e6);
    f.checkpoint_every_s = o.number("checkpoint_every_s", 0.0, 0.0, 1e6);
    FrameSpec& fr = f.frames;
    fr.times_s = o.numbers("frames", {}, 0.0, 1e6);
    fr.at_events = o.strings("frames_at_events", {});
    {
      std::vector<std::string> names{"liftoff", "touchdown", "max_height"};
      for (const Event& ev : f.events) names.push_back(ev.name);
      for (const std::string& n : fr.at_events)
        if (std::find(names.begin(), names.end(), n) == names.end()) {
          std::string list;
          for (const auto& a : names) list += (list.empty() ? "\"" : ", \"") + a + "\"";
          o.reject("frames_at_events",
                   "names \"" + n + "\", which is no event of this scenario; allowed: " + list);
        }
    }
    if (!std::is_sorted(fr.times_s.begin(), fr.times_s.end()) ||
        std::adjacent_find(fr.times_s.begin(), fr.times_s.end()) != fr.times_s.end())
      o.reject("frames", "times must increase strictly");
    if (!fr.times_s.empty() && fr.times_s.back() > f.stop.time_s)
      o.reject("frames", core::fmt("asks for t = {} s, after the end of the run (stop.time_s = {} s)",
                                   fr.times_s.back(), f.stop.time_s));
    fr.fields = o.choices("frame_fields", fr.fields, {"speed", "ux", "uy", "uz", "vorticity", "q", "cp"});
    fr.planes = o.choices("frame_planes", fr.planes, {"xz", "xy", "yz"});
    fr.view_fields = o.choices("frame_views", {}, {"speed", "ux", "uy", "uz", "vorticity", "q", "cp"});
    if (o.has_table("frame_ranges")) {
      ParamReader rr(o.table("frame_ranges"), file, "outputs.frame_ranges.");
      for (const char* field : {"speed", "ux", "uy", "uz", "vorticity", "q", "cp"})
        if (rr.has(field)) {
          const auto v = rr.numbers(field, {}, -1e9, 1e9);
          if (v.size() != 2 || !(v[1] > v[0])) rr.reject(field, "must be [min, max] with min < max");
          fr.ranges[field] = {v[0], v[1]};
        }
      rr.finish();
    }
    if (o.has_table("frame_iso_levels")) {
      ParamReader iso(o.table("frame_iso_levels"), file, "outputs.frame_iso_levels.");
      for (const char* field : {"speed", "ux", "uy", "uz", "vorticity", "q", "cp"})
        if (iso.has(field)) fr.iso_levels[field] = iso.number(field, 0.0, -1e9, 1e9);
      iso.finish();
    }
    fr.movie = o.boolean("movie", false);
    fr.movie_fps = o.number("movie_fps", 2.0, 0.1, 60);
    {
      ParamReader view(o.table("frame_view"), file, "outputs.frame_view.");
      fr.view_azimuth_deg = view.number("azimuth_deg", fr.view_azimuth_deg, -360, 360);
      fr.view_elevation_deg = view.number("elevation_deg", fr.view_elevation_deg, -89, 89);
      fr.view_distance_r = view.number("distance_r", fr.view_distance_r, 0.5, 100);
      view.finish();
    }
    const auto size = o.numbers("frame_size_px", {1280, 720}, 64, 8192);
    if (size.size() != 2) o.reject("frame_size_px", "must hold two numbers [width, height]");
    fr.width_px = int(size[0]), fr.height_px = int(size[1]);
    fr.ground_velocity = o.choice("frame_velocity", "ground", {"ground", "aircraft"}) == "ground";
    fr.arrows = o.boolean("frame_arrows", false);
    fr.contour_levels = o.integer("frame_contour_levels", 8, 0, 50);
    const double vmax = o.number("frame_speed_max_m_s", 0.0, 0.0, 1e3);
    if (vmax > 0) fr.speed_max_m_s = vmax;
    if ((!fr.times_s.empty() || !fr.at_events.empty()) && fr.view_fields.empty() &&
        (fr.fields.empty() || fr.planes.empty()))
      o.reject(fr.fields.empty() ? "frame_fields" : "frame_planes",
               "is empty while frames are asked for (and no frame_views either)");
    o.finish();
  }
  top.finish();
  return f;
}

}  // namespace gyro::scenarios
