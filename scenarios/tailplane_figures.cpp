#include "scenarios/tailplane_figures.hpp"

#include <algorithm>
#include <limits>

#include "core/format.hpp"
#include "render/plot.hpp"

namespace gyro::scenarios {

nlohmann::json write_tailplane_figures(const std::vector<TailplaneCase>& cases,
                                       const std::filesystem::path& dir) {
  nlohmann::json files = nlohmann::json::array();
  if (cases.empty()) return files;
  std::vector<std::string> configs;
  for (const auto& c : cases)
    if (std::find(configs.begin(), configs.end(), c.configuration) == configs.end())
      configs.push_back(c.configuration);

  {  // Figure 7: every mode's eigenvalue (upper half plane), one colour per configuration, each mode
     // a line across airspeed (gaps, NaN, between the modes)
    const char* order[] = {"phugoid", "short period", "rotor speed", "rotor speed / pitch oscillation",
                           "aperiodic pitch/heave"};
    const double gap = std::numeric_limits<double>::quiet_NaN();
    render::Panel p{"imaginary part (rad/s)", {}, std::nullopt, std::nullopt};
    for (std::size_t k = 0; k < configs.size(); ++k) {
      render::Series s{configs[k], {}, {}, render::palette(k), true};
      for (const char* name : order) {
        for (const auto& c : cases)
          if (c.configuration == configs[k])
            for (const auto& m : c.modes)
              if (m.name == name) {
                s.x.push_back(m.eigenvalue.real());
                s.y.push_back(m.eigenvalue.imag());
              }
        s.x.push_back(gap);
        s.y.push_back(gap);
      }
      p.series.push_back(s);
    }
    render::PlotStyle st;
    st.title = "longitudinal modes, each a line across airspeed (tailplane study)";
    st.x_label = "real part (1/s)";
    st.columns = 1;
    render::write_png(dir / "modes.png", render::render_plot({p}, st));
    files.push_back("modes.png");
  }
  {  // Figure 8: pitching-moment derivatives against airspeed
    const char* labels[4] = {"M_u (1/(m s))", "M_w (1/(m s))", "M_q (1/s)", "M_Omega (1/s)"};
    std::vector<render::Panel> panels;
    for (int d = 0; d < 4; ++d) {
      render::Panel p{labels[d], {}, std::nullopt, std::nullopt};
      for (std::size_t k = 0; k < configs.size(); ++k) {
        render::Series s{configs[k], {}, {}, render::palette(k), true};
        for (const auto& c : cases)
          if (c.configuration == configs[k]) {
            const auto& dv = c.derivatives;
            s.x.push_back(c.airspeed_mph);
            s.y.push_back(d == 0 ? dv.m_u : d == 1 ? dv.m_w : d == 2 ? dv.m_q : dv.m_omega);
          }
        p.series.push_back(s);
      }
      panels.push_back(p);
    }
    render::PlotStyle st;
    st.title = "pitching-moment derivatives (per unit pitch inertia)";
    st.x_label = "airspeed (mph)";
    render::write_png(dir / "derivatives.png", render::render_plot(panels, st));
    files.push_back("derivatives.png");
  }
  {  // Figures 5-6: profiles at the tail for the first configuration, one line per airspeed
    render::Panel vi{"induced axial velocity (m/s)", {}, std::nullopt, std::nullopt};
    render::Panel qr{"q / q_inf", {}, std::nullopt, std::nullopt};
    std::size_t k = 0;
    for (const auto& c : cases)
      if (c.configuration == configs.front()) {
        const std::string name = core::fmt("{:.0f} mph", c.airspeed_mph);
        vi.series.push_back(
            {name, c.profile.height_rp, c.profile.induced_axial_m_s, render::palette(k), false});
        qr.series.push_back({name, c.profile.height_rp, c.profile.q_ratio, render::palette(k), false});
        ++k;
      }
    render::PlotStyle st;
    st.title = "flow at the tailplane quarter chord, " + configs.front() + " configuration";
    st.x_label = "height above the standard tailplane (propeller radii)";
    render::write_png(dir / "profiles.png", render::render_plot({vi, qr}, st));
    files.push_back("profiles.png");
  }
  return files;
}

}  // namespace gyro::scenarios
