#pragma once
/// lbm/links.hpp — wall links: the populations that come back from a solid, by interpolated
/// bounce-back in the linear "central linear interpolation" form (CLI) of Ginzburg & d'Humières,
/// Phys. Rev. E 68, 066614 (2003), one of the Bouzidi-type schemes (Bouzidi, Firdaouss & Lallemand,
/// Phys. Fluids 13, 3452 (2001)).
///
/// A link from fluid cell n along c_d ends in a solid; the wall crosses it at n + q c_d, q in (0, 1].
/// What arrives at n along −c_d in the next step (d̄ the opposite of d, f* post-collision):
///   f_d̄(n) = f*_d(n) + κ [f*_d(n − c_d) − f*_d̄(n)] − (1 + κ) 6 w_d c_d·u_w,   κ = (1 − 2q)/(1 + 2q)
/// q = ½ is the half-way bounce-back exactly; a linear profile is reproduced exactly at any q (the
/// wall term is what makes uniform flow at the wall's velocity an exact solution). One formula for
/// all q, no branch: the two-branch Bouzidi form went unstable behind a box at Re 10^6 with q near 1
/// where this one did not. When n − c_d is solid too (a one-cell gap) the link falls back to half-way.
///
/// Why a pre-pass: f*_d̄(n) has streamed to n − c_d, whose slot that cell overwrites during the next
/// step; reading it inside the fused step would race. So LinkPrepass runs after every step (and after
/// any change of state, geometry or wall motion), while all post-collision values are in place, and
/// writes the returning population of every wall link into the slot the next step reads it from: the
/// solid cell's slot of the pair (returning_slot). No cell but n reads or writes that slot in the next
/// step (solid cells never store) and no pre-pass reads it, so the pass is race-free and idempotent,
/// and a near-solid cell then reads its populations like any other: the vectorized bulk kernel takes
/// it, and the momentum exchange finds f_d̄ in the same slot. The cost is one pass over a table of the
/// wall links, built when the geometry is committed (no flag reads, no neighbour search per step).
#include <cstdint>

#include "core/select.hpp"
#include "lbm/flags.hpp"
#include "lbm/grid.hpp"
#include "lbm/lattice.hpp"
#include "lbm/streaming.hpp"

namespace gyro::lbm {

/// Rigid motion of each solid material, lattice units: u_wall(x) = u + ω × (x − centre).
struct WallMotion {
  float u[kMaxMaterials][3] = {};
  float omega[kMaxMaterials][3] = {};
  float centre[kMaxMaterials][3] = {};
  bool moving[kMaxMaterials] = {};

  /// u_wall at the point x.
  void velocity(int m, float x, float y, float z, float (&out)[3]) const {
    const float rx = x - centre[m][0], ry = y - centre[m][1], rz = z - centre[m][2];
    out[0] = u[m][0] + omega[m][1] * rz - omega[m][2] * ry;
    out[1] = u[m][1] + omega[m][2] * rx - omega[m][0] * rz;
    out[2] = u[m][2] + omega[m][0] * ry - omega[m][1] * rx;
  }
  /// c · u_wall at the point x; exactly 0 for a material at rest. Branch-free (core::select_bits),
  /// so that GroundRowPrepass's loop vectorizes.
  GYRO_INLINE float c_dot_u(int m, float cx, float cy, float cz, float x, float y, float z) const {
    float uw[3];
    velocity(m, x, y, z, uw);
    return core::select_bits(core::mask_of(moving[m]), cx * uw[0] + cy * uw[1] + cz * uw[2], 0.0f);
  }
};

/// The ground plane z = z_g of one material: every link into it has q = k − z_g (c_z = −1 on all of
/// them, the plane is lattice-aligned), so moving the ground changes one number, not a table.
struct GroundPlane {
  int material = -1;  // −1: no ground
  float z = 0.0f;
};

/// The wall links of the near-solid cells, as kernels see them.
struct WallLinks {
  const Index* cells = nullptr;  // near-solid cells, ascending
  const float* q = nullptr;      // Q per cell: wall fraction of the link along c_d (solid d only)
  Index count = 0;
  GroundPlane ground;

