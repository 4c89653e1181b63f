#include "actuator/monitoring.hpp"

#include <cstdio>
#include <memory>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace gyro::actuator {

void write_blade_loads_csv(const std::string& path, const std::string& name, double time_s,
                           const BladeElementDisc& disc, const DiscLoads& l, const FlapState& flap,
                           double omega) {
  constexpr double kDegPerRad = 1.0 / core::kDeg;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw core::ConfigError(path + ": cannot write the blade-load file");
  std::fprintf(f.get(),
               "# %s t_s=%.6f rotor_rpm=%.3f thrust_n=%.3f aero_torque_n_m=%.3f a1_deg=%.4f b1_deg=%.4f\n",
               name.c_str(), time_s, omega / core::kRpm, l.thrust_n, l.aero_torque_n_m,
               flap.a1_rad * kDegPerRad, flap.b1_rad * kDegPerRad);
  std::fprintf(f.get(), "r_m,psi_deg,alpha_deg,mach,normal_force_n_m,inplane_force_n_m,flap_deg\n");
  const auto& g = disc.grid();
  for (int j = 0; j < g.azimuthal; ++j) {
    const double psi = disc.azimuth_rad(j);
    for (int i = 0; i < g.radial; ++i) {
      const std::size_t k = std::size_t(disc.index(i, j));
      std::fprintf(f.get(), "%.5f,%.3f,%.4f,%.5f,%.6g,%.6g,%.4f\n", disc.radius_m(i), psi * kDegPerRad,
                   l.alpha_rad[k] * kDegPerRad, l.mach[k], l.normal_force_n_m[k], l.inplane_force_n_m[k],
                   flap.beta(psi) * kDegPerRad);
    }
  }
  if (std::ferror(f.get())) throw core::ConfigError(path + ": write error");
}

}  // namespace gyro::actuator
