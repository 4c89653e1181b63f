#pragma once
/// scenarios/ground_cases.hpp — validation of the aircraft-fixed frame (issue 3, docs/VALIDATION.md):
/// the ground as an immersed plane at any height, the far field that follows the aircraft, the
/// accelerating frame and a ground falling away under a body.
#include <nlohmann/json.hpp>

#include "scenarios/case_support.hpp"
#include "scenarios/params.hpp"

namespace gyro::scenarios {

/// Couette flow between the ground at fractional heights and a moving lid; Poiseuille flow on three
/// grids for the order of convergence of the interpolated bounce-back.
template <class L>
nlohmann::json ground_couette(ParamReader& p, const Common& c);
/// No-wind takeoff frame: ground sliding at −V under the far field −V; no boundary layer may form.
template <class L>
nlohmann::json ground_frame(ParamReader& p, const Common& c);
/// Far field ramped with the frame's body force: the interior follows u∞(t).
template <class L>
nlohmann::json accelerating_frame(ParamReader& p, const Common& c);
/// The ground falls by several cells under a sphere in cross flow: mass budget and drag smoothness.
template <class L>
nlohmann::json rising_ground(ParamReader& p, const Common& c);

/// A jet blowing down onto the ground: the ground's pressure integral against the jet's momentum flux.
template <class L>
nlohmann::json ground_stagnation(ParamReader& p, const Common& c);

}  // namespace gyro::scenarios
