#pragma once
/// lbm/readout.hpp — kernels that read the state without changing it: macroscopic values at cells,
/// momentum exchange on a body, the watchdog's density check and the mass sum.
#include <cmath>

#include "lbm/kernels.hpp"

namespace gyro::lbm {

/// flags[cells[m]] = values[m]: a sparse flag update (forced bits each step).
struct FlagUpdate {
  Flag* flags;
  const Index* cells;
  const Flag* values;
  void operator()(Index m) const { flags[cells[m]] = values[m]; }
};

/// ρ, u at cells[m] (or at cell m when cells is null) into out[4m..4m+3].
template <class L, bool Odd>
struct MacroKernel {
  const float* f;
  const Flag* flags;
  const Index* cells;
  float* out;
  Grid g;
  WallMotion walls;
  float force[3];

  void operator()(Index m) const {
    const Index n = cells ? cells[m] : m;
    float* o = out + 4 * m;
    if (flag_type(flags[n]) == kSolid) {
      o[0] = 1.0f, o[1] = 0.0f, o[2] = 0.0f, o[3] = 0.0f;
      return;
    }
    int i, j, k;
    g.coords(n, i, j, k);
    float fs[L::Q];
    read_cell<L, Odd>(f, flags, g, walls, i, j, k, fs);
    macroscopic<L>(fs, force, o[0], o[1], o[2], o[3]);
  }
};

/// δρ = Σ fs of a non-solid cell (pre-collision state, bounce-back applied), in double.
template <class L, bool Odd>
inline double cell_drho(const float* f, const Flag* flags, const Grid& g, const WallMotion& walls, Index n) {
  int i, j, k;
  g.coords(n, i, j, k);
  float fs[L::Q];
  read_cell<L, Odd>(f, flags, g, walls, i, j, k, fs);
  double drho = 0.0;
  for (int q = 0; q < L::Q; ++q) drho += double(fs[q]);
  return drho;
}

/// |ρ − 1| at cell n, +inf for NaN or inf anywhere in its populations; 0 for solid cells.
template <class L, bool Odd>
struct HealthKernel {
  const float* f;
  const Flag* flags;
  Grid g;
  WallMotion walls;

  double operator()(Index n) const {
    if (flag_type(flags[n]) == kSolid) return 0.0;
    const double drho = cell_drho<L, Odd>(f, flags, g, walls, n);
    if (!(drho == drho) || std::fabs(drho) > 1e30) return 1e300;
    return std::fabs(drho);
  }
};

/// ρ of cell n (0 for solid cells): Σ f = Σ fs + Σ w = δρ + 1.
template <class L, bool Odd>
struct MassKernel {
  const float* f;
  const Flag* flags;
  Grid g;
  WallMotion walls;

  double operator()(Index n) const {
    if (flag_type(flags[n]) == kSolid) return 0.0;
    return 1.0 + cell_drho<L, Odd>(f, flags, g, walls, n);
  }
};

/// Momentum exchange over the links from the near-solid cells into solids of one material, using the
/// post-collision populations of the last step (parity LastOdd) and the bounce-back rule:
/// F_link = c_d (f*_d + f_d̄) = c_d (2 f*_d − 6 w_d c_d·u_w)  [Ladd 1994].
template <class L, bool LastOdd>
struct MomentumExchange {
  const float* f;
  const Flag* flags;
  const Index* cells;
  Grid g;
  WallMotion walls;
  int material;
  double ref[3];

  void operator()(Index m, double (&o)[6]) const {
    const Index N = g.n_cells;
    const Index n = cells[m];
    int i, j, k;
    g.coords(n, i, j, k);
    for (int q = 1; q < L::Q; q += 2) {
      const int cx = L::cx(q), cy = L::cy(q), cz = L::cz(q);
      for (int side = 0; side < 2; ++side) {
        const int s = side == 0 ? 1 : -1;  // link direction d = s c_q
        const Index nb = g.neighbour(i, j, k, s * cx, s * cy, s * cz);
        const Flag fb = flags[nb];
        if (flag_type(fb) != kSolid || flag_material(fb) != material) continue;
        // post-collision f_d stored at (n + c_q, nb_slot) for d = q, at (n, own_slot) for d = q + 1
        const float fstar = side == 0 ? f[nb_slot<LastOdd>(q) * N + nb] : f[own_slot<LastOdd>(q) * N + n];
        const float x = i + 0.5f * s * cx, y = j + 0.5f * s * cy, z = k + 0.5f * s * cz;
        const float cu = walls.c_dot_u(material, float(s * cx), float(s * cy), float(s * cz), x, y, z);
        const double mag = 2.0 * (double(fstar) + L::w(q)) - 6.0 * L::w(q) * cu;
        const double fx = mag * s * cx, fy = mag * s * cy, fz = mag * s * cz;
        const double rx = x - ref[0], ry = y - ref[1], rz = z - ref[2];
        o[0] += fx, o[1] += fy, o[2] += fz;
        o[3] += ry * fz - rz * fy, o[4] += rz * fx - rx * fz, o[5] += rx * fy - ry * fx;
      }
    }
  }
};

}  // namespace gyro::lbm
