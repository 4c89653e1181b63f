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

std::vector<SweepFigure> sweep_figures(const std::vector<nlohmann::json>& results) {
  bool failure = false;
  for (const auto& r : results) failure = failure || (r.is_object() && r.contains("engine_failure"));
  std::vector<SweepFigure> f = {{"ground_run_m", "ground run (m)", !failure},
                                {"liftoff_speed_m_s", "lift-off speed (m/s)", !failure},
                                {"liftoff_time_s", "lift-off time (s)", !failure},
                                {"liftoff_rotor_rpm", "rotor speed at lift-off (rpm)", !failure},
                                {"max_height_m", "maximum height (m)", false},
                                {"climb_rotor_rpm", "rotor speed in the climb (rpm)", false}};
  if (failure) {
    const SweepFigure more[] = {
        {"engine_failure.touchdown_vertical_speed_m_s", "touchdown vertical speed (m/s)", true},
        {"engine_failure.touchdown_ground_speed_m_s", "touchdown ground speed (m/s)", true},
        {"engine_failure.distance_after_failure_m", "distance after the failure (m)", true},
        {"engine_failure.steady_glide.glide_ratio", "steady glide ratio", true},
        {"engine_failure.max_height_after_m", "maximum height after the failure (m)", false}};
    f.insert(f.end(), std::begin(more), std::end(more));
  }
  return f;
}

const nlohmann::json* sweep_figure(const nlohmann::json& summary, const std::string& dotted) {
  const nlohmann::json* j = &summary;
  std::size_t from = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', from);
    const std::string key = dotted.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (!j->is_object() || !j->contains(key) || (*j)[key].is_null()) return nullptr;
    j = &(*j)[key];
    if (dot == std::string::npos) return j;
    from = dot + 1;
  }
}

void plot_sweep(const std::vector<std::string>& keys, const std::vector<std::vector<double>>& combos,
                const std::vector<nlohmann::json>& results, const std::filesystem::path& png,
                const std::string& title) {
  if (keys.empty() || combos.empty()) return;
  // group the cases by the values of the axes after the first
  std::map<std::vector<double>, std::vector<std::size_t>> groups;
  for (std::size_t c = 0; c < combos.size() && c < results.size(); ++c)
    groups[std::vector<double>(combos[c].begin() + 1, combos[c].end())].push_back(c);
  std::vector<render::Panel> panels;
  for (const SweepFigure& fig : sweep_figures(results)) {
    if (!fig.plotted) continue;
    render::Panel p;
    p.y_label = fig.label;
    for (const auto& [rest, cases] : groups) {
      render::Series s;
      for (std::size_t k = 1; k < keys.size(); ++k)
        s.name += core::fmt("{}{} = {}", s.name.empty() ? "" : ", ", keys[k], rest[k - 1]);
      s.markers = true;
      for (std::size_t c : cases) {
        const nlohmann::json* v = sweep_figure(results[c], fig.path);
        s.x.push_back(combos[c][0]);
        s.y.push_back(v && v->is_number() ? v->get<double>() : NAN);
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
