#pragma once
/// actuator/lattice_rotor.hpp — a blade-element disc living in the lattice (DESIGN.md §1, §5): each
/// coupling step it samples the flow at its polar grid, computes the blade loads (and, for a teetering
/// rotor, the teeter angles), and spreads the reaction onto the cells. Coupling is explicit: the flow
/// the disc sees is the one left by the previous step.
#include <functional>
#include <numbers>
#include <optional>

#include "actuator/blade_element.hpp"
#include "actuator/flapping.hpp"
#include "actuator/source_spreading.hpp"
#include "core/units.hpp"

namespace gyro::actuator {

/// Where a disc sits in the lattice frame: hub centre in metres from the centre of cell (0, 0, 0),
/// the hub-to-world rotation, the hub's own velocity relative to the lattice frame (the aircraft's
/// rotation moves it; zero in 3-DOF) and its angular velocity (the aircraft's, lattice axes).
struct HubPose {
  Vec3 centre_m = Vec3::Zero();
  core::Quat hub_to_world = core::Quat::Identity();
  Vec3 velocity_m_s = Vec3::Zero();
  Vec3 rate_rad_s = Vec3::Zero();
};

/// Hub axes of a rotor on the aircraft: the body attitude (body to world), then the rotor shaft pitch
/// φ_R (positive tilts the disc back, a nose-up rotation about the body's y axis) and the shaft bank
/// (positive tilts the disc to the right, about the body's x axis).
inline core::Quat rotor_hub_to_world(const core::Quat& body_to_world, double shaft_pitch_rad,
                                     double bank_rad) {
  return body_to_world * core::axis_angle(Vec3::UnitY(), -shaft_pitch_rad) *
         core::axis_angle(Vec3::UnitX(), bank_rad);
}
/// Hub axes of a tractor propeller: its thrust axis (hub z) along the body's x axis, then pitched and
/// yawed by the small installation angles (positive: thrust line up, thrust line to the left).
inline core::Quat propeller_hub_to_world(const core::Quat& body_to_world, double up_rad = 0.0,
                                         double left_rad = 0.0) {
  return body_to_world * core::axis_angle(Vec3::UnitZ(), left_rad) *
         core::axis_angle(Vec3::UnitY(), -up_rad) * core::axis_angle(Vec3::UnitY(), std::numbers::pi / 2);
}

/// Loads in world axes (on the rotor), added to the hub-axis DiscLoads.
struct RotorState {
  DiscLoads loads;  // hub axes
  FlapState flap;
  Vec3 force_world_n = Vec3::Zero();
  Vec3 moment_world_n_m = Vec3::Zero();  // about the hub centre
  int flap_iterations = 0;
};

class LatticeRotor {
 public:
  /// `teetering_precone_rad`: set for a teetering rotor (teeter angles solved each step); unset, the
  /// disc keeps the flapping state given to update() (a propeller: none). `blade_flap_inertia_kg_m2`:
  /// one blade's inertia about its flap hinge, for the Coriolis moment of a rotating hub.
  LatticeRotor(BladeElementDisc disc, core::LatticeUnits units, AirProperties air,
               std::optional<double> teetering_precone_rad, double blade_flap_inertia_kg_m2 = 0.0);

  const BladeElementDisc& disc() const { return disc_; }
  /// Disc points for the current flapping state in lattice coordinates (where the flow is sampled).
  std::vector<std::array<double, 3>> sample_points(const HubPose& pose) const;
  /// One coupling step. `lattice_velocity` returns the lattice-unit velocity at lattice points (the
  /// solver's trilinear sample). Returns the rotor's state; the reaction is added to `spreader`.
  const RotorState& update(
      const std::function<std::vector<std::array<double, 3>>(const std::vector<std::array<double, 3>>&)>&
          lattice_velocity,
      const HubPose& pose, double omega_rad_s, const DiscControls& controls, SourceSpreader& spreader,
      const std::vector<lbm::Flag>& flags);
  const RotorState& state() const { return state_; }
  void set_flap(const FlapState& f) { state_.flap = f; }

 private:
  BladeElementDisc disc_;
  core::LatticeUnits units_;
  AirProperties air_;
  std::optional<double> precone_;
  double blade_flap_inertia_ = 0.0;
  RotorState state_;
};

/// The solver's trilinear sample as the lattice-velocity function update() takes.
template <class Solver>
auto lattice_sampler(const Solver& s) {
  return [&s](const std::vector<std::array<double, 3>>& pts) {
    const auto m = s.sample(pts);
    std::vector<std::array<double, 3>> u(m.size());
    for (std::size_t k = 0; k < m.size(); ++k) u[k] = {m[k].ux, m[k].uy, m[k].uz};
    return u;
  };
}

}  // namespace gyro::actuator
