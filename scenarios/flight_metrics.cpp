#include "scenarios/flight_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace gyro::scenarios {
using nlohmann::json;

namespace {
std::optional<json> first_event(const json& events, const std::string& name, double after) {
  for (const json& e : events)
    if (e.value("event", "") == name && e.value("time_s", -1.0) >= after) return e;
  return std::nullopt;
}

/// Index of the first sample at or after t.
std::size_t index_at(const std::vector<FlightSample>& s, double t) {
  return std::size_t(
      std::lower_bound(s.begin(), s.end(), t, [](const FlightSample& a, double v) { return a.t < v; }) -
      s.begin());
}

/// A steady glide: the longest stretch of at least 2 s in [from, to) in which the flight-path angle
/// stays within 1° of its mean and the speed within 3 % of its mean; its mean vx/(−vz).
json steady_glide(const std::vector<FlightSample>& s, std::size_t from, std::size_t to) {
  json best = nullptr;
  double best_len = 0;
  for (std::size_t a = from; a < to; ++a) {
    double gmin = 1e9, gmax = -1e9, vmin = 1e9, vmax = -1e9;
    for (std::size_t b = a; b < to; ++b) {
      if (s[b].vz >= 0) break;  // not descending
      const double gamma = std::atan2(-s[b].vz, s[b].vx) * 180.0 / M_PI, v = std::hypot(s[b].vx, s[b].vz);
      gmin = std::min(gmin, gamma), gmax = std::max(gmax, gamma), vmin = std::min(vmin, v),
      vmax = std::max(vmax, v);
      if (gmax - gmin > 2.0 || vmax - vmin > 0.06 * 0.5 * (vmax + vmin)) break;
      const double len = s[b].t - s[a].t;
      if (len >= 2.0 && len > best_len) {
        double sx = 0, sz = 0;
        for (std::size_t k = a; k <= b; ++k) sx += s[k].vx, sz += s[k].vz;
        best_len = len;
        best = {{"glide_ratio", sx / -sz}, {"from_s", s[a].t}, {"to_s", s[b].t}};
      }
    }
  }
  return best;
}
}  // namespace