  /// q of link d of near-cell m at height k whose solid end has material `mat`.
  float fraction(Index m, int d, int mat, int k, int Q) const {
    if (mat == ground.material) return float(k) - ground.z;
    return q[m * Q + d];
  }
};

/// Address of the post-collision f_d of cell n after a step of parity Odd, `along` = n + c_d (see
/// streaming.hpp).
template <bool Odd>
inline Index post_slot_of(Index N, Index n, Index along, int d) {
  return (d & 1) ? Index(nb_slot<Odd>(d)) * N + along : Index(own_slot<Odd>(d - 1)) * N + n;
}
/// The same with the neighbour found from the cell's coordinates.
template <class L, bool Odd>
inline Index post_slot(const Grid& g, int i, int j, int k, Index n, int d) {
  return post_slot_of<Odd>(g.slot, n, g.neighbour(i, j, k, L::cx(d), L::cy(d), L::cz(d)), d);
}
/// Address the step after one of parity LastOdd reads f_d̄ of cell n from, for a link d into a wall:
/// the other slot of the pair at the solid end (odd d), or at n itself (even d: its solid is n − c_d̄).
/// It is post_slot of the other parity: every step reads and writes the same slots.
template <class L, bool LastOdd>
inline Index returning_slot(const Grid& g, int i, int j, int k, Index n, int d) {
  return post_slot<L, !LastOdd>(g, i, j, k, n, d);
}

/// Momentum-exchange weight of link d of near-solid cell n (at i, j, k) after a step of parity
/// LastOdd and its LinkPrepass: f*_d + f_d̄ in shifted populations (Ladd 1994), or false if the link
/// does not end in a solid of `material`.
template <class L, bool LastOdd>
inline bool wall_link_exchange(const float* f, const Flag* flags, const Grid& g, Index n, int i, int j, int k,
                               int d, int material, double& sum) {
  const Flag fb = flags[g.neighbour(i, j, k, L::cx(d), L::cy(d), L::cz(d))];
  if (flag_type(fb) != kSolid || flag_material(fb) != material) return false;
  sum = double(f[post_slot<L, LastOdd>(g, i, j, k, n, d)]) +
        double(f[returning_slot<L, LastOdd>(g, i, j, k, n, d)]);
  return true;
}

/// One wall link, resolved when the geometry is committed, so that the pre-pass reads no flags and
/// finds no neighbours: a link from fluid cell n along c_d into a solid.
struct WallLink {
  Index n;       // the fluid cell
  Index ahead;   // n + c_d, the solid end (with wrap)
  Index behind;  // n − c_d (with wrap)
  std::int32_t i, j, k;
  std::int16_t d, material;
  float q;           // wall fraction along c_d (a body's; the ground's follows from k and z_g)
  std::int32_t gap;  // 1 where n − c_d is solid too: the link falls back to half-way
};

/// The link's wall fraction q, kept in [1e-3, 1]: a wall that just touches the cell (q → 0) gets
/// κ → 1 without dividing by a vanishing 1 + 2q. Branch-free, for GroundRowPrepass's loop.
GYRO_INLINE float clamped_fraction(float q) {
  using core::mask_of, core::select_bits;
  return select_bits(mask_of(q < 1e-3f), 1e-3f, select_bits(mask_of(q > 1.0f), 1.0f, q));
}

/// The wall term 6 w_d c_d·u_w of the link from cell (i, j, k) along c_d into material `mat`, the
/// wall's velocity taken where it crosses the link, at fraction q.
template <class L>
GYRO_INLINE float wall_term(const WallMotion& walls, int mat, int d, float q, int i, int j, int k) {
  const float cx = float(L::cx(d)), cy = float(L::cy(d)), cz = float(L::cz(d));
  const float cu = walls.c_dot_u(mat, cx, cy, cz, float(i) + q * cx, float(j) + q * cy, float(k) + q * cz);
  return 6.0f * L::w(d) * cu;
}

/// The formula at the top: what returns to n along −c_d, from f*_d(n) = fd, f*_d̄(n) = fdb and
/// f*_d(n − c_d) = fb_d, q clamped, `wall` its wall_term.
GYRO_INLINE float interpolated_return(float fd, float fdb, float fb_d, float q, float wall) {
  const float kappa = (1.0f - 2.0f * q) / (1.0f + 2.0f * q);
  return fd + kappa * (fb_d - fdb) - (1.0f + kappa) * wall;
}

/// The returning population of the link from cell n (at i, j, k) along c_d into a solid of material
/// `mat`, its ends at `ahead` = n + c_d and `behind` = n − c_d, the wall at fraction q of the link,
/// written into its returning_slot from the state after a step of parity LastOdd (the formula at the
/// top; with `gap`, half-way). LinkPrepass writes it; GroundRowPrepass the same with the row's offsets.
template <class L, bool LastOdd>
GYRO_INLINE void write_returning(float* f, Index N, const WallMotion& walls, Index n, Index ahead,
                                 Index behind, int i, int j, int k, int d, int mat, float q, bool gap) {
  const int db = (d & 1) ? d + 1 : d - 1;
  q = clamped_fraction(q);
  const float wall = wall_term<L>(walls, mat, d, q, i, j, k);
  const float fd = f[post_slot_of<LastOdd>(N, n, ahead, d)];
  float out = fd - wall;  // one-cell gap: half-way
  if (!gap) {
    const float fdb = f[post_slot_of<LastOdd>(N, n, behind, db)];
    const float fb_d = f[post_slot_of<LastOdd>(N, behind, n, d)];  // f*_d(n − c_d)
    out = interpolated_return(fd, fdb, fb_d, q, wall);
  }
  f[post_slot_of<!LastOdd>(N, n, ahead, d)] = out;  // returning_slot
}

/// Writes the returning population of every wall link into its returning_slot, from the state after
/// a step of parity LastOdd, one link per index. The table is sorted by direction, then cell, so
/// that neighbouring indices touch neighbouring addresses of one slot array.
template <class L, bool LastOdd>
struct LinkPrepass {
  float* f;
  const WallLink* table;
  Index N;  // slot stride, Grid::slot
  GroundPlane ground;
  WallMotion walls;

