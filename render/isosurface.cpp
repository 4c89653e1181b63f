#include "render/isosurface.hpp"

#include <cmath>

namespace gyro::render {
namespace {
using V3 = std::array<double, 3>;

// cube corners (di, dj, dk) and the six tetrahedra around the diagonal 0–6
constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                               {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
constexpr int kTet[6][4] = {{0, 5, 1, 6}, {0, 1, 2, 6}, {0, 2, 3, 6},
                            {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}};

/// Central-difference gradient at a grid point (one-sided at the edges), in value per unit length.
V3 gradient(const ScalarField3D& f, int i, int j, int k) {
  auto diff = [&](int a0, int b0, int c0, int a1, int b1, int c1, int span) {
    const double d = double(f(a1, b1, c1)) - double(f(a0, b0, c0));
    return std::isnan(d) ? 0.0 : d / (span * f.dx);
  };
  const int i0 = i > 0 ? i - 1 : i, i1 = i + 1 < f.nx ? i + 1 : i;
  const int j0 = j > 0 ? j - 1 : j, j1 = j + 1 < f.ny ? j + 1 : j;
  const int k0 = k > 0 ? k - 1 : k, k1 = k + 1 < f.nz ? k + 1 : k;
  return {i1 > i0 ? diff(i0, j, k, i1, j, k, i1 - i0) : 0.0,
          j1 > j0 ? diff(i, j0, k, i, j1, k, j1 - j0) : 0.0,
          k1 > k0 ? diff(i, j, k0, i, j, k1, k1 - k0) : 0.0};
}

struct Corner {
  V3 p, g;
  double v;
};

V3 lerp(const V3& a, const V3& b, double w) {
  return {a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1]), a[2] + w * (b[2] - a[2])};
}

void emit(Mesh& m, const Corner& a0, const Corner& a1, const Corner& b0, const Corner& b1, const Corner& c0,
          const Corner& c1, double level) {
  // one vertex on each of the three edges (x0 → x1), ordered so the face looks towards lower values
  const Corner* e[3][2] = {{&a0, &a1}, {&b0, &b1}, {&c0, &c1}};
  V3 p[3], n[3];
  for (int s = 0; s < 3; ++s) {
    const Corner& u = *e[s][0];
    const Corner& w = *e[s][1];
    const double t = (level - u.v) / (w.v - u.v);
    p[s] = lerp(u.p, w.p, t);
    const V3 g = lerp(u.g, w.g, t);
    const double len = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    n[s] = len > 0 ? V3{-g[0] / len, -g[1] / len, -g[2] / len} : V3{0, 0, 1};
  }
  const V3 u{p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
  const V3 w{p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
  const V3 face{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  const V3 mean{n[0][0] + n[1][0] + n[2][0], n[0][1] + n[1][1] + n[2][1], n[0][2] + n[1][2] + n[2][2]};
  const bool flip = face[0] * mean[0] + face[1] * mean[1] + face[2] * mean[2] < 0;
  const int order[3] = {0, flip ? 2 : 1, flip ? 1 : 2};
  for (int s : order) {
    m.positions.push_back({float(p[s][0]), float(p[s][1]), float(p[s][2])});
    m.normals.push_back({float(n[s][0]), float(n[s][1]), float(n[s][2])});
  }
}
}  // namespace

Mesh isosurface(const ScalarField3D& f, double level) {
  Mesh m;
  for (int k = 0; k + 1 < f.nz; ++k)
    for (int j = 0; j + 1 < f.ny; ++j)
      for (int i = 0; i + 1 < f.nx; ++i) {
        // quick reject: the cube's corners all on one side (or a NaN among them)
        int above = 0;
        bool nan = false;
        for (const auto& c : kCorner) {
          const float v = f(i + c[0], j + c[1], k + c[2]);
          nan |= std::isnan(v);
          above += v >= level;
        }
        if (nan || above == 0 || above == 8) continue;
        Corner cs[8];
        for (int c = 0; c < 8; ++c) {
          const int a = i + kCorner[c][0], b = j + kCorner[c][1], d = k + kCorner[c][2];
          cs[c] = {
              {f.x0 + a * f.dx, f.y0 + b * f.dx, f.z0 + d * f.dx}, gradient(f, a, b, d), double(f(a, b, d))};
        }
        for (const auto& t : kTet) {
          const Corner* q[4] = {&cs[t[0]], &cs[t[1]], &cs[t[2]], &cs[t[3]]};
          const Corner *in[4], *out[4];
          int n_in = 0, n_out = 0;
          for (const Corner* c : q) (c->v >= level ? in[n_in++] : out[n_out++]) = c;
          if (n_in == 0 || n_in == 4) continue;
          if (n_in == 1) {
            emit(m, *in[0], *out[0], *in[0], *out[1], *in[0], *out[2], level);
          } else if (n_in == 3) {
            emit(m, *out[0], *in[0], *out[0], *in[1], *out[0], *in[2], level);
          } else {  // two in, two out: the quad (i0o0, i0o1, i1o1, i1o0) as two triangles
            emit(m, *in[0], *out[0], *in[0], *out[1], *in[1], *out[1], level);
            emit(m, *in[0], *out[0], *in[1], *out[1], *in[1], *out[0], level);
          }
        }
      }
  return m;
}

}  // namespace gyro::render
