#include "scenarios/flight_plots.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "core/format.hpp"
#include "render/plot.hpp"

namespace gyro::scenarios {
namespace {

/// Columns of a numeric CSV file with a header line, by name.
std::map<std::string, std::vector<double>> read_csv_columns(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw core::ConfigError("cannot read " + file.string());
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    for (std::string name; std::getline(ss, name, ',');) names.push_back(name);
  }
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (std::size_t k = 0; k < names.size() && std::getline(ss, cell, ','); ++k)
      cols[names[k]].push_back(cell.empty() ? NAN : std::strtod(cell.c_str(), nullptr));
  }
  return cols;
}

render::Series series(const std::string& name, const std::vector<double>& x, const std::vector<double>& y,
                      double scale = 1.0) {
  render::Series s;
  s.name = name;
  s.x = x;
  for (double v : y) s.y.push_back(v * scale);
  return s;
}
}  // namespace

void plot_history(const std::filesystem::path& csv, const std::filesystem::path& png,
                  const std::string& title) {
  auto c = read_csv_columns(csv);
  const auto& t = c["t_s"];
  if (t.size() < 2) return;  // nothing to draw yet
  std::vector<render::Panel> panels;
  panels.push_back(
      {"height of the gear (m)", {series("height", t, c["height_m"])}, std::nullopt, std::nullopt});
  panels.push_back({"distance (m)", {series("x", t, c["x_m"])}, std::nullopt, std::nullopt});
  panels.push_back(
      {"speed (km/h)",
       {series("ground speed", t, c["vx_m_s"], 3.6), series("airspeed", t, c["airspeed_m_s"], 3.6)},
       std::nullopt,
       std::nullopt});
  panels.push_back({"rotor speed (rpm)", {series("rotor", t, c["rotor_rpm"])}, std::nullopt, std::nullopt});
  panels.push_back({"thrust (N)",
                    {series("rotor", t, c["rotor_thrust_n"]), series("propeller", t, c["prop_thrust_n"])},
                    std::nullopt,
                    std::nullopt});
  panels.push_back({"angle (deg)",
                    {series("rotor pitch φ_R", t, c["phi_r_deg"]), series("flap a1", t, c["teeter_a1_deg"])},
                    std::nullopt,
                    std::nullopt});
  render::PlotStyle st;
  st.width = 1500, st.height = 900, st.columns = 3;
  st.title = title;
  st.x_label = "time (s)";
  render::write_png(png, render::render_plot(panels, st));
}

void plot_sweep(const std::vector<std::string>& keys, const std::vector<std::vector<double>>& combos,
                const std::vector<nlohmann::json>& results, const std::filesystem::path& png,
                const std::string& title) {
  if (keys.empty() || combos.empty()) return;
  // group the cases by the values of the axes after the first
  std::map<std::vector<double>, std::vector<std::size_t>> groups;
  for (std::size_t c = 0; c < combos.size() && c < results.size(); ++c)
    groups[std::vector<double>(combos[c].begin() + 1, combos[c].end())].push_back(c);
  const std::pair<const char*, const char*> quantities[] = {
      {"ground_run_m", "ground run (m)"},
      {"liftoff_speed_m_s", "lift-off speed (m/s)"},
      {"liftoff_time_s", "lift-off time (s)"},
      {"liftoff_rotor_rpm", "rotor speed at lift-off (rpm)"}};
  std::vector<render::Panel> panels;
  for (const auto& [key, label] : quantities) {
    render::Panel p;
    p.y_label = label;
    for (const auto& [rest, cases] : groups) {
      render::Series s;
      for (std::size_t k = 1; k < keys.size(); ++k)
        s.name += core::fmt("{}{} = {}", s.name.empty() ? "" : ", ", keys[k], rest[k - 1]);
      s.markers = true;
      for (std::size_t c : cases) {
        const auto& r = results[c];
        const bool ok = r.is_object() && r.contains(key) && r[key].is_number();
        s.x.push_back(combos[c][0]);
        s.y.push_back(ok ? r[key].get<double>() : NAN);
      }
      p.series.push_back(std::move(s));
    }
    panels.push_back(std::move(p));
  }
  render::PlotStyle st;
  st.width = 1280, st.height = 900, st.columns = 2;
  st.title = title;
  st.x_label = keys[0];
  render::write_png(png, render::render_plot(panels, st));
}

}  // namespace gyro::scenarios
