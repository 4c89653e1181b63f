#pragma once
/// actuator/lifting_surface.hpp — tailplane, fin and V-tail panels as lifting lines fed by the flow
/// sampled where they are (DESIGN.md §5), so the rotor wake, the propeller slipstream and the
/// fuselage's blockage reach the tail. Each straight panel is cut into span elements; each element
/// samples the lattice velocity at its quarter-chord point, looks up its section polar at the local
/// angle of attack, Reynolds and Mach numbers, and gives lift ⊥ and drag ∥ to the local air velocity
/// (strip theory, no induced downwash of its own: the lattice carries the rest of the flow field).
/// The reaction goes into the lattice through the spreader, as the discs' does.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "actuator/airfoil.hpp"
#include "actuator/blade_element.hpp"
#include "actuator/source_spreading.hpp"
#include "core/units.hpp"

namespace gyro::actuator {

/// A straight panel in body axes (metres from the c.g.). Its chord line points forward (body x
/// projected normal to the span) turned nose-up by `incidence_rad` about the span; the lift direction
/// is chord × span, flipped if needed to point to the body's +z side (for a vertical fin, to +y).
struct SurfacePanel {
  std::string name;
  Vec3 root_m = Vec3::Zero(), tip_m = Vec3(0, 1, 0);  // quarter-chord line
  double chord_m = 0.5;
  double incidence_rad = 0.0;
  int elements = 4;
  std::shared_ptr<const Polar> airfoil;
  /// Throws core::ConfigError naming `where`.
  void validate(const std::string& where) const;
};

struct SurfaceElementState {
  Vec3 point_body_m = Vec3::Zero();
  double alpha_rad = 0.0, speed_m_s = 0.0;
  Vec3 force_world_n = Vec3::Zero();  // the air's force on the element
};

struct SurfaceLoads {
  Vec3 force_world_n = Vec3::Zero();
  Vec3 moment_world_n_m = Vec3::Zero();  // about the c.g.
  std::vector<SurfaceElementState> elements;
};

class LiftingSurfaces {
 public:
  LiftingSurfaces(std::vector<SurfacePanel> panels, core::LatticeUnits units, AirProperties air);
  const std::vector<SurfacePanel>& panels() const { return panels_; }
  std::size_t element_count() const { return count_; }
  /// Element loads for the air velocity `air_m_s` (world axes, relative to each element) given per
  /// element, body attitude `body_to_world`. Pure: no lattice (tests call it directly).
  SurfaceLoads loads(const std::vector<Vec3>& air_m_s, const core::Quat& body_to_world) const;
  /// One coupling step: sample the lattice (`lattice_velocity`, lattice units at lattice points) at the
  /// elements of an aircraft whose c.g. is at `cg_lattice` (lattice coordinates), add the reactions
  /// to `spreader`, and return the loads. The air's velocity relative to an element is the sampled
  /// one less ω × r of the aircraft's rotation `body_rate_world` (world axes; zero in 3-DOF).
  const SurfaceLoads& update(
      const std::function<std::vector<std::array<double, 3>>(const std::vector<std::array<double, 3>>&)>&
          lattice_velocity,
      const Vec3& cg_lattice, const core::Quat& body_to_world, SourceSpreader& spreader,
      const std::vector<lbm::Flag>& flags, const Vec3& body_rate_world = Vec3::Zero());
  const SurfaceLoads& state() const { return state_; }

 private:
  struct Element {
    Vec3 point, span, chord, normal;  // body axes
    double hand;                      // ±1: lift along hand · span × (air direction)
    double area_m2, chord_m;
    const Polar* polar;
  };
  std::vector<SurfacePanel> panels_;
  std::vector<Element> elements_;
  std::size_t count_ = 0;
  core::LatticeUnits units_;
  AirProperties air_;
  SurfaceLoads state_;
};

}  // namespace gyro::actuator
