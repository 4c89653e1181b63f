#pragma once
/// scenarios/aircraft.hpp — an aircraft definition (TOML, a file of its own; issue 5, DESIGN.md §11):
/// mass and inertia, fuselage geometry from primitives in body axes, the rotor and propeller discs,
/// the pre-rotator, the engine and the landing gear. Everything is checked when the file is read, so
/// an aircraft that cannot fly stops before the first step with a message naming the file and key.
#include <memory>
#include <string>
#include <vector>

#include "actuator/blade_element.hpp"
#include "actuator/lifting_surface.hpp"
#include "actuator/propeller.hpp"
#include "actuator/rotor_speed.hpp"
#include "dynamics/landing_gear.hpp"
#include "dynamics/rigid_body.hpp"
#include "lbm/stl.hpp"
#include "scenarios/params.hpp"

namespace gyro::scenarios {

using core::Vec3;

/// One solid primitive of the fuselage, body axes, metres from the c.g.
struct FuselagePart {
  enum class Shape { Ellipsoid, Box, Cylinder, Mesh } shape = Shape::Ellipsoid;
  Vec3 centre_m = Vec3::Zero();  // mesh: where the file's origin goes
  Vec3 size_m = Vec3::Ones();    // ellipsoid: semi-axes; box: edge lengths; cylinder: (radius, length, –)
  Vec3 axis = Vec3::UnitX();     // cylinder axis (unit)
  std::shared_ptr<const lbm::MeshInside> mesh;  // from an STL file, scaled to metres, body axes
  bool contains(const Vec3& body_m) const;
};

/// The material number the fuselage's voxels carry in the lattice's flags (lbm::flag_material).
inline constexpr int kFuselageMaterial = 1;

/// How the fuselage's aerodynamic load reaches the dynamics.
enum class FuselageLoads {
  DragArea,  // D = ½ ρ V² f along the airspeed; the voxels still block the flow
  Flow,      // momentum exchange on the voxels (worth it where the grid resolves the fuselage)
};

struct AircraftDisc {
  actuator::RotorGeometry geometry;
  actuator::DiscGrid grid;
  Vec3 hub_m = Vec3::Zero();  // hub centre from the c.g., body axes
};

struct Aircraft {
  std::string name, file;
  dynamics::MassProperties mass;
  AircraftDisc rotor;
  double rotor_precone_rad = 0.0;  // teetering rotor: the blades' fixed coning
  actuator::RotorSpeedModel rotor_speed;
  AircraftDisc propeller;
  double propeller_up_rad = 0.0, propeller_left_rad = 0.0;  // thrust-line installation angles
  actuator::EngineModel engine;
  std::vector<FuselagePart> fuselage;
  FuselageLoads fuselage_loads = FuselageLoads::DragArea;
  double drag_area_m2 = 0.0;
  std::vector<actuator::SurfacePanel> surfaces;  // tailplane, fin, V-tail panels
  std::vector<dynamics::GearPoint> gear;

  bool fuselage_contains(const Vec3& body_m) const;
};

/// Reads and checks an aircraft file (paths in it are relative to its folder). `table` is the parsed
/// file; the defaults it used are recorded in it.
Aircraft read_aircraft(toml::table& table, const std::string& file);

}  // namespace gyro::scenarios
