#include "render/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.hpp"

namespace gyro::render {
namespace {
using Anchor = std::array<std::uint8_t, 3>;

// Viridis at t = 0, 1/8, …, 1 (BIDS/colormap option_d.py, the matplotlib table sampled every 32nd of
// its 256 entries). Linear interpolation between these nine stays within ~3/255 of the full table.
constexpr std::array<Anchor, 9> kViridis{{{68, 1, 84},
                                          {71, 44, 122},
                                          {59, 81, 139},
                                          {44, 113, 142},
                                          {33, 144, 141},
                                          {39, 173, 129},
                                          {92, 200, 99},
                                          {170, 220, 50},
                                          {253, 231, 37}}};

// Cool-warm at t = 0, 1/4, 1/2, 3/4, 1 (Moreland 2009: end points (59, 76, 192) and (180, 4, 38), the
// grey centre (221, 221, 221), the quarter points of his table).
constexpr std::array<Anchor, 5> kCoolWarm{
    {{59, 76, 192}, {141, 176, 254}, {221, 221, 221}, {244, 154, 123}, {180, 4, 38}}};

template <std::size_t N>
Rgba interpolate(const std::array<Anchor, N>& a, double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  const double s = t * double(N - 1);
  const std::size_t i = std::min(std::size_t(s), N - 2);
  const double w = s - double(i);
  auto mix = [&](int c) { return std::uint8_t(std::lround((1 - w) * a[i][c] + w * a[i + 1][c])); };
  return {mix(0), mix(1), mix(2), 255};
}
}  // namespace

Rgba map_color(ColorMapKind map, double t) {
  return map == ColorMapKind::Viridis ? interpolate(kViridis, t) : interpolate(kCoolWarm, t);
}

ColorMapKind parse_colormap(const std::string& name) {
  if (name == "viridis") return ColorMapKind::Viridis;
  if (name == "coolwarm") return ColorMapKind::CoolWarm;
  throw core::ConfigError("unknown colour map '" + name + "' (viridis or coolwarm)");
}

}  // namespace gyro::render
