#pragma once
/// scenarios/tailplane_study.hpp — the second seed's study (issue 8): for each tailplane position
/// (as built, raised half-way to the propeller hub, level with the hub, removed) and each airspeed,
/// trim the aircraft in steady level flight with the flow converged in the loop, read the flow along a
/// vertical line through the tailplane's quarter chord, linearise the longitudinal motion about the
/// trim by central differences, and report the A matrix, the derivatives, the modes and the tail's
/// blockage factor and volume ratio. `gyrosim study tailplane FILE`.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenarios/aircraft.hpp"
#include "scenarios/steady_flight.hpp"

namespace gyro::scenarios {

struct TailplaneStudySpec {
  std::string file, description;
  Aircraft aircraft;
  toml::table aircraft_table;
  SteadyFlightOptions flow;
  std::vector<double> airspeeds_m_s;
  std::vector<std::string> configurations;  // "standard", "half", "hub", "none"
  std::string tail_prefix = "tailplane";    // panels whose name begins with it move with the tailplane
  double propeller_rpm = 2500;
  double rotor_collective_rad = 0.0873;  // 5°: the blades' rigged pitch (held)
  // trim
  double tolerance = 0.005;  // of weight and weight × rotor radius (issue 8); the rotor torque's scale below
  double torque_scale_n_m = 200;
  int max_iterations = 12;
  double theta0_rad = 0.03, shaft_pitch0_rad = 0.12, propeller_pitch0_rad = 0.25, rotor_rpm0 = 320;
  // linearisation steps
  double du_m_s = 1.0, dw_m_s = 1.0, dq_rad_s = 0.05, domega_rad_s = 1.0;
  // the line through the tailplane quarter chord, in propeller radii above its standard position
  double profile_from_rp = -1.0, profile_to_rp = 2.5;
  int profile_points = 36;
};

TailplaneStudySpec read_tailplane_study(toml::table& table, const std::string& file);

/// The aircraft with its tailplane panels moved for a configuration: "standard" as built, "half"
/// raised half-way to the propeller hub's height, "hub" level with it, "none" removed. Throws
/// ConfigError when the aircraft has no panel named with `prefix`.
Aircraft with_tailplane(const Aircraft& a, const std::string& configuration, const std::string& prefix);

/// Runs the study into `out_dir` (trim.csv, derivatives.csv, modes.csv, a_matrix.csv, profiles.csv,
/// summary.json, figures). Returns the summary.
nlohmann::json run_tailplane_study(const TailplaneStudySpec& spec, const std::string& out_dir,
                                   bool overwrite);

}  // namespace gyro::scenarios
