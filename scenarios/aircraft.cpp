#include "scenarios/aircraft.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "actuator/airfoil.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/format.hpp"

namespace gyro::scenarios {

namespace {
using core::kDeg;
using core::kRpm;

Vec3 read_vec3(ParamReader& r, const std::string& key, const Vec3& fallback, double min, double max) {
  const auto v = r.numbers(key, {fallback.x(), fallback.y(), fallback.z()}, min, max);
  if (v.size() != 3) r.reject(key, "must hold three numbers [x, y, z]");
  return {v[0], v[1], v[2]};
}

/// Blade geometry: [[r_m, chord_m, twist_deg], ...] or a constant chord and twist.
void read_blade(ParamReader& r, actuator::RotorGeometry& g, const std::string& file, double chord,
                int blades) {
  g.radius_m = r.number("radius_m", g.radius_m, 0.05, 50.0);
  g.blades = r.integer("blades", blades, 1, 12);
  g.root_cutout_m = r.number("root_cutout_r", 0.15, 0.0, 0.6) * g.radius_m;
  if (r.has("stations")) {
    g.stations.clear();
    for (const auto& row : r.rows("stations", 3, -90.0, 90.0)) {
      if (row[0] < 0 || row[0] > g.radius_m || row[1] <= 0)
        r.reject("stations", core::fmt("row [{}, {}, {}]: r must lie in 0 … radius_m and the chord be > 0",
                                       row[0], row[1], row[2]));
      if (!g.stations.empty() && row[0] <= g.stations.back().r_m)
        r.reject("stations", "radii must increase strictly");
      g.stations.push_back({row[0], row[1], row[2] * kDeg});
    }
  } else {
    g.stations = {{0.0, r.number("chord_m", chord, 0.005, 5.0), r.number("twist_deg", 0.0, -45, 45) * kDeg}};
  }
  const std::string airfoil_key = r.text("airfoil", "../../data/airfoils/naca0015_sheldahl_klimas_1981.txt");
  if (airfoil_key == "analytic") {
    // linear lift to ±cl_max and the drag polar δ0 + δ1 α + δ2 α² of the classical gyroplane models
    // (DESIGN.md §11: VPM M16 a = 5.75/rad, δ = 0.0085 − 0.0226 α + 0.45 α²)
    actuator::AnalyticPolarParams p;
    p.lift_slope_per_rad = r.number("lift_slope_per_rad", p.lift_slope_per_rad, 0.5, 8.0);
    p.cl_max = r.number("cl_max", p.cl_max, 0.2, 3.0);
    const auto d = r.numbers("drag_polar", {p.delta0, p.delta1, p.delta2}, -1.0, 5.0);
    if (d.size() != 3) r.reject("drag_polar", "must hold three numbers [δ0, δ1, δ2]");
    p.delta0 = d[0], p.delta1 = d[1], p.delta2 = d[2];
    g.airfoil = std::make_shared<actuator::AnalyticPolar>(p, "analytic");
  } else {
    try {
      g.airfoil = std::make_shared<actuator::AirfoilTable>(
          actuator::load_airfoil_table(path_beside(file, airfoil_key)));
    } catch (const core::ConfigError& e) {
      r.reject("airfoil", e.what());
    }
  }
  const std::string sense = r.choice("sense", "counter-clockwise", {"counter-clockwise", "clockwise"});
  g.sense = sense == "clockwise" ? -1 : +1;
  g.tip_loss = r.boolean("tip_loss", false);
}

FuselagePart read_part(ParamReader& r, const std::string& file) {
  FuselagePart f;
  const std::string shape = r.choice("shape", "ellipsoid", {"ellipsoid", "box", "cylinder", "stl"});
  f.centre_m = read_vec3(r, "centre_m", Vec3::Zero(), -50, 50);
  if (shape == "stl") {
    // A closed surface in the file's own units and axes: scaled to metres (e.g. 0.001 for mm); its
    // axes must be the body axes (x forward, y left, z up); its origin goes to centre_m.
    f.shape = FuselagePart::Shape::Mesh;
    const std::string path = path_beside(file, r.text("file", ""));
    const double scale = r.number("scale", 1.0, 1e-6, 1e6);
    try {
      auto tris = lbm::load_stl(path);
      for (auto& t : tris)
        for (auto& v : t.v)
          for (auto& x : v) x *= scale;
      f.mesh = std::make_shared<lbm::MeshInside>(std::move(tris));
    } catch (const core::ConfigError& e) {
      r.reject("file", e.what());
    }
  } else if (shape == "ellipsoid") {
    f.shape = FuselagePart::Shape::Ellipsoid;
    f.size_m = read_vec3(r, "semi_axes_m", Vec3(1, 0.5, 0.5), 1e-3, 50);
  } else if (shape == "box") {
    f.shape = FuselagePart::Shape::Box;
    f.size_m = read_vec3(r, "size_m", Vec3(1, 1, 1), 1e-3, 100);
  } else {
    f.shape = FuselagePart::Shape::Cylinder;
    f.size_m = Vec3(r.number("radius_m", 0.1, 1e-3, 50), r.number("length_m", 1.0, 1e-3, 100), 0);
    f.axis = read_vec3(r, "axis", Vec3::UnitX(), -1, 1);
    if (f.axis.norm() < 1e-9) r.reject("axis", "must not be zero");
    f.axis.normalize();
  }
  r.finish();
  return f;
}
}  // namespace

bool FuselagePart::contains(const Vec3& p) const {
  const Vec3 d = p - centre_m;
  switch (shape) {
    case Shape::Ellipsoid:
      return d.cwiseQuotient(size_m).squaredNorm() <= 1.0;
    case Shape::Box:
      return (d.cwiseAbs() - 0.5 * size_m).maxCoeff() <= 0.0;
    case Shape::Cylinder: {
      const double along = d.dot(axis);
      return std::abs(along) <= 0.5 * size_m.y() &&
             (d - along * axis).squaredNorm() <= size_m.x() * size_m.x();
    }
    case Shape::Mesh:
      return mesh->contains({d.x(), d.y(), d.z()});
  }
  return false;
}

bool Aircraft::fuselage_contains(const Vec3& p) const {
  return std::any_of(fuselage.begin(), fuselage.end(), [&](const FuselagePart& f) { return f.contains(p); });
}

Aircraft read_aircraft(toml::table& table, const std::string& file) {
  Aircraft a;
  a.file = file;
  ParamReader top(table, file, "");
  a.name = top.text("name", std::filesystem::path(file).stem().string());
  {
    ParamReader m(top.table("mass"), file, "mass.");
    a.mass.mass_kg = m.number("mass_kg", 450.0, -1e9, 1e6);
    if (a.mass.mass_kg <= 0) m.reject("mass_kg", core::fmt("= {}; the mass must be > 0", a.mass.mass_kg));
    const double ixx = m.number("ixx_kg_m2", 300.0, 1e-6, 1e7), iyy = m.number("iyy_kg_m2", 900.0, 1e-6, 1e7);
    const double izz = m.number("izz_kg_m2", 700.0, 1e-6, 1e7), ixz = m.number("ixz_kg_m2", 0.0, -1e7, 1e7);
    a.mass.inertia_kg_m2 << ixx, 0, -ixz, 0, iyy, 0, -ixz, 0, izz;
    m.finish();
    a.mass.validate(file + ": [mass]");
  }
  if (!top.has_table("rotor"))
    top.reject("rotor",
               "is missing: a gyroplane needs a [rotor] (its lift comes from the autorotating rotor)");
  {
    ParamReader r(top.table("rotor"), file, "rotor.");
    a.rotor.hub_m = read_vec3(r, "hub_m", Vec3(0, 0, 1.6), -20, 20);
    read_blade(r, a.rotor.geometry, file, 0.2, 2);
    a.rotor_precone_rad = r.number("precone_deg", 2.0, -5, 10) * kDeg;
    a.rotor.grid = {r.integer("disc_radial", 12, 2, 200), r.integer("disc_azimuthal", 36, 8, 720)};
    a.rotor_speed.inertia_kg_m2 = r.number("inertia_kg_m2", 140.0, 1e-3, 1e5);
    a.rotor_speed.friction_torque_n_m = r.number("friction_torque_n_m", 5.0, 0.0, 1e4);
    ParamReader d(r.table("prerotator"), file, "rotor.prerotator.");
    a.rotor_speed.drive.max_torque_n_m = d.number("max_torque_n_m", 400.0, 0.0, 1e5);
    a.rotor_speed.drive.max_power_w = d.number("max_power_w", 15000.0, 0.0, 1e7);
    a.rotor_speed.drive.limit_speed_rad_s = d.number("limit_rpm", 200.0, 0.0, 2000) * kRpm;
    d.finish();
    r.finish();
    a.rotor.geometry.validate(file + ": [rotor]");
    a.rotor_speed.validate((file + ": [rotor]").c_str());
  }
  if (!top.has_table("propeller")) top.reject("propeller", "is missing: the aircraft needs a [propeller]");
  {
    ParamReader r(top.table("propeller"), file, "propeller.");
    a.propeller.hub_m = read_vec3(r, "hub_m", Vec3(1.9, 0, 0.2), -20, 20);
    a.propeller.geometry.radius_m = 0.86;
    read_blade(r, a.propeller.geometry, file, 0.1, 3);
    a.propeller_up_rad = r.number("thrust_up_deg", 0.0, -20, 20) * kDeg;
    a.propeller_left_rad = r.number("thrust_left_deg", 0.0, -20, 20) * kDeg;
    a.propeller.grid = {r.integer("disc_radial", 6, 2, 100), r.integer("disc_azimuthal", 24, 8, 720)};
    r.finish();
    a.propeller.geometry.validate(file + ": [propeller]");
  }
  {
    ParamReader e(top.table("engine"), file, "engine.");
    a.engine.max_power_w = e.number("max_power_w", 75000.0, 0.0, 1e7);
    a.engine.max_torque_n_m = e.number("max_torque_n_m", 300.0, 0.0, 1e6);
    a.engine.inertia_kg_m2 = e.number("inertia_kg_m2", 0.6, 1e-4, 1e4);
    a.engine.drag_torque_n_m = e.number("drag_torque_n_m", 15.0, 0.0, 1e5);
    if (e.has("power_curve_rpm_w"))
      for (const auto& row : e.rows("power_curve_rpm_w", 2, 0.0, 1e8))
        a.engine.power_curve_rpm_w.push_back({row[0], row[1]});
    e.finish();
    a.engine.validate(file + ": [engine]");
  }
  {
    ParamReader f(top.table("fuselage"), file, "fuselage.");
    const std::string loads = f.choice("loads", "drag_area", {"drag_area", "flow"});
    a.fuselage_loads = loads == "flow" ? FuselageLoads::Flow : FuselageLoads::DragArea;
    a.drag_area_m2 = f.number("drag_area_m2", 0.8, 0.0, 100.0);
    for (toml::table* t : f.tables("parts")) {
      ParamReader pr(*t, file, "fuselage.parts.");
      a.fuselage.push_back(read_part(pr, file));
    }
    f.finish();
  }
  for (toml::table* t : top.tables("surfaces")) {
    ParamReader r(*t, file, "surfaces.");
    actuator::SurfacePanel sp;
    sp.name = r.text("name", core::fmt("surface {}", a.surfaces.size() + 1));
    sp.root_m = read_vec3(r, "root_m", Vec3(-2, 0, 0), -20, 20);
    sp.tip_m = read_vec3(r, "tip_m", Vec3(-2, 1, 0), -20, 20);
    sp.chord_m = r.number("chord_m", 0.4, 0.01, 10);
    sp.incidence_rad = r.number("incidence_deg", 0.0, -30, 30) * kDeg;
    sp.elements = r.integer("elements", 4, 1, 200);
    const std::string airfoil =
        path_beside(file, r.text("airfoil", "../../data/airfoils/naca0015_sheldahl_klimas_1981.txt"));
    try {
      sp.airfoil = std::make_shared<actuator::AirfoilTable>(actuator::load_airfoil_table(airfoil));
      sp.validate(file + ": [[surfaces]]");
    } catch (const core::ConfigError& e) {
      r.reject("airfoil", e.what());
    }
    r.finish();
    a.surfaces.push_back(sp);
  }
  for (toml::table* t : top.tables("gear")) {
    ParamReader g(*t, file, "gear.");
    dynamics::GearPoint p;
    p.name = g.text("name", core::fmt("gear {}", a.gear.size() + 1));
    p.position_body_m = read_vec3(g, "position_m", Vec3(0, 0, -1), -20, 20);
    p.stiffness_n_m = g.number("stiffness_n_m", p.stiffness_n_m, 1.0, 1e9);
    p.damping_n_s_m = g.number("damping_n_s_m", p.damping_n_s_m, 0.0, 1e8);
    p.rolling_friction = g.number("rolling_friction", p.rolling_friction, 0.0, 1.0);
    p.brake_friction = g.number("brake_friction", p.brake_friction, 0.0, 2.0);
    p.side_friction = g.number("side_friction", p.side_friction, 0.0, 2.0);
    g.finish();
    a.gear.push_back(p);
  }
  top.finish();
  if (a.gear.size() < 3)
    throw core::ConfigError(
        core::fmt("{}: {} [[gear]] points; an aircraft standing on the ground needs at "
                  "least three (nose and two rear, not in a line)",
                  file, a.gear.size()));
  dynamics::validate_gear(a.gear, file + ": [[gear]]");
  return a;
}

}  // namespace gyro::scenarios
