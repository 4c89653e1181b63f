#pragma once
/// actuator/blade_element.hpp — the blade-element (VBM) disc: geometry, controls, flapping state, and
/// the time-averaged loads of N_b blades from the air velocity at a polar grid of points (DESIGN.md §5).
///
/// Hub axes H: z_h along the shaft (the thrust side), x_h forward, y_h left. Azimuth ψ is measured in
/// the sense of rotation from the blade pointing aft (−x_h), so ψ = 90° is the advancing side. A blade
/// flaps by β(ψ) = β0 − a1 cos ψ − b1 sin ψ (a1 > 0 tilts the tip-path plane back, b1 > 0 towards
/// ψ = 90°). Section velocities are those of classical rotor theory (Johnson, Helicopter Theory 1980,
/// §5.2): u_T along the blade's motion, u_P through the disc, positive downwards relative to the blade.
#include <memory>
#include <string>
#include <vector>

#include "actuator/airfoil.hpp"
#include "core/frames.hpp"

namespace gyro::actuator {

using core::Vec3;

struct BladeStation {
  double r_m = 0.0, chord_m = 0.2, twist_rad = 0.0;
};

struct RotorGeometry {
  double radius_m = 4.2;
  double root_cutout_m = 0.0;
  int blades = 2;
  /// Chord and twist along the radius, linear between stations and held beyond the end ones.
  std::vector<BladeStation> stations{{0.0, 0.2, 0.0}};
  std::shared_ptr<const Polar> airfoil;
  int sense = +1;         // +1: counter-clockwise seen from the thrust side (about +z_h); −1 clockwise
  bool tip_loss = false;  // Prandtl's tip-loss factor on the section loads

  double chord_at(double r_m) const;
  double twist_at(double r_m) const;
  /// Geometric solidity N_b ∫ c dr / (π R²) over the blade (root cut-out excluded).
  double solidity() const;
  /// Throws core::ConfigError naming `where` and the offending field.
  void validate(const std::string& where) const;
};

/// Pitch of a section: θ = θ0 + twist(r) + θ1c cos ψ + θ1s sin ψ.
struct DiscControls {
  double collective_rad = 0.0, cyclic_cos_rad = 0.0, cyclic_sin_rad = 0.0;
};

struct FlapState {
  double coning_rad = 0.0, a1_rad = 0.0, b1_rad = 0.0;
  double beta(double psi) const;
  double beta_dpsi(double psi) const;  // dβ/dψ
};

struct AirProperties {
  double density_kg_m3 = 1.225;
  double dynamic_viscosity_pa_s = 1.789e-5;
  double speed_of_sound_m_s = 340.3;
};

struct DiscGrid {
  int radial = 16;     // equal strips between root cut-out and tip, loads at their midpoints
  int azimuthal = 36;  // equal sectors, points at ψ_j = 2π j / n
};

/// Loads of the rotor, time-averaged over a revolution, hub axes.
struct DiscLoads {
  Vec3 force_n = Vec3::Zero();      // the air's force on the rotor
  Vec3 moment_n_m = Vec3::Zero();   // about the hub centre
  double thrust_n = 0.0;            // force · z_h
  double aero_torque_n_m = 0.0;     // about the shaft, > 0 where the air drives the rotor round
  double profile_torque_n_m = 0.0;  // the part of it from section drag alone (≤ 0): the scale of the
                                    // torque balance in autorotation
  double power_w = 0.0;             // −Q_aero Ω: > 0 where the rotor takes power to turn
  /// Where that power goes (power_w = air_power_w + profile_power_w + flap_power_w, exactly): the
  /// work rate of the rotor's forces on the air at the air velocity given (its frame), the section
  /// drag's dissipation D·W (W the speed of the air relative to the section), and the flapping
  /// motion's share (the blade's force times its velocity from flapping and from the hub's own
  /// rotation: 0 in a steady teeter on a hub that does not rotate).
  double air_power_w = 0.0, profile_power_w = 0.0, flap_power_w = 0.0;
  /// One blade's aerodynamic moment about its flap hinge (on the shaft axis), flap-up positive:
  /// mean and first harmonics (1/π)∫M cos ψ dψ, (1/π)∫M sin ψ dψ.
  double flap_moment_mean_n_m = 0.0, flap_moment_cos_n_m = 0.0, flap_moment_sin_n_m = 0.0;
  /// The rotor's force on the air at each grid point (N, hub axes): what the lattice receives.
  std::vector<Vec3> point_force_n;
  /// Per point, for monitoring: section angle of attack, Mach number, and the force per unit span on
  /// the blade normal to it (e_n, flap-up) and along its motion (e_t, forward: negative is drag).
  std::vector<double> alpha_rad, mach, normal_force_n_m, inplane_force_n_m;
};

class BladeElementDisc {
 public:
  BladeElementDisc(RotorGeometry geometry, DiscGrid grid);
  const RotorGeometry& geometry() const { return geo_; }
  const DiscGrid& grid() const { return grid_; }
  int point_count() const { return grid_.radial * grid_.azimuthal; }
  /// Point index of (radial i, azimuthal j).
  int index(int i, int j) const { return j * grid_.radial + i; }
  double radius_m(int i) const { return radius_[std::size_t(i)]; }
  double strip_m() const { return dr_; }
  double azimuth_rad(int j) const;
  /// Section positions (hub axes, m) for a flapping state: where the flow is sampled and loads go.
  std::vector<Vec3> points(const FlapState& flap) const;
  /// Loads for the air velocity (m/s, hub axes, relative to the hub centre) at each point of points().
  /// `omega_rad_s` ≥ 0 is the rotor speed in its sense of rotation; `hub_rate_rad_s` the angular
  /// velocity of the hub axes themselves (the aircraft's pitch and roll rates, hub axes), which moves
  /// each section by ω_h × r on top of its spin and flapping.
  DiscLoads loads(const std::vector<Vec3>& air_velocity, double omega_rad_s, const DiscControls& controls,
                  const FlapState& flap, const AirProperties& air,
                  const Vec3& hub_rate_rad_s = Vec3::Zero()) const;

 private:
  RotorGeometry geo_;
  DiscGrid grid_;
  double dr_ = 0.0;
  std::vector<double> radius_, chord_, twist_;
};

/// Thrust and torque coefficients on the tip speed: C_T = T/(ρ A (ΩR)²), C_Q = Q/(ρ A (ΩR)² R).
double thrust_coefficient(double thrust_n, double rho, double radius_m, double omega_rad_s);
double torque_coefficient(double torque_n_m, double rho, double radius_m, double omega_rad_s);

}  // namespace gyro::actuator
