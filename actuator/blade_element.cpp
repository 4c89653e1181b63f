#include "actuator/blade_element.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace gyro::actuator {

namespace {
using core::kPi;

/// Linear interpolation of a station field, held beyond the ends.
template <class Get>
double along_span(const std::vector<BladeStation>& s, double r, Get get) {
  if (r <= s.front().r_m) return get(s.front());
  if (r >= s.back().r_m) return get(s.back());
  std::size_t hi = 1;
  while (s[hi].r_m < r) ++hi;
  const double t = (r - s[hi - 1].r_m) / (s[hi].r_m - s[hi - 1].r_m);
  return get(s[hi - 1]) + t * (get(s[hi]) - get(s[hi - 1]));
}

/// Prandtl's tip-loss factor F = (2/π) acos(exp(−N_b (1 − x) / (2 x φ))) for inflow angle φ.
double prandtl_tip_loss(int blades, double x, double phi) {
  const double p = std::max(std::abs(phi), 1e-6);
  const double f = 0.5 * blades * (1.0 - x) / (std::max(x, 1e-6) * p);
  return (2.0 / kPi) * std::acos(std::clamp(std::exp(-f), 0.0, 1.0));
}
}  // namespace

double RotorGeometry::chord_at(double r) const {
  return along_span(stations, r, [](const BladeStation& b) { return b.chord_m; });
}
double RotorGeometry::twist_at(double r) const {
  return along_span(stations, r, [](const BladeStation& b) { return b.twist_rad; });
}

double RotorGeometry::solidity() const {
  const int n = 200;
  const double dr = (radius_m - root_cutout_m) / n;
  double area = 0.0;
  for (int i = 0; i < n; ++i) area += chord_at(root_cutout_m + (i + 0.5) * dr) * dr;
  return blades * area / (kPi * radius_m * radius_m);
}

void RotorGeometry::validate(const std::string& where) const {
  auto bad = [&](const std::string& what) { throw core::ConfigError(where + ": " + what); };
  if (!(radius_m > 0)) bad("radius_m must be > 0");
  if (!(root_cutout_m >= 0 && root_cutout_m < radius_m)) bad("root_cutout_m must lie in [0, radius_m)");
  if (blades < 1 || blades > 12) bad("blades must be 1..12");
  if (sense != 1 && sense != -1) bad("sense must be +1 (counter-clockwise) or -1 (clockwise)");
  if (stations.empty()) bad("at least one blade station (r_m, chord_m, twist) is needed");
  for (std::size_t i = 0; i < stations.size(); ++i) {
    if (!(stations[i].chord_m > 0)) bad("chord_m must be > 0 at every station");
    if (i > 0 && !(stations[i].r_m > stations[i - 1].r_m)) bad("station radii must increase");
  }
  if (!airfoil) bad("no airfoil");
}

double FlapState::beta(double psi) const {
  return coning_rad - a1_rad * std::cos(psi) - b1_rad * std::sin(psi);
}
double FlapState::beta_dpsi(double psi) const { return a1_rad * std::sin(psi) - b1_rad * std::cos(psi); }

BladeElementDisc::BladeElementDisc(RotorGeometry geometry, DiscGrid grid)
    : geo_(std::move(geometry)), grid_(grid) {
  geo_.validate("rotor");
  if (grid_.radial < 2 || grid_.azimuthal < 8)
    throw core::ConfigError("rotor grid: need at least 2 radial and 8 azimuthal points");
  dr_ = (geo_.radius_m - geo_.root_cutout_m) / grid_.radial;
  for (int i = 0; i < grid_.radial; ++i) {
    const double r = geo_.root_cutout_m + (i + 0.5) * dr_;
    radius_.push_back(r);
    chord_.push_back(geo_.chord_at(r));
    twist_.push_back(geo_.twist_at(r));
  }
}

double BladeElementDisc::azimuth_rad(int j) const { return 2.0 * kPi * j / grid_.azimuthal; }

namespace {
/// Unit vectors of a flapped blade at azimuth ψ: e_r along the blade, e_t along its motion, e_n normal.
struct BladeAxes {
  Vec3 e_r, e_t, e_n;
};
BladeAxes blade_axes(double psi, double beta, int sense) {
  const Vec3 e_r0(-std::cos(psi), -sense * std::sin(psi), 0.0);
  const Vec3 z = Vec3::UnitZ();
  const Vec3 e_t = sense * z.cross(e_r0);
  return {std::cos(beta) * e_r0 + std::sin(beta) * z, e_t, -std::sin(beta) * e_r0 + std::cos(beta) * z};
}
}  // namespace

std::vector<Vec3> BladeElementDisc::points(const FlapState& flap) const {
  std::vector<Vec3> p(static_cast<std::size_t>(point_count()));
  for (int j = 0; j < grid_.azimuthal; ++j) {
    const double psi = azimuth_rad(j);
    const BladeAxes ax = blade_axes(psi, flap.beta(psi), geo_.sense);
    for (int i = 0; i < grid_.radial; ++i) p[std::size_t(index(i, j))] = radius_[std::size_t(i)] * ax.e_r;
  }
  return p;
}

