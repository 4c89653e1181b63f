#pragma once
/// scenarios/tailplane_figures.hpp — the tailplane study's figures (issue 8; the second seed's
/// Figures 5–8): the modes in the complex plane per configuration across speed, the pitching-moment
/// derivatives against speed, and the induced-velocity and dynamic-pressure profiles at the tail.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dynamics/longitudinal.hpp"

namespace gyro::scenarios {

struct TailplaneProfile {
  std::vector<double> height_rp, induced_axial_m_s, q_ratio;
};

struct TailplaneCase {
  std::string configuration;
  double airspeed_mph = 0;
  std::vector<dynamics::Mode> modes;
  dynamics::LongitudinalDerivatives derivatives;
  TailplaneProfile profile;
};

/// Writes modes.png, derivatives.png and profiles.png into `dir`; returns their names.
nlohmann::json write_tailplane_figures(const std::vector<TailplaneCase>& cases,
                                       const std::filesystem::path& dir);

}  // namespace gyro::scenarios
