#pragma once
/// dynamics/landing_gear.hpp — contact points on a flat runway (DESIGN.md §6): spring–damper normal
/// force, rolling resistance μ N against the rolling motion while in contact (it vanishes when the
/// wheel leaves the ground), brakes, side friction, and the liftoff / touchdown events.
///
/// Friction is regularised, F = μ N tanh(v / v_ref) with v_ref = 0.05 m/s, so it is continuous at
/// rest (a Coulomb step would make the fixed-step integrator chatter); above 0.2 m/s it is within
/// 0.1 % of μ N.
#include <optional>
#include <string>
#include <vector>

#include "dynamics/rigid_body.hpp"

namespace gyro::dynamics {

struct GearPoint {
  std::string name;
  Vec3 position_body_m = Vec3::Zero();  // contact point (tyre bottom at zero load), from the c.g.
  double stiffness_n_m = 50000.0;
  double damping_n_s_m = 3000.0;
  double rolling_friction = 0.05;  // μ_r: rolling resistance coefficient
  double brake_friction = 0.0;     // μ added at full brake (0 on a wheel without a brake)
  double side_friction = 0.6;      // μ against sideways sliding
};

struct GearContact {
  bool in_contact = false;
  double compression_m = 0.0;
  double normal_force_n = 0.0;
  Vec3 force_world_n = Vec3::Zero();
};

struct GearLoads {
  Vec3 force_world_n = Vec3::Zero();
  Vec3 moment_body_n_m = Vec3::Zero();  // about the c.g.
  double normal_force_n = 0.0;          // Σ N
  double rolling_resistance_n = 0.0;    // magnitude of the rolling-resistance and brake force
  std::vector<GearContact> points;
  bool any_contact() const;
};

/// Loads of the gear on a runway at height `ground_z_m` (world), with the brake at `brake` ∈ [0, 1].
GearLoads gear_loads(const std::vector<GearPoint>& gear, const BodyState& s, double ground_z_m,
                     double brake = 0.0);

/// Throws core::ConfigError naming `where` when a gear point's coefficients are out of range, or when
/// the c.g. (body origin) does not lie inside the gear's footprint (the polygon of the points' x, y):
/// such an aircraft tips over on the ground.
void validate_gear(const std::vector<GearPoint>& gear, const std::string& where);

struct GearEvent {
  enum Kind { Liftoff, Touchdown } kind;
  double time_s;
  double distance_m;  // c.g. x in world axes
  double vertical_speed_m_s;
  double ground_speed_m_s;
};

/// Watches the contact state step by step: liftoff when the last wheel leaves the ground after a
/// ground run, touchdown when the first one meets it after flight. A touchdown is reported with the
/// last airborne state (the speed it arrived at: within g·dt of the contact instant, before the
/// dampers act); a liftoff with the first airborne one.
class GearEventTracker {
 public:
  std::optional<GearEvent> update(double t_s, const BodyState& s, const GearLoads& l);
  const std::vector<GearEvent>& events() const { return events_; }
  /// Checkpoints (core/archive.hpp): the contact history the next update compares against.
  template <class Ar>
  void serialize(Ar& ar) {
    ar(was_on_ground_, last_t_, last_, events_);
  }

 private:
  std::optional<bool> was_on_ground_;
  double last_t_ = 0.0;
  BodyState last_;
  std::vector<GearEvent> events_;
};

}  // namespace gyro::dynamics
