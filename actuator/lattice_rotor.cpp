#include "actuator/lattice_rotor.hpp"

#include "core/error.hpp"
#include "core/format.hpp"

namespace gyro::actuator {

LatticeRotor::LatticeRotor(BladeElementDisc disc, core::LatticeUnits units, AirProperties air,
                           std::optional<double> precone, double blade_flap_inertia)
    : disc_(std::move(disc)),
      units_(units),
      air_(air),
      precone_(precone),
      blade_flap_inertia_(blade_flap_inertia) {
  if (precone_) state_.flap.coning_rad = *precone_;
}

std::vector<std::array<double, 3>> LatticeRotor::sample_points(const HubPose& pose) const {
  const auto hub = disc_.points(state_.flap);
  std::vector<std::array<double, 3>> out(hub.size());
  for (std::size_t k = 0; k < hub.size(); ++k) {
    const Vec3 w = (pose.centre_m + pose.hub_to_world * hub[k]) / units_.dx_m;
    out[k] = {w.x(), w.y(), w.z()};
  }
  return out;
}

const RotorState& LatticeRotor::update(
    const std::function<std::vector<std::array<double, 3>>(const std::vector<std::array<double, 3>>&)>&
        lattice_velocity,
    const HubPose& pose, double omega, const DiscControls& controls, SourceSpreader& spreader,
    const std::vector<lbm::Flag>& flags) {
  const auto points = sample_points(pose);
  const auto u_lat = lattice_velocity(points);
  // Air velocity relative to the hub, hub axes, SI.
  const core::Quat world_to_hub = pose.hub_to_world.conjugate();
  std::vector<Vec3> air(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec3 u = Vec3(u_lat[k][0], u_lat[k][1], u_lat[k][2]) * (units_.dx_m / units_.dt_s);
    if (!u.allFinite())
      throw core::SimulationError(
          core::fmt("rotor: non-finite flow velocity at disc point {} (lattice {:.2f}, "
                    "{:.2f}, {:.2f}): the flow has diverged",
                    k, points[k][0], points[k][1], points[k][2]));
    air[k] = world_to_hub * (u - pose.velocity_m_s);
  }
  const HubRotation hub{world_to_hub * pose.rate_rad_s, blade_flap_inertia_};
  if (precone_) {
    TeeterSolution s = solve_teeter(disc_, air, omega, controls, *precone_, state_.flap, air_, hub);
    state_.flap = s.flap;
    state_.loads = std::move(s.loads);
    state_.flap_iterations = s.iterations;
  } else {
    state_.loads = disc_.loads(air, omega, controls, state_.flap, air_, hub.rate_rad_s);
    state_.flap_iterations = 0;
  }
  state_.force_world_n = pose.hub_to_world * state_.loads.force_n;
  state_.moment_world_n_m = pose.hub_to_world * state_.loads.moment_n_m;
  // The reaction goes where the loads were computed: the points the flow was sampled at.
  const double to_lattice = 1.0 / units_.to_si_force(1.0);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec3 f = (pose.hub_to_world * state_.loads.point_force_n[k]) * to_lattice;
    spreader.add(points[k], {f.x(), f.y(), f.z()}, flags);
  }
  return state_;
}

}  // namespace gyro::actuator
