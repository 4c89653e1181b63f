#pragma once
/// scenarios/flight_plots.hpp — the pictures of a run's numbers: history.png (height, distance,
/// speeds, rotor speed, thrusts and the main controls against time) after every flight, sweep.png
/// (the takeoff's or the engine failure's figures against the swept control) after every sweep case.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gyro::scenarios {

/// Reads history.csv and draws history.png beside it. Throws core::ConfigError if the file is unreadable.
void plot_history(const std::filesystem::path& history_csv, const std::filesystem::path& png,
                  const std::string& title);

/// A figure of a case's summary.json that a sweep tabulates: `path` is dotted for nested blocks
/// ("engine_failure.steady_glide.glide_ratio"); `plotted` ones are drawn in sweep.png.
struct SweepFigure {
  const char* path;
  const char* label;
  bool plotted;
};

/// The figures of a sweep: the takeoff's (ground run, lift-off speed, time and rotor speed, maximum
/// height, climb rotor speed); when any case had an engine failure, also the failure's (touchdown
/// vertical and ground speed, distance flown, steady glide ratio, maximum height after it), which are
/// then the ones plotted.
std::vector<SweepFigure> sweep_figures(const std::vector<nlohmann::json>& results);

/// The figure at `dotted` in `summary`, or nullptr where the case has none (or null).
const nlohmann::json* sweep_figure(const nlohmann::json& summary, const std::string& dotted);

/// One curve per combination of the other axes' values, against the first axis; one panel per
/// plotted figure of sweep_figures(results).
void plot_sweep(const std::vector<std::string>& keys, const std::vector<std::vector<double>>& combos,
                const std::vector<nlohmann::json>& results, const std::filesystem::path& png,
                const std::string& title);

}  // namespace gyro::scenarios