  void operator()(Index m) const {
    const WallLink l = table[m];
    const float q = l.material == ground.material ? float(l.k) - ground.z : l.q;
    write_returning<L, LastOdd>(f, N, walls, l.n, l.ahead, l.behind, l.i, l.j, l.k, l.d, l.material, q,
                                l.gap);
  }
};

/// A row of the ground's wall links along one direction: every cell i in [1, nx − 1) of row (j, k)
/// has a link along c_d into the ground and fluid behind it (no gap), and its link's ends lie at the
/// same offsets from it, so that every address of the row is its cell's plus a constant. The bulk of
/// the ground's links (all of them where no body touches the ground) live in such rows instead of
/// the table.
struct GroundLinkRow {
  Index n0;  // the row's cell at i = 0: cell i is n0 + i
  // the addresses of cell n's link, less n, after a step of parity LastOdd (at[LastOdd]): f*_d(n),
  // f*_d̄(n), f*_d(n − c_d) and the returning slot (post_slot_of, resolved when the row is made)
  Index at[2][4];
  std::int32_t j, k, d;

  /// The row of cells first + i whose link along c_dir has its ends at n + ahead and n + behind.
  static GroundLinkRow make(Index N, Index first, Index ahead, Index behind, int row_j, int row_k, int dir) {
    GroundLinkRow r{first, {}, row_j, row_k, dir};
    offsets<false>(N, ahead, behind, dir, r.at[0]);
    offsets<true>(N, ahead, behind, dir, r.at[1]);
    return r;
  }
  /// at[LastOdd] of make's row.
  template <bool LastOdd>
  static void offsets(Index N, Index ahead, Index behind, int dir, Index (&out)[4]) {
    const int back = (dir & 1) ? dir + 1 : dir - 1;
    out[0] = post_slot_of<LastOdd>(N, 0, ahead, dir);
    out[1] = post_slot_of<LastOdd>(N, 0, behind, back);
    out[2] = post_slot_of<LastOdd>(N, behind, 0, dir);
    out[3] = post_slot_of<!LastOdd>(N, 0, ahead, dir);
  }
};

/// LinkPrepass for the ground's link rows, (i, r) the cell i of row r: the same formula, with q and
/// the addresses' offsets the row's, so that the loop over i reads no records and touches
/// consecutive addresses. The table's pre-pass, over 40-byte records, cost 3–9 % of the aircraft
/// frame's step at 128³; this one about two thirds of that (docs/BENCHMARKS.md). The loop vectorizes
/// (GCC 12, -fopt-info-vec) since the row's offsets are resolved in advance and the fraction's clamp
/// and the wall's motion are bitwise selects: until 2026-12-20 the branches on the row's direction
/// (post_slot_of) and on the wall's motion kept it scalar.
template <class L, bool LastOdd>
struct GroundRowPrepass {
  float* f;
  const GroundLinkRow* rows;
  GroundPlane ground;
  WallMotion walls;

  GYRO_INLINE void operator()(int i, int r, int) const {
    const GroundLinkRow& row = rows[r];
    const Index n = row.n0 + i;
    const Index* at = row.at[LastOdd];
    const float q = clamped_fraction(float(row.k) - ground.z);
    const float wall = wall_term<L>(walls, ground.material, row.d, q, i, row.j, row.k);
    f[n + at[3]] = interpolated_return(f[n + at[0]], f[n + at[1]], f[n + at[2]], q, wall);
  }
};

}  // namespace gyro::lbm
