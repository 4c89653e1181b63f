#pragma once
/// render/colormap.hpp — colour maps for scalar fields: a perceptually uniform sequential map for
/// magnitudes and a diverging one for signed fields (components, pressure coefficient).
#include <string>

#include "render/image.hpp"

namespace gyro::render {

enum class ColorMapKind {
  Viridis,   // sequential; van der Walt & Smith, matplotlib 2015 (BIDS/colormap, option D)
  CoolWarm,  // diverging, grey at the centre; Moreland, "Diverging Color Maps for Scientific
             // Visualization", ISVC 2009
};

/// Colour of t in [0, 1] (clamped): piecewise-linear in sRGB between the published anchor colours.
Rgba map_color(ColorMapKind map, double t);

/// "viridis" or "coolwarm"; throws core::ConfigError otherwise.
ColorMapKind parse_colormap(const std::string& name);

}  // namespace gyro::render
