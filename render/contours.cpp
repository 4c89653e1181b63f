#include "render/contours.hpp"

#include <cmath>

namespace gyro::render {

std::vector<Segment> contour_segments(const ScalarField2D& f, double level) {
  std::vector<Segment> out;
  for (int j = 0; j + 1 < f.ny; ++j)
    for (int i = 0; i + 1 < f.nx; ++i) {
      // corners counter-clockwise from (i, j): 0 (i,j) 1 (i+1,j) 2 (i+1,j+1) 3 (i,j+1)
      const double v[4] = {f(i, j), f(i + 1, j), f(i + 1, j + 1), f(i, j + 1)};
      if (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2]) || std::isnan(v[3])) continue;
      const Point2 p[4] = {{f.x0 + i * f.dx, f.y0 + j * f.dx},
                           {f.x0 + (i + 1) * f.dx, f.y0 + j * f.dx},
                           {f.x0 + (i + 1) * f.dx, f.y0 + (j + 1) * f.dx},
                           {f.x0 + i * f.dx, f.y0 + (j + 1) * f.dx}};
      int mask = 0;
      for (int c = 0; c < 4; ++c) mask |= (v[c] >= level ? 1 : 0) << c;
      if (mask == 0 || mask == 15) continue;
      // crossing on edge e (from corner e to corner e+1)
      auto cross = [&](int e) {
        const int a = e, b = (e + 1) % 4;
        const double w = (level - v[a]) / (v[b] - v[a]);
        return Point2{p[a].x + w * (p[b].x - p[a].x), p[a].y + w * (p[b].y - p[a].y)};
      };
      // edges whose ends differ in sign, in order 0..3
      int edges[4], n = 0;
      for (int e = 0; e < 4; ++e)
        if (((mask >> e) & 1) != ((mask >> ((e + 1) % 4)) & 1)) edges[n++] = e;
      if (n == 2) {
        out.emplace_back(cross(edges[0]), cross(edges[1]));
      } else {  // saddle (mask 5 or 10): four crossings
        const double centre = 0.25 * (v[0] + v[1] + v[2] + v[3]);
        const bool corner0_side = (centre >= level) == bool(mask & 1);
        // when the centre sides with corner 0, corner 0's region joins across: cut off corners 1 and 3
        if (corner0_side) {
          out.emplace_back(cross(0), cross(1));
          out.emplace_back(cross(2), cross(3));
        } else {
          out.emplace_back(cross(3), cross(0));
          out.emplace_back(cross(1), cross(2));
        }
      }
    }
  return out;
}

}  // namespace gyro::render
