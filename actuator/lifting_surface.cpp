#include "actuator/lifting_surface.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/format.hpp"

namespace gyro::actuator {

void SurfacePanel::validate(const std::string& where) const {
  const std::string w = where + " panel '" + name + "'";
  if ((tip_m - root_m).norm() < 1e-6) throw core::ConfigError(w + ": root_m and tip_m coincide (no span)");
  if (!(chord_m > 0)) throw core::ConfigError(core::fmt("{}: chord_m = {}; must be > 0", w, chord_m));
  if (elements < 1 || elements > 200)
    throw core::ConfigError(core::fmt("{}: elements = {}; allowed: 1 … 200", w, elements));
  if (!airfoil) throw core::ConfigError(w + ": no airfoil");
  const Vec3 span = (tip_m - root_m).normalized();
  if (std::abs(span.x()) > 0.9)
    throw core::ConfigError(w +
                            ": the span runs along the body's x axis; a lifting panel needs its span "
                            "across the flow");
}

LiftingSurfaces::LiftingSurfaces(std::vector<SurfacePanel> panels, core::LatticeUnits units,
                                 AirProperties air)
    : panels_(std::move(panels)), units_(units), air_(air) {
  for (const auto& p : panels_) {
    p.validate("lifting surface");
    const Vec3 span = (p.tip_m - p.root_m).normalized();
    // forward chord: body x without its span component, then nose-up by the incidence about the span
    Vec3 chord = (Vec3::UnitX() - Vec3::UnitX().dot(span) * span).normalized();
    Vec3 normal = chord.cross(span);
    const Vec3 up = std::abs(normal.z()) > 1e-6 ? Vec3::UnitZ() : Vec3::UnitY();
    if (normal.dot(up) < 0) normal = -normal;
    // nose-up: the chord turns toward the lift direction
    const Vec3 c = std::cos(p.incidence_rad) * chord + std::sin(p.incidence_rad) * normal;
    const Vec3 nrm = std::cos(p.incidence_rad) * normal - std::sin(p.incidence_rad) * chord;
    const double length = (p.tip_m - p.root_m).norm(), ds = length / p.elements;
    for (int e = 0; e < p.elements; ++e) {
      const Vec3 pt = p.root_m + (e + 0.5) * ds * span;
      const double hand = span.cross(-c).dot(nrm) > 0 ? 1.0 : -1.0;
      elements_.push_back({pt, span, c, nrm, hand, ds * p.chord_m, p.chord_m, p.airfoil.get()});
    }
  }
  count_ = elements_.size();
  state_.elements.resize(count_);
}

SurfaceLoads LiftingSurfaces::loads(const std::vector<Vec3>& air_m_s, const core::Quat& body_to_world) const {
  SurfaceLoads out;
  out.elements.resize(count_);
  for (std::size_t k = 0; k < count_; ++k) {
    const Element& e = elements_[k];
    const Vec3 u = body_to_world.conjugate() * air_m_s[k];  // body axes
    // the part of the air velocity in the section plane (spanwise flow carries no section load)
    const Vec3 u_ip = u - u.dot(e.span) * e.span;
    const double speed = u_ip.norm();
    SurfaceElementState& s = out.elements[k];
    s.point_body_m = e.point;
    s.speed_m_s = speed;
    if (speed < 1e-9) continue;
    const double alpha = std::atan2(u_ip.dot(e.normal), -u_ip.dot(e.chord));
    const double re = air_.density_kg_m3 * speed * e.chord_m / air_.dynamic_viscosity_pa_s;
    const auto co = e.polar->at(alpha, re, speed / air_.speed_of_sound_m_s);
    const double q = 0.5 * air_.density_kg_m3 * speed * speed * e.area_m2;
    const Vec3 drag_dir = u_ip / speed;                     // drag along the air's motion
    const Vec3 lift_dir = e.hand * e.span.cross(drag_dir);  // ⊥ to it, +normal for air from ahead
    const Vec3 f_body = q * (co.cl * lift_dir + co.cd * drag_dir);
    s.alpha_rad = alpha;
    s.force_world_n = body_to_world * f_body;
    out.force_world_n += s.force_world_n;
    out.moment_world_n_m += (body_to_world * e.point).cross(s.force_world_n);
  }
  return out;
}

const SurfaceLoads& LiftingSurfaces::update(
    const std::function<std::vector<std::array<double, 3>>(const std::vector<std::array<double, 3>>&)>&
        lattice_velocity,
    const Vec3& cg_lattice, const core::Quat& body_to_world, SourceSpreader& spreader,
    const std::vector<lbm::Flag>& flags, const Vec3& body_rate_world) {
  if (count_ == 0) return state_;
  std::vector<std::array<double, 3>> pts(count_);
  for (std::size_t k = 0; k < count_; ++k) {
    const Vec3 p = cg_lattice + (body_to_world * elements_[k].point) / units_.dx_m;
    pts[k] = {p.x(), p.y(), p.z()};
  }
  const auto u = lattice_velocity(pts);
  std::vector<Vec3> air(count_);
  for (std::size_t k = 0; k < count_; ++k) {
    // the air relative to the element, which the aircraft's rotation moves at ω × r
    air[k] = Vec3(u[k][0], u[k][1], u[k][2]) * (units_.dx_m / units_.dt_s) -
             body_rate_world.cross(body_to_world * elements_[k].point);
    if (!air[k].allFinite())
      throw core::SimulationError(
          core::fmt("lifting surface element {} at lattice ({:.1f}, {:.1f}, {:.1f}): the "
                    "sampled flow is not finite",
                    k, pts[k][0], pts[k][1], pts[k][2]));
  }
  state_ = loads(air, body_to_world);
  const double to_lattice = 1.0 / units_.to_si_force(1.0);
  for (std::size_t k = 0; k < count_; ++k) {
    const Vec3 f = -state_.elements[k].force_world_n * to_lattice;  // the element's force on the air
    spreader.add(pts[k], {f.x(), f.y(), f.z()}, flags);
  }
  return state_;
}

}  // namespace gyro::actuator
