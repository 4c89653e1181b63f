#pragma once
/// scenarios/flight_plots.hpp — the pictures of a run's numbers: history.png (height, distance,
/// speeds, rotor speed, thrusts and the main controls against time) after every flight, sweep.png
/// (ground run, lift-off speed, time and rotor speed against the swept control) after every sweep.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gyro::scenarios {

/// Reads history.csv and draws history.png beside it. Throws core::ConfigError if the file is unreadable.
void plot_history(const std::filesystem::path& history_csv, const std::filesystem::path& png,
                  const std::string& title);

/// One curve per combination of the other axes' values, against the first axis.
void plot_sweep(const std::vector<std::string>& keys, const std::vector<std::vector<double>>& combos,
                const std::vector<nlohmann::json>& results, const std::filesystem::path& png,
                const std::string& title);

}  // namespace gyro::scenarios