json flight_metrics(const std::vector<FlightSample>& s, const json& events,
                    std::optional<double> failure_time_s) {
  json out = json::object();
  if (s.empty()) return out;
  if (const auto up = first_event(events, "liftoff", 0.0)) {
    const double t_up = (*up)["time_s"].get<double>();
    const std::size_t i0 = index_at(s, t_up);
    json jump;
    jump["liftoff_time_s"] = t_up;
    jump["liftoff_distance_m"] = (*up)["distance_m"];  // the ground run of the jump
    // the jump's apex: the first local maximum of height after liftoff (vz turning from up to down)
    std::optional<std::size_t> apex;
    for (std::size_t i = i0 + 1; i < s.size(); ++i)
      if (s[i - 1].vz > 0 && s[i].vz <= 0) {
        apex = i;
        break;
      }
    jump["apex_height_m"] = apex ? json(s[*apex].height) : json(nullptr);
    jump["apex_time_s"] = apex ? json(s[*apex].t) : json(nullptr);
    if (apex) {  // the sink after it, until the climb resumes or the flight ends
      std::size_t lo = *apex;
      for (std::size_t i = *apex; i < s.size(); ++i) {
        if (s[i].height < s[lo].height) lo = i;
        if (i > lo && s[i].vz > 0 && s[i].height > s[lo].height + 0.5) break;
      }
      jump["min_height_after_apex_m"] = s[lo].height;
      jump["min_height_time_s"] = s[lo].t;
    } else {
      jump["min_height_after_apex_m"] = nullptr;
      jump["min_height_time_s"] = nullptr;
    }
    double rpm_min = 1e30;
    for (std::size_t i = i0; i < s.size(); ++i) rpm_min = std::min(rpm_min, s[i].rotor_rpm);
    jump["lowest_rotor_rpm_airborne"] = rpm_min;
    jump["touched_ground_again"] = first_event(events, "touchdown", t_up).has_value();
    // steady climb: from the first time after which the climb rate stays above 0.2 m/s to the end
    std::optional<double> steady;
    for (std::size_t i = s.size(); i-- > i0;) {
      if (s[i].vz <= 0.2) break;
      steady = s[i].t;
    }
    const bool long_enough = steady && s.back().t - *steady >= 2.0;
    jump["steady_climb_from_s"] = long_enough ? json(*steady) : json(nullptr);
    jump["time_to_steady_climb_s"] = long_enough ? json(*steady - t_up) : json(nullptr);
    out["jump"] = jump;
  }
  {
    // the rotor's energy account: from the last clutch release before the apex (or the end)
    std::size_t to = s.size() - 1;
    if (out.contains("jump") && out["jump"]["apex_time_s"].is_number())
      to = std::min(index_at(s, out["jump"]["apex_time_s"].get<double>()), s.size() - 1);
    std::size_t from = 0;
    for (std::size_t i = to + 1; i-- > 0;)
      if (s[i].clutch) {
        from = std::min(i + 1, to);
        break;
      }
    const RotorEnergy &a = s[from].energy, &b = s[to].energy;
    json e;
    e["from_s"] = s[from].t;
    e["to_s"] = s[to].t;
    const double drop = a.kinetic - b.kinetic;
    e["kinetic_energy_drop_j"] = drop;
    e["drive_work_j"] = b.drive - a.drive;
    e["aero_work_j"] = b.aero - a.aero;
    e["thrust_work_j"] = b.thrust - a.thrust;
    e["air_energy_j"] = b.air - a.air;
    e["profile_loss_j"] = b.profile - a.profile;
    e["flap_work_j"] = b.flap - a.flap;
    e["friction_loss_j"] = b.friction - a.friction;
    const double residual = drop + (b.drive - a.drive) - (b.aero - a.aero) - (b.friction - a.friction);
    e["balance_error"] = std::abs(drop) > 0 ? json(std::abs(residual) / std::abs(drop)) : json(nullptr);
    out["rotor_energy"] = e;
  }
  if (failure_time_s) {
    const double tf = *failure_time_s;
    const std::size_t i0 = std::min(index_at(s, tf), s.size() - 1);
    json ef;
    ef["time_s"] = tf;
    ef["height_m"] = s[i0].height;
    std::size_t top = i0;
    const auto down = first_event(events, "touchdown", tf);
    const std::size_t end = down ? index_at(s, (*down)["time_s"].get<double>()) : s.size();
    for (std::size_t i = i0; i < std::min(end, s.size()); ++i)
      if (s[i].height > s[top].height) top = i;
    ef["max_height_after_m"] = s[top].height;
    ef["max_height_time_s"] = s[top].t;
    if (down) {
      ef["touchdown_time_s"] = (*down)["time_s"];
      ef["touchdown_vertical_speed_m_s"] = (*down)["vertical_speed_m_s"];
      ef["touchdown_ground_speed_m_s"] = (*down)["ground_speed_m_s"];
      ef["distance_after_failure_m"] = (*down)["distance_m"].get<double>() - s[i0].x;
    } else {
      ef["touchdown_time_s"] = nullptr;
      ef["touchdown_vertical_speed_m_s"] = nullptr;
      ef["touchdown_ground_speed_m_s"] = nullptr;
      ef["distance_after_failure_m"] = nullptr;
    }
    // the glide: after the top, ending 1 s before touchdown (the flare and ground effect left out)
    const double t_end = down ? (*down)["time_s"].get<double>() - 1.0 : s.back().t + 1.0;
    ef["steady_glide"] = steady_glide(s, top, std::min(index_at(s, t_end), s.size()));
    out["engine_failure"] = ef;
  }
  return out;
}

}  // namespace gyro::scenarios
