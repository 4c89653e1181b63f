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

/// The cell whose populations every readout takes for cell n: n itself, but for an open face cell
/// the cell one in along every open axis it lies on (FacePrepass's inner cell), or −1 where that one
/// is solid (the cell then reads as the far field, ρ∞ and u∞). An open cell holds no state of its
/// own: it reads nothing and sends its face's equilibrium, and only the populations that the
/// interior reads are written (RowEndStep::put_open), so its own slots are partly stale. It reads as
/// the zero-gradient extension of the flow one cell in, whatever its face's kind; the state it sent
/// last (ρ from the flow or ρ∞, u∞ or u from the flow) is OpenFaces::state's, set during the step.
inline Index readout_cell(const OpenFaces& open, const Grid& g, const Flag* flags, Index n) {
  if (flag_type(flags[n]) != kOpen) return n;
  int i, j, k;
  g.coords(n, i, j, k);
  const Index c = g.linear(inward(open, i, g.nx, 0), inward(open, j, g.ny, 1), inward(open, k, g.nz, 2));
  return flag_type(flags[c]) == kSolid ? -1 : c;
}

/// ρ, u at cells[m] (or at cell m when cells is null) into out[4m..4m+3]: ρ = 1, u = 0 at a solid
/// cell, an open cell's from its readout_cell.
template <class L, bool Odd>
struct MacroKernel {
  const float* f;
  const Flag* flags;
  const Index* cells;
  float* out;
  Grid g;
  OpenFaces open;
  float force[3];

  void operator()(Index m) const {
    const Index n = readout_cell(open, g, flags, cells ? cells[m] : m);
    float* o = out + 4 * m;
    if (n < 0) {
      o[0] = open.rho_inf, o[1] = open.u_inf[0], o[2] = open.u_inf[1], o[3] = open.u_inf[2];
      return;
    }
    if (flag_type(flags[n]) == kSolid) {
      o[0] = 1.0f, o[1] = 0.0f, o[2] = 0.0f, o[3] = 0.0f;
      return;
    }
    int i, j, k;
    g.coords(n, i, j, k);
    float fs[L::Q];
    read_cell<L, Odd>(f, g, i, j, k, fs);
    macroscopic<L>(fs, force, o[0], o[1], o[2], o[3]);
  }
};

/// δρ = Σ fs of a non-solid cell (pre-collision state, bounce-back applied), in double.
template <class L, bool Odd>
inline double cell_drho(const float* f, const Grid& g, Index n) {
  int i, j, k;
  g.coords(n, i, j, k);
  float fs[L::Q];
  read_cell<L, Odd>(f, g, i, j, k, fs);
  double drho = 0.0;
  for (int q = 0; q < L::Q; ++q) drho += double(fs[q]);
  return drho;
}

/// |ρ − 1| at cell n, +inf for NaN or inf anywhere in its populations; 0 for solid cells; an open
/// cell's from its readout_cell (0 where that is solid).
template <class L, bool Odd>
struct HealthKernel {
  const float* f;
  const Flag* flags;
  Grid g;
  OpenFaces open;

  double operator()(Index m) const {
    const Index n = readout_cell(open, g, flags, m);
    if (n < 0 || flag_type(flags[n]) == kSolid) return 0.0;
    const double drho = cell_drho<L, Odd>(f, g, n);
    if (!(drho == drho) || std::fabs(drho) > 1e30) return 1e300;
    return std::fabs(drho);
  }
};

/// ρ of cell n (0 for solid cells): Σ f = Σ fs + Σ w = δρ + 1; an open cell's from its readout_cell
/// (ρ∞ where that is solid), as MacroKernel's, so that the mass budgets of the ground's and the
/// bodies' moves, which weigh the cells they refill and cover with MacroKernel, close.
template <class L, bool Odd>
struct MassKernel {
  const float* f;
  const Flag* flags;
  Grid g;
  OpenFaces open;

  double operator()(Index m) const {
    const Index n = readout_cell(open, g, flags, m);
    if (n < 0) return double(open.rho_inf);
    if (flag_type(flags[n]) == kSolid) return 0.0;
    return 1.0 + cell_drho<L, Odd>(f, g, n);
  }
};

/// Momentum exchange over the wall links into solids of one material, from the post-collision
/// populations of the last step (parity LastOdd) and what came back from the wall:
/// F_link = c_d (f*_d + f_d̄) [Ladd 1994], applied at the wall point n + q c_d.
template <class L, bool LastOdd>
struct MomentumExchange {
  const float* f;
  const Flag* flags;
  WallLinks links;
  Grid g;
  int material;
  double ref[3];

  void operator()(Index m, double (&o)[6]) const {
    const Index n = links.cells[m];
    int i, j, k;
    g.coords(n, i, j, k);
    for (int d = 1; d < L::Q; ++d) {
      double sum;
      if (!wall_link_exchange<L, LastOdd>(f, flags, g, n, i, j, k, d, material, sum)) continue;
      const int cx = L::cx(d), cy = L::cy(d), cz = L::cz(d);
      const double q = links.fraction(m, d, material, k, L::Q);
      const double mag = sum + 2.0 * L::w(d);  // the weights' part of f* and f_d̄
      const double fx = mag * cx, fy = mag * cy, fz = mag * cz;
      const double rx = i + q * cx - ref[0], ry = j + q * cy - ref[1], rz = k + q * cz - ref[2];
      o[0] += fx, o[1] += fy, o[2] += fz;
      o[3] += ry * fz - rz * fy, o[4] += rz * fx - rx * fz, o[5] += rx * fy - ry * fx;
    }
  }
};

/// Per near-solid cell: the momentum-exchange force of its links into `material`, relative to fluid
/// at rest at ρ = 1 (the weights' part 2 w_d c_d of every link is left out, so a footprint reads as
/// gauge pressure), into out[3m..3m+2].
template <class L, bool LastOdd>
struct CellWallForce {
  const float* f;
  const Flag* flags;
  WallLinks links;
  Grid g;
  int material;
  float* out;

  void operator()(Index m) const {
    const Index n = links.cells[m];
    int i, j, k;
    g.coords(n, i, j, k);
    float o[3] = {0, 0, 0};
    for (int d = 1; d < L::Q; ++d) {
      double sum;
      if (!wall_link_exchange<L, LastOdd>(f, flags, g, n, i, j, k, d, material, sum)) continue;
      const float mag = float(sum);
      o[0] += mag * float(L::cx(d)), o[1] += mag * float(L::cy(d)), o[2] += mag * float(L::cz(d));
    }
    out[3 * m] = o[0], out[3 * m + 1] = o[1], out[3 * m + 2] = o[2];
  }
};

}  // namespace gyro::lbm