DiscLoads BladeElementDisc::loads(const std::vector<Vec3>& air_velocity, double omega, const DiscControls& c,
                                  const FlapState& flap, const AirProperties& air,
                                  const Vec3& hub_rate) const {
  if (air_velocity.size() != std::size_t(point_count()))
    throw core::ConfigError("rotor loads: one air velocity per disc point is needed");
  DiscLoads out;
  out.point_force_n.assign(std::size_t(point_count()), Vec3::Zero());
  out.alpha_rad.assign(std::size_t(point_count()), 0.0);
  out.mach.assign(std::size_t(point_count()), 0.0);
  out.normal_force_n_m.assign(std::size_t(point_count()), 0.0);
  out.inplane_force_n_m.assign(std::size_t(point_count()), 0.0);
  const double dpsi = 2.0 * kPi / grid_.azimuthal;
  // Time average of N_b blades: a point stands for N_b/(2π) of a blade over its sector.
  const double weight = geo_.blades * dr_ * dpsi / (2.0 * kPi);
  const Vec3 spin = geo_.sense * Vec3::UnitZ();
  for (int j = 0; j < grid_.azimuthal; ++j) {
    const double psi = azimuth_rad(j);
    const double beta = flap.beta(psi);
    const double beta_rate = omega * flap.beta_dpsi(psi);
    const BladeAxes ax = blade_axes(psi, beta, geo_.sense);
    const double theta_psi =
        c.collective_rad + c.cyclic_cos_rad * std::cos(psi) + c.cyclic_sin_rad * std::sin(psi);
    double hinge_moment = 0.0;  // one blade, per unit azimuth: Σ r F·e_n dr
    for (int i = 0; i < grid_.radial; ++i) {
      const std::size_t k = std::size_t(index(i, j));
      const double r = radius_[std::size_t(i)];
      const Vec3 p = r * ax.e_r;
      const Vec3 v_motion = r * beta_rate * ax.e_n + hub_rate.cross(p);  // besides the spin
      const Vec3 v_blade = omega * spin.cross(p) + v_motion;
      const Vec3 v_rel = air_velocity[k] - v_blade;
      const double u_t = -v_rel.dot(ax.e_t), u_p = -v_rel.dot(ax.e_n);
      const double u2 = u_t * u_t + u_p * u_p;
      const double u = std::sqrt(u2);
      if (u < 1e-9) continue;
      const double phi = std::atan2(u_p, u_t);
      const double alpha = wrap_angle(theta_psi + twist_[std::size_t(i)] - phi);
      const double chord = chord_[std::size_t(i)];
      const SectionCoefficients sc = geo_.airfoil->at(
          alpha, air.density_kg_m3 * u * chord / air.dynamic_viscosity_pa_s, u / air.speed_of_sound_m_s);
      double q = 0.5 * air.density_kg_m3 * u2 * chord;
      if (geo_.tip_loss) q *= prandtl_tip_loss(geo_.blades, r / geo_.radius_m, phi);
      const Vec3 w_hat = (-u_t * ax.e_t - u_p * ax.e_n) / u;  // where the air goes, relative to the blade
      const Vec3 l_hat = (u_t * ax.e_n - u_p * ax.e_t) / u;   // lift: normal to it, up for forward flow
      const Vec3 f = q * (sc.cl * l_hat + sc.cd * w_hat);     // per unit span, on the blade
      out.force_n += weight * f;
      out.moment_n_m += weight * p.cross(f);
      out.aero_torque_n_m += weight * spin.dot(p.cross(f));
      out.profile_torque_n_m += weight * spin.dot(p.cross(q * sc.cd * w_hat));
      out.point_force_n[k] = -weight * f;
      out.air_power_w -= weight * f.dot(air_velocity[k]);
      out.profile_power_w += weight * q * sc.cd * u;  // f·v_rel: lift is normal to v_rel, drag along it
      out.flap_power_w += weight * f.dot(v_motion);
      out.alpha_rad[k] = alpha;
      out.mach[k] = u / air.speed_of_sound_m_s;
      out.normal_force_n_m[k] = f.dot(ax.e_n);
      out.inplane_force_n_m[k] = f.dot(ax.e_t);
      hinge_moment += r * f.dot(ax.e_n) * dr_;
    }
    out.flap_moment_mean_n_m += hinge_moment / grid_.azimuthal;
    out.flap_moment_cos_n_m += hinge_moment * std::cos(psi) * dpsi / kPi;
    out.flap_moment_sin_n_m += hinge_moment * std::sin(psi) * dpsi / kPi;
  }
  out.thrust_n = out.force_n.z();
  out.power_w = -out.aero_torque_n_m * omega;
  return out;
}

double thrust_coefficient(double t, double rho, double r, double omega) {
  const double tip = omega * r;
  return t / (rho * kPi * r * r * tip * tip);
}
double torque_coefficient(double q, double rho, double r, double omega) {
  const double tip = omega * r;
  return q / (rho * kPi * r * r * tip * tip * r);
}

}  // namespace gyro::actuator
