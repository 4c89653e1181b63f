#pragma once
/// render/contours.hpp — iso-lines of a 2-D field by marching squares (Lorensen & Cline's marching cubes
/// in two dimensions): per grid square, the crossings of the level on its edges by linear interpolation,
/// joined into segments; the two ambiguous saddle cases are resolved by the square's mean value.
#include <utility>
#include <vector>

#include "render/field2d.hpp"

namespace gyro::render {

using Segment = std::pair<Point2, Point2>;

/// Segments of the level set f = level. Squares with a NaN corner give none.
std::vector<Segment> contour_segments(const ScalarField2D& f, double level);

}  // namespace gyro::render
