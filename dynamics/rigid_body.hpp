#pragma once
/// dynamics/rigid_body.hpp — the aircraft as a rigid body (DESIGN.md §6): quaternion attitude, full
/// inertia tensor, 6-DOF or 3-DOF (forces only, attitude held, as in the seed's takeoff studies), and
/// the speeds of the rotor and propeller carried in the same state vector so one integrator advances
/// them together. Fixed-step classical Runge–Kutta (RK4), cheap enough to run at the LBM step.
///
/// Axes (DESIGN.md §3): world W (x along the runway, y left, z up), body B (x forward, y left, z up).
/// Translation in W; angular velocity and moments in B, about the centre of gravity.
#include <functional>
#include <string>
#include <vector>

#include "core/frames.hpp"

namespace gyro::dynamics {

using core::Mat3;
using core::Quat;
using core::Vec3;

struct MassProperties {
  double mass_kg = 450.0;
  Mat3 inertia_kg_m2 = Mat3::Identity();  // about the c.g., body axes
  /// Throws core::ConfigError naming `where` (mass ≤ 0, inertia not symmetric positive definite or
  /// violating the triangle inequalities of principal moments).
  void validate(const std::string& where) const;
};

enum class Freedom { SixDof, ThreeDof };

struct BodyState {
  Vec3 position_m = Vec3::Zero();    // c.g., world
  Vec3 velocity_m_s = Vec3::Zero();  // c.g., world
  Quat attitude = Quat::Identity();  // body to world
  Vec3 omega_body_rad_s = Vec3::Zero();
  std::vector<double> spin_rad_s;  // rotor and propeller speeds
};

/// Checkpoints (core/archive.hpp).
template <class Ar>
void serialize(Ar& ar, BodyState& s) {
  ar(s.position_m, s.velocity_m_s, s.attitude, s.omega_body_rad_s, s.spin_rad_s);
}

/// What acts on the aircraft at a state: force in world axes, moment about the c.g. in body axes, and
/// the angular accelerations of the spinning parts (from their own torque balances).
struct Loads {
  Vec3 force_world_n = Vec3::Zero();
  Vec3 moment_body_n_m = Vec3::Zero();
  std::vector<double> spin_acceleration_rad_s2;
};

using LoadsFunction = std::function<Loads(double t_s, const BodyState&)>;

class RigidBody {
 public:
  RigidBody(MassProperties mass, Freedom freedom);
  const MassProperties& mass() const { return mass_; }
  Freedom freedom() const { return freedom_; }
  /// One RK4 step of dt from t; `loads` is evaluated four times. The attitude is renormalised after
  /// the step; in 3-DOF it and the angular velocity are held.
  BodyState step(const BodyState& s, double t_s, double dt_s, const LoadsFunction& loads) const;
  /// Kinetic energy (translation + rotation) and angular momentum about the c.g. in world axes.
  double kinetic_energy_j(const BodyState& s) const;
  Vec3 angular_momentum_world(const BodyState& s) const;

 private:
  struct Rate {
    Vec3 dx, dv;
    Eigen::Vector4d dq;  // quaternion (w, x, y, z) rate
    Vec3 domega;
    std::vector<double> dspin;
  };
  Rate rate(const BodyState& s, const Loads& l) const;
  BodyState advanced(const BodyState& s, const Rate& r, double h) const;
  MassProperties mass_;
  Freedom freedom_;
  Mat3 inverse_inertia_;
};

}  // namespace gyro::dynamics
