#pragma once
/// render/ticks.hpp — axis and colour-bar ticks at "nice" values (1, 2, 5 × 10^k steps; Heckbert,
/// "Nice numbers for graph labels", Graphics Gems, 1990) and their labels.
#include <string>
#include <vector>

namespace gyro::render {

struct Ticks {
  std::vector<double> values;  // inside [lo, hi], ascending
  double step = 1.0;
};

/// About `target` ticks (at least 2 when hi > lo) at multiples of a 1, 2 or 5 × 10^k step within [lo, hi].
Ticks nice_ticks(double lo, double hi, int target = 6);

/// Label of a tick value with as many decimals as the step needs ("0.25", "1200", "-2"); a value within
/// step·1e-9 of zero prints "0".
std::string tick_label(double value, double step);

}  // namespace gyro::render
