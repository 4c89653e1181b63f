#pragma once
/// scenarios/simulation.hpp — the coupled flight (DESIGN.md §1): the aircraft flies inside a lattice
/// that translates with its c.g. Each step: controls and events → frame (far field −V_cg + wind, the
/// fictitious force −ρ a_cg) and ground plane → rotor and propeller discs sample the flow, compute their
/// blade-element loads and spread the reaction → LBM step → fuselage loads → rigid body + rotor speed
/// (RK4, the gear evaluated at every stage) and propeller speed → history, events, stop rules.
/// Coupling is explicit: the discs see the flow of the previous step (the step is ~1 ms against rotor
/// and body time scales of 0.1 s and more).
#include <nlohmann/json.hpp>

#include "scenarios/flight_scenario.hpp"
#include "scenarios/run_output.hpp"

namespace gyro::scenarios {

/// Runs the flight, writing history.csv (as it goes), events.csv and summary.json into `out`, and
/// checkpoints every [outputs] checkpoint_every_s. Returns the summary. A diverging flow still leaves
/// its history and a summary that says so, then rethrows the core::SimulationError. `resume`: go on
/// from the newest checkpoint in `out` (the history is cut back to its length first); with the same
/// build and thread count the run ends bit-identical to one never stopped.
nlohmann::json run_flight(const FlightScenario& f, const RunOutput& out, bool resume = false);

}  // namespace gyro::scenarios
