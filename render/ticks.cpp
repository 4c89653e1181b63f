#include "render/ticks.hpp"

#include <algorithm>
#include <cmath>

#include "core/format.hpp"

namespace gyro::render {

Ticks nice_ticks(double lo, double hi, int target) {
  Ticks t;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) {
    t.values = {lo};
    return t;
  }
  target = std::max(target, 2);
  const double raw = (hi - lo) / double(target - 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  t.step = (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * mag;
  // fewer than two multiples inside (a range that starts just past one): the next smaller nice step
  for (;;) {
    t.values.clear();
    const double eps = 1e-9 * t.step;
    for (double k = std::ceil((lo - eps) / t.step); k * t.step <= hi + eps; k += 1.0) {
      const double v = k * t.step;
      t.values.push_back(std::abs(v) < eps ? 0.0 : v);
    }
    if (t.values.size() >= 2) break;
    const double m = std::pow(10.0, std::floor(std::log10(t.step) + 1e-9)), lead = std::round(t.step / m);
    t.step = (lead > 5 ? 5.0 : lead > 2 ? 2.0 : lead > 1 ? 1.0 : 0.5) * m;
  }
  return t;
}

std::string tick_label(double value, double step) {
  const int decimals = std::clamp(int(std::ceil(-std::log10(step) - 1e-9)), 0, 8);
  if (std::abs(value) < 1e-9 * step) value = 0.0;
  return core::fmt("{:.{}f}", value, decimals);
}

}  // namespace gyro::render
