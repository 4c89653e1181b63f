#pragma once
/// lbm/kernels.hpp — the per-cell kernels of one LBM step, as trivially copyable functors that the
/// core backend launches (AMReX/Oceananigans habit). No virtual calls, exceptions or containers.
///
///   BulkStep     cells whose flag word holds nothing but the sponge and near-solid bits, every row but
///                its two x ends: y/z wrap is resolved once per row, x neighbours are n ± 1, so the host
///                backend vectorizes it with contiguous loads;
///   RowEndStep   the two x ends of each row, right after the row's bulk loop (the bulk's update with
///                the x wrap, or an open cell's equilibrium), and the open y and z faces' rows (on the
///                host right after their inner row, with the state found there);
///   SpecialStep  the sparse list of every other non-solid cell (open far-field faces off the x ends,
///                sparse forces; the sponge and wall links too where a cell is also one of these);
///   FacePrepass  macroscopic state next to each open face, read before the step (zero-gradient and
///                density extrapolation): a device's way; the host finds it in the row pass and keeps
///                only the x faces' edge cells off the open y and z faces here;
///   read_cell    pre-collision populations of a fluid cell (sampling, diagnostics), walls included
///                (an open cell's are partly stale: readouts take the cell one in, readout_cell);
///   RefillKernel equilibrium written into cells the ground has just uncovered.
#include <cstdint>

#include "core/backend.hpp"
#include "core/select.hpp"
#include "lbm/collision.hpp"
#include "lbm/flags.hpp"
#include "lbm/grid.hpp"
#include "lbm/lattice.hpp"
#include "lbm/links.hpp"
#include "lbm/streaming.hpp"

namespace gyro::lbm {

/// Far-field faces, in the order x−, x+, y−, y+, z−, z+.
enum class FaceKind : int {
  Periodic = 0,     // wrap (the default)
  Equilibrium = 1,  // f = feq(ρ∞, u∞)
  Inflow = 2,       // velocity inlet: u = u∞ (+ profile), ρ from the inner neighbour
  Outflow = 3,      // pressure outlet: ρ = ρ∞, u zero-gradient from the inner neighbour
  FarField = 4,     // the aircraft frame's far field: Inflow where u∞ enters the domain, else Outflow,
                    // chosen again every step from the sign of u∞·n (kernels see only 1–3)
};

struct OpenFaces {
  int kind[6] = {0, 0, 0, 0, 0, 0};
  float rho_inf = 1.0f;
  float u_inf[3] = {0, 0, 0};
  float* state = nullptr;  // 4 floats (ρ, ux, uy, uz) per face cell, written by FacePrepass
  // optional 3 floats per face cell added to u∞ on Inflow and Equilibrium faces
  const float* profile = nullptr;
  Index offset[6] = {0, 0, 0, 0, 0, 0};  // start of each face's plane in state/profile (in cells)
  bool any = false;

  /// First open face the cell lies on (−1 if none) and the cell's index in that face's plane.
  int face_of(const Grid& g, int i, int j, int k, Index& plane) const {
    const int on[6] = {i == 0, i == g.nx - 1, j == 0, j == g.ny - 1, k == 0, k == g.nz - 1};
    for (int f = 0; f < 6; ++f) {
      if (kind[f] == 0 || !on[f]) continue;
      const int axis = f / 2;
      plane = axis == 0 ? j + Index(g.ny) * k : (axis == 1 ? i + Index(g.nx) * k : i + Index(g.nx) * j);
      return f;
    }
    return -1;
  }

  /// The open y or z face that row (j, k) (along x) lies on, first in face_of's order, or −1.
  int row_face(const Grid& g, int j, int k) const {
    if (j == 0 && kind[2] != 0) return 2;
    if (j == g.ny - 1 && kind[3] != 0) return 3;
    if (k == 0 && kind[4] != 0) return 4;
    if (k == g.nz - 1 && kind[5] != 0) return 5;
    return -1;
  }
};

using core::select_bits;

/// The macroscopic state an open face cell reads of the cell one in (OpenFaces::state holds 4 floats
/// a face cell in this order), by value: a pointer to a local one keeps GCC 12 from vectorizing the
/// loops that pass it (the local array becomes a per-lane array in memory).
struct FaceState {
  float rho, ux, uy, uz;
  static FaceState at(const float* s) { return {s[0], s[1], s[2], s[3]}; }
};

inline int min_of(int a, int b) { return a < b ? a : b; }

/// Absorbing layer in front of the Outflow faces: it damps what leaves so that it does not reflect.
/// With `sponge_inflow`, also in front of the Inflow faces, where it damps the checkerboard that the
/// face's equilibrium populations (no non-equilibrium part) excite at τ near ½. Every sponge cell
/// is relaxed after its collision towards feq(ρ∞, u∞), or towards feq(ρ∞, j/ρ∞) with its own momentum
/// j (keep_momentum), at a rate ramped quadratically from `strength` at the face to 0; the rate
/// follows from the cell's distance to the nearest face that absorbs in this step (one that does not
/// is pushed `skip` cells away). Both the bulk and the special-cell kernels take it from here, and
/// the collision blends the target in (collide's Blend: O(1) per cell, where relaxing the Q
/// populations afterwards cost the flights' frame 16–33 % of its step, 2026-12-21).
struct Sponge {
  int thickness = 1;
  float inv_thickness = 1.0f;  // 1 / thickness
  float strength = 0.0f;
  int skip[6] = {0, 0, 0, 0, 0, 0};
  BlendTarget target;  // ρ∞ and the moments of feq(ρ∞, u∞), set once per step
  // relax towards feq(ρ∞, j/ρ∞) with j the cell's own momentum instead (sponge_keeps_momentum)
  bool keep_momentum = false;
  // the rates as a table, (thickness + 1) × nx values: rates[c nx + i] is rate_at(nx, c, i), c a
  // row's distance class (row_class). Set once per step by the solver (a device pointer on a device)
  const float* rates = nullptr;

  /// The distance of row (j, k) to the nearest face that absorbs in this step among the y and z
  /// faces, capped at the thickness: 0 … thickness (the six minima are written out: a local array
  /// of the distances keeps GCC 12 from vectorizing the bulk loop).
  int row_class(const Grid& g, int j, int k) const {
    int d = thickness;
    d = min_of(d, j + skip[2]), d = min_of(d, g.ny - 1 - j + skip[3]);
    d = min_of(d, k + skip[4]), d = min_of(d, g.nz - 1 - k + skip[5]);
    return d;
  }
  /// Relaxation rate of cell i of a row of class c (nx cells), 0 beyond the layer: what the table
  /// holds.
  float rate_at(int nx, int c, int i) const {
    int d = min_of(c, i + skip[0]);
    d = min_of(d, nx - 1 - i + skip[1]);
    // a product by the reciprocal, not a quotient (the same bits wherever the thickness is a power
    // of two, 4 in the flights)
    const float r = float(thickness - d) * inv_thickness;
    return strength * r * r;
  }
  /// Relaxation rate at cell (i, j, k), from the table: one load, contiguous along a row. Computed
  /// in the bulk loop (about 11 instructions per vector of 4 cells), it made the sponge add 11 % to
  /// the bulk kernel's instructions; with the table 2 % (callgrind, 2026-12-21; docs/BENCHMARKS.md).
  float rate(const Grid& g, int i, int j, int k) const { return rates[Index(row_class(g, j, k)) * g.nx + i]; }
};

/// Sorted sparse force list: cell indices and force density (3 floats each), lattice units.
struct SparseForces {
  const Index* cells = nullptr;
  const float* force = nullptr;
  Index count = 0;

  /// False if the cell is not in the list.
  bool find(Index n, float& fx, float& fy, float& fz) const {
    const Index m = find_sorted(cells, count, n);
    if (m < 0) return false;
    fx = force[3 * m], fy = force[3 * m + 1], fz = force[3 * m + 2];
    return true;
  }
};

/// Pre-collision populations of cell (i, j, k) at a step of parity Odd, with wrap; the populations
/// that come back from walls are in place once LinkPrepass has run (links.hpp).
template <class L, bool Odd>
inline void read_cell(const float* f, const Grid& g, int i, int j, int k, float (&fs)[L::Q]) {
  const Index N = g.slot;
  const Index n = g.linear(i, j, k);
  fs[0] = f[n];
  GYRO_UNROLL
  for (int q = 1; q < L::Q; q += 2) {
    const Index np = g.neighbour(i, j, k, L::cx(q), L::cy(q), L::cz(q));
    fs[q] = f[own_slot<Odd>(q) * N + n];
    fs[q + 1] = f[nb_slot<Odd>(q) * N + np];
  }
}

template <class L, bool Odd>
inline void write_cell(float* f, const Grid& g, int i, int j, int k, const float (&fs)[L::Q]) {
  const Index N = g.slot;
  const Index n = g.linear(i, j, k);
  f[n] = fs[0];
  GYRO_UNROLL
  for (int q = 1; q < L::Q; q += 2) {
    const Index np = g.neighbour(i, j, k, L::cx(q), L::cy(q), L::cz(q));
    f[nb_slot<Odd>(q) * N + np] = fs[q];
    f[own_slot<Odd>(q) * N + n] = fs[q + 1];
  }
}

/// Equilibrium populations from (ρ, u) = state[4m..4m+3] written into cells[m] as if stored by the
/// last step (parity LastOdd): what the cell sends to its neighbours next step. Its incoming slots are
/// left as they are (for a cell the ground has just uncovered, they hold what the fluid sent into it).
template <class L, bool LastOdd>
struct RefillKernel {
  float* f;
  const Index* cells;
  const float* state;
  Grid g;

  void operator()(Index m) const {
    int i, j, k;
    g.coords(cells[m], i, j, k);
    const float* s = state + 4 * m;
    float fs[L::Q];
    equilibrium<L>(s[0] - 1.0f, s[1], s[2], s[3], fs);
    write_cell<L, LastOdd>(f, g, i, j, k, fs);
  }
};

/// ρ and u of shifted populations (u includes half the uniform force, as the collision uses).
template <class L>
inline void macroscopic(const float (&fs)[L::Q], const float* force, float& rho, float& ux, float& uy,
                        float& uz) {
  float drho, jx, jy, jz;
  moments<L>(fs, drho, jx, jy, jz);
  rho = 1.0f + drho;
  ux = (jx + 0.5f * force[0]) / rho, uy = (jy + 0.5f * force[1]) / rho, uz = (jz + 0.5f * force[2]) / rho;
}

/// Offsets of a cell's neighbours along ±x, ±y, ±z (periodic wrap resolved by the caller). A plain
/// struct and not a `[&]` lambda: with the by-reference lambda inside the target region, clang's
/// OpenMP offload to the x86_64 host device computed wrong populations (57 tests failed, e.g. a 2 %
/// mass change in a periodic box) while the host build was right.
template <class L>
struct Neighbours {
  Index xp, xm, yp, ym, zp, zm;
  GYRO_INLINE Index of(Index n, int q) const {
    return n + (L::cx(q) > 0 ? xp : (L::cx(q) < 0 ? xm : 0)) + (L::cy(q) > 0 ? yp : (L::cy(q) < 0 ? ym : 0)) +
           (L::cz(q) > 0 ? zp : (L::cz(q) < 0 ? zm : 0));
  }
};

/// The neighbours' offsets in row (j, k), its x neighbours at n + xp and n + xm: ±y and ±z with
/// their periodic wrap (0 for a dimension of size 1).
template <class L>
GYRO_INLINE Neighbours<L> row_neighbours(const Grid& g, int j, int k, Index xp, Index xm) {
  return {xp,
          xm,
          j == g.ny - 1 ? -Index(g.ny - 1) * g.oy : g.oy,
          j == 0 ? Index(g.ny - 1) * g.oy : -g.oy,
          k == g.nz - 1 ? -Index(g.nz - 1) * g.oz : g.oz,
          k == 0 ? Index(g.nz - 1) * g.oz : -g.oz};
}

/// Pre-collision populations of cell n at a step of parity Odd, `nb` its neighbours' offsets and N
/// the cell count (read_cell with the offsets resolved, for loops along a row).
template <class L, bool Odd>
GYRO_INLINE void load_cell(const float* f, Index N, Index n, Neighbours<L> nb, float (&fs)[L::Q]) {
  fs[0] = f[n];
  GYRO_UNROLL
  for (int q = 1; q < L::Q; q += 2) {
    fs[q] = f[own_slot<Odd>(q) * N + n];
    fs[q + 1] = f[nb_slot<Odd>(q) * N + nb.of(n, q)];
  }
}

/// Plain fluid, vectorized on the host. It runs over every row of the lattice but for the two end
/// cells of each x row: along y and z the neighbour rows are found with periodic wrap once per row
/// (offsets constant along the row), along x the neighbours are n ± 1 with no wrap, so every access
/// is affine in i and GCC emits contiguous vector loads. RowEndStep does the x-end cells.
/// Every cell of the box is loaded and collided; cells with any flag bit set (solid or special) store
/// back what they loaded (a bitwise select), and SpecialStep updates the special ones. Loading and
/// storing their slots is harmless: in esoteric pull no other cell touches them in this step.
/// Three variants, to keep the number of kernels (and the solver's compile time) down: the lean one
/// for a case with no uniform force and no sponge; Force, with the uniform force (Guo terms); and
/// Force with Sponged, the one the flights take on the cells near their far-field faces: cells whose
/// only flag is the sponge bit are relaxed here in their collision, as SpecialStep relaxes them
/// (same rate, same target: collide's Blend), branch-free, sigma = 0 outside the layer; Keep picks
/// the sponge's momentum-keeping target. Sponged runs on every cell of a case with a sponge.
/// From 2026-12-18 to 2026-12-20 it ran only on the stretches of each row that hold sponge cells and
/// the Force variant on the rest of the row: that was cheaper on a quiet Intel machine, but on the
/// AMD machines since, the split rows made the aircraft frame's step 3–19 % slower than whole rows
/// on this variant (docs/BENCHMARKS.md, "The sponged variant on whole rows"), and compiled a second
/// loop body into every sponged kernel.
template <class L, bool Les, bool Odd, bool Force, bool Sponged = false, bool Keep = false>
struct BulkStep {
  float* f;
  const Flag* flags;
  Grid g;
  CollisionParams p;
  Sponge sponge;

  GYRO_INLINE void operator()(int i, int j, int k) const { update(i, j, k, g.ox, -g.ox, kNoFlags); }
  /// A lane of the host's row blocks (core::detail::row_in_blocks): the cell where `on`, else its
  /// populations stored back as they were loaded (the skipped cell's path below).
  GYRO_INLINE void masked(int i, int j, int k, bool on) const { update(i, j, k, g.ox, -g.ox, kNoFlags, on); }

  /// Pre-collision populations of cell n, `nb` its neighbours' offsets.
  GYRO_INLINE void load(Index n, Neighbours<L> nb, float (&fs)[L::Q]) const {
    load_cell<L, Odd>(f, g.slot, n, nb, fs);
  }
  /// The same for cell (i, j, k) off the y and z faces' edges, whose neighbours need no wrap.
  GYRO_INLINE void load_inner(int i, int j, int k, float (&fs)[L::Q]) const {
    load(g.linear(i, j, k), Neighbours<L>{g.ox, -g.ox, g.oy, -g.oy, g.oz, -g.oz}, fs);
  }

  /// Whether the bulk pass collides and stores a cell with flags fl between its row's x ends (update's
  /// mask with nothing allowed beyond the sponge and near-solid bits).
  static bool stores(Flag fl) { return (fl & Flag(~(kSponge | kNearSolid))) == 0; }

  /// One cell, its x neighbours at n + xp and n + xm; stored if `on` and it has no flag bit beyond
  /// `allowed` and the sponge and near-solid bits.
  GYRO_INLINE void update(int i, int j, int k, Index xp, Index xm, Flag allowed, bool on = true) const {
    const Index N = g.slot;
    const Index n = g.linear(i, j, k);
    const Neighbours<L> nb = row_neighbours<L>(g, j, k, xp, xm);
    float fs[L::Q], in[L::Q];
    load(n, nb, fs);
    GYRO_UNROLL
    for (int q = 0; q < L::Q; ++q) in[q] = fs[q];
    const Flag fl = flags[n];
    if constexpr (Sponged) {
      // no mask by the sponge bit: every fluid cell with a rate above 0 has it (the table's faces are
      // those of commit_geometry's layer that absorb in this step, at the same thickness; the test
      // OpenFaces.SpongeRateIsZeroOffTheSpongeLayer checks it), and the cells without it that this
      // kernel loads but does not store may take any rate. The mask cost 4 of the sponge's 23
      // operations per vector (2026-12-22)
      const float sigma = sponge.rate(g, i, j, k);
      constexpr Blend blend = Keep ? Blend::Momentum : Blend::FarField;
      collide<L, Les, Force, blend>(fs, p, p.force[0], p.force[1], p.force[2], sigma, sponge.target);
    } else {
      collide<L, Les, Force>(fs, p, p.force[0], p.force[1], p.force[2]);
    }
    // near-solid cells too: their wall populations are in place (LinkPrepass). A skipped cell stores
    // back what it loaded: in esoteric pull its slots are its own, no other cell of the pass touches
    // them, and every kernel that writes them runs before or after this pass, so they stay as they
    // are. A bitwise select and plain stores: with `if (stored) {...}` GCC 12 neither if-converts
    // the stores into masked ones nor vectorizes the loop (it ran scalar until 2026-12-17)
    const unsigned keep = 0u - (unsigned(on) & unsigned((fl & Flag(~(kSponge | kNearSolid | allowed))) == 0));
    f[n] = select_bits(keep, fs[0], in[0]);
    GYRO_UNROLL
    for (int q = 1; q < L::Q; q += 2) {
      // the pair's two values go back where they were loaded from (a stored pair is swapped)
      f[nb_slot<Odd>(q) * N + nb.of(n, q)] = select_bits(keep, fs[q], in[q + 1]);
      f[own_slot<Odd>(q) * N + n] = select_bits(keep, fs[q + 1], in[q]);
    }
  }
};

/// One step inwards along `axis` from a = 0 or n − 1 where that face is open (n ≥ 3): the index of
/// the interior cell whose state an open face cell reads.
inline int inward(const OpenFaces& open, int a, int n, int axis) {
  if (n < 3) return a;
  if (a == 0 && open.kind[2 * axis] != 0) return 1;
  if (a == n - 1 && open.kind[2 * axis + 1] != 0) return n - 2;
  return a;
}

/// The equilibrium populations an open cell sends: (ρ, u) from its face's kind, the face state that
/// FacePrepass left and the face's profile.
inline void open_cell_state(const OpenFaces& open, const Grid& g, int i, int j, int k, const float* force,
                            float& rho, float& ux, float& uy, float& uz) {
  Index plane = 0;
  const int face = open.face_of(g, i, j, k, plane);
  rho = open.rho_inf, ux = open.u_inf[0], uy = open.u_inf[1], uz = open.u_inf[2];
  if (face < 0) return;
  const float* s = open.state + 4 * (open.offset[face] + plane);
  const float* pr = open.profile ? open.profile + 3 * (open.offset[face] + plane) : nullptr;
  if (open.kind[face] == int(FaceKind::Outflow)) {
    // zero gradient of u from the inner cell. The populations written here are post-collision
    // ones; the inner cell's carry u + F/(2ρ) after its collision (Guo), so the face matches
    // that — without the term an accelerating frame lags at the faces
    const float half = 0.5f / rho;
    ux = s[1] + force[0] * half, uy = s[2] + force[1] * half, uz = s[3] + force[2] * half;
  } else {
    // Inflow: ρ from the inner cell; Equilibrium: ρ∞. Both: u∞ + the face's profile
    if (open.kind[face] == int(FaceKind::Inflow)) rho = s[0];
    if (pr) ux += pr[0], uy += pr[1], uz += pr[2];
  }
}

/// RowEndStep::row_types, a byte per row (j + ny k): bit t (kRowTypeBits) where a cell between the
/// row's x ends has type t; kRowStoresAll where an open cell between them has to store all its
/// populations, row_end_stores_all(e) where its x end e (x− 0, x+ 1) does. Those are the open cells
/// that a wall link reads (put_open): near-solid ones (its own populations) and those behind a
/// near-solid open cell's link (its interpolation reads f*_d there). Set by commit_geometry.
inline constexpr unsigned kRowTypeBits = 0x0f;
inline constexpr unsigned kRowStoresAll = 1u << 4;
constexpr unsigned row_end_stores_all(int e) { return 1u << (5 + e); }

/// The two x ends of each row (its first and last cell, whose x neighbours wrap), run right after
/// the row's bulk loop while the row is in cache (core::for_each_cell_with_row_ends): plain fluid as
/// the bulk does it, with the x wrap resolved per row; open cells write their face's equilibrium.
/// Forced fluid end cells are left to the forced-list pass.
template <class L, bool Les, bool Odd, bool Force, bool Sponged = false, bool Keep = false>
struct RowEndStep {
  BulkStep<L, Les, Odd, Force, Sponged, Keep> bulk;  // the full variant: the row's end cells, its sponge
  OpenFaces open;
  const std::uint8_t* row_types;  // per row (j + ny k): kRowTypeBits, kRowStoresAll, row_end_stores_all
  int x_state = 0;  // bit f (x− 0, x+ 1): the face state of x face f is found here, not by FacePrepass
  // the host's way: the x faces' state found after the rows' bulk loops (x_state_after), not in
  // begin and before_last_block. The solver sets it on the host backend only
  bool x_after = false;
  // the host's way for the open y and z faces' rows: written after their inner row (after_row), their
  // state found there (open_row_after), not by FaceRowPrepass before the step. The solver sets it on
  // the host backend where every axis has 3 cells or more
  bool rows_after = false;
  // bit f: face f's open cells may store only their live populations (put_open's Face). The solver
  // sets it on the host but for face_state_before_step, where the populations face f sends outwards
  // wrap to cells that read nothing (the opposite face open, or under the top face the ground's solid
  // layers), and for an x face where nx ≥ 3 (else the readouts' inner cell would lie on the face)
  int lean_faces = 0;

  /// Before the row's bulk loop, while the cell one in from the x− end still holds its pre-step
  /// populations (no other cell touches them in esoteric pull): on a device (not x_after) the state
  /// the x− face's open cells read (x_face_state); the x+ face's comes in before_last_block.
  /// A row of an open y or z face instead has its cells (all open or solid between the x ends,
  /// commit_geometry makes them so) written here by open_row (on the host with rows_after, by the
  /// hook after its inner row); true then, and the row's bulk loop is skipped. So is a row solid
  /// between its x ends (the ground's layers): the bulk would store back every population it loads
  /// there. Returns whether the row's bulk loop is skipped.
  bool begin(int j, int k) const {
    const Index row = j + Index(bulk.g.ny) * k;
    const unsigned types = row_types[row] & kRowTypeBits;
    const int face = row_face(j, k);
    if (face >= 0) {
      if (rows_after) return true;  // written after its inner row (after_row)
      if (types == 1u << kOpen) {
        open_row<false>(face, j, k);
      } else if (types != 1u << kSolid) {
        open_row<true>(face, j, k);
      }
      return true;
    }
    if (!x_after) x_face_state(0, j, k);
    return types == 1u << kSolid;
  }

  /// The open y or z face the row (j, k) lies on, first in face_of's order, or −1.
  int row_face(int j, int k) const { return open.row_face(bulk.g, j, k); }

  /// The open cells of a y or z face row between its x ends, as SpecialStep writes them
  /// (open_cell_state, equilibrium, write_cell), with the face's kind and the row's offsets resolved
  /// once so that the loop vectorizes. With Mixed (a row with solid cells: a body or the ground's
  /// edge on the face) a solid cell stores back what its slots hold, so the stores stay unconditional: GCC 12
  /// does not vectorize conditional ones (see BulkStep::update).
  template <bool Mixed>
  void open_row(int face, int j, int k) const {
    if (open.profile) {
      open_row<Mixed, true>(face, j, k);
    } else {
      open_row<Mixed, false>(face, j, k);
    }
  }
  template <bool Mixed, bool Profile>
  void open_row(int face, int j, int k) const {
    const Grid& g = bulk.g;
    const Neighbours<L> nb = row_neighbours<L>(g, j, k, g.ox, -g.ox);
    // the face plane's index of cell (i, j, k) is i + row
    const Index row = open.offset[face] + (face < 4 ? Index(g.nx) * k : Index(g.nx) * j);
    const float* st = open.state + 4 * row;
    const float* pr = Profile ? open.profile + 3 * row : nullptr;
    const OpenTerms t = open_terms(face);
    const Index base = g.linear(0, j, k);
#pragma omp simd
    for (int i = 1; i < g.nx - 1; ++i) {
      const Index n = base + i;
      put_open<Profile>(n, nb, FaceState::at(st + 4 * i), pr, i, t,
                        0u - unsigned(!Mixed || flag_type(bulk.flags[n]) == kOpen));
    }
  }

  /// What an open cell of face `face` takes from its face state, resolved once per face: Inflow ρ
  /// from the state and u = u∞ (+ profile); Outflow ρ∞ and u from the state (+ F/2ρ∞); Equilibrium
  /// ρ∞, u∞ (+ profile). As factors 0 or 1, so that the loops that use them (put_open) vectorize.
  /// With ρ∞ and u∞ in it: the loops read them from this local copy, not from the functor, whose
  /// float members GCC must assume the loop's float stores may change (it then reloads them in every
  /// iteration and does not vectorize the loop: "latch block not empty").
  struct OpenTerms {
    float take_rho, take_u, fx, fy, fz;
    float rho_inf, ux, uy, uz;
  };
  OpenTerms open_terms(int face) const {
    const int kind = open.kind[face];
    const float half = 0.5f / open.rho_inf;
    return {kind == int(FaceKind::Inflow) ? 1.0f : 0.0f,
            kind == int(FaceKind::Outflow) ? 1.0f : 0.0f,
            bulk.p.force[0] * half,
            bulk.p.force[1] * half,
            bulk.p.force[2] * half,
            open.rho_inf,
            open.u_inf[0],
            open.u_inf[1],
            open.u_inf[2]};
  }

  /// Whether an open cell of face `Face` (−1: any) sends population c = (cx, cy, cz) to a cell that
  /// reads it next step: the interior, where c points inwards (c's component along the face's axis
  /// +1 on a low face, −1 on a high one). The others are dead where their cell is not near-solid and
  /// the opposite face is open or solid (lean: lean_faces and no wall link): the rest population
  /// and those in the face's plane land on cells of the same face, open or solid, which read
  /// nothing; the outward ones wrap to the opposite face's cells, open or solid too. Every readout of an open
  /// cell reads the cell one in instead (readout_cell), and an open cell that a wall link reads
  /// stores all of them (kRowStoresAll), so nothing reads a dead slot.
  static constexpr bool live(int face, int cx, int cy, int cz) {
    if (face < 0) return true;
    const int c = face / 2 == 0 ? cx : (face / 2 == 1 ? cy : cz);
    return c == ((face & 1) ? -1 : 1);
  }
  /// Whether the open cells of face `face` store only their live populations: a face of lean_faces,
  /// no profile (that variant stays as it was, to keep the instances down), and none of the cells a
  /// wall link reads (`near`: kRowStoresAll, row_end_stores_all).
  bool lean(int face, bool near) const { return !open.profile && !near && ((lean_faces >> face) & 1); }

  /// Open cell n, its neighbours nb, its face state s (4 floats) and, with Profile, its profile
  /// pr[3m …] (the loop's index m, not a pointer of its own): its face's equilibrium written as
  /// write_cell writes it where `keep` is all ones; elsewhere its slots keep what they hold (the
  /// stores stay unconditional: GCC 12 does not vectorize conditional ones, see BulkStep::update).
  /// Profile is a template argument and not a test on pr: GCC 12 leaves the loop-invariant test in
  /// the loop, and the loads under it keep the loop from vectorizing. With Face ≥ 0 (the open cells
  /// of that face where lean) only the 5 (D3Q19) or 9 (D3Q27) live
  /// populations are stored (live): the frame's step at 128³ took 0.94–0.98 of the time of the one
  /// storing all 19, on the same solver in three processes (docs/BENCHMARKS.md, 2026-12-24).
  template <bool Profile, int Face = -1>
  GYRO_INLINE void put_open(Index n, const Neighbours<L>& nb, FaceState s, const float* pr, int m,
                            const OpenTerms& t, unsigned keep) const {
    const Index N = bulk.g.slot;
    float* f = bulk.f;
    float ux = t.ux, uy = t.uy, uz = t.uz;
    if constexpr (Profile) ux += pr[3 * m], uy += pr[3 * m + 1], uz += pr[3 * m + 2];
    const float rho = t.take_rho * s.rho + (1.0f - t.take_rho) * t.rho_inf;
    ux = t.take_u * (s.ux + t.fx) + (1.0f - t.take_u) * ux;
    uy = t.take_u * (s.uy + t.fy) + (1.0f - t.take_u) * uy;
    uz = t.take_u * (s.uz + t.fz) + (1.0f - t.take_u) * uz;
    float fs[L::Q];
    equilibrium<L>(rho - 1.0f, ux, uy, uz, fs);
    if constexpr (Face < 0) f[n] = select_bits(keep, fs[0], f[n]);
    GYRO_UNROLL
    for (int q = 1; q < L::Q; q += 2) {
      // f_q goes to n + c_q, read there; f_{q+1} (along −c_q) stays at n, read by n − c_q. The tests
      // on live fold away: the loop is unrolled
      float& to_nb = f[nb_slot<Odd>(q) * N + nb.of(n, q)];
      float& to_own = f[own_slot<Odd>(q) * N + n];
      if (live(Face, L::cx(q), L::cy(q), L::cz(q))) to_nb = select_bits(keep, fs[q], to_nb);
      if (live(Face, -L::cx(q), -L::cy(q), -L::cz(q))) to_own = select_bits(keep, fs[q + 1], to_own);
    }
  }

  /// A device's x+ face state (x_face_state; the host finds both x faces' after the rows,
  /// x_state_after), when the row's last cells have not been updated yet but the others have: read
  /// before the row's loop, its cell at the far end made the row's accesses jump ahead and back, and
  /// the hardware prefetcher stopped streaming the row (the far-field frame at 128³ took 1.26 times
  /// the forced periodic step instead of 1.11; docs/BENCHMARKS.md).
  void before_last_block(int j, int k) const {
    if (!x_after) x_face_state(1, j, k);
  }

  /// The state the open cells of x face `face` (x− 0, x+ 1) read, as FacePrepass finds it, from the
  /// cell one in from the face, for the rows off the faces' edges (those stay with FacePrepass: their
  /// inner cell lies in another row). Solid face cells get none, as in FacePrepass.
  void x_face_state(int face, int j, int k) const {
    const Grid& g = bulk.g;
    if (!(x_state & (1 << face)) || j < 1 || j > g.ny - 2 || k < 1 || k > g.nz - 2) return;
    if (flag_type(bulk.flags[g.linear(face ? g.nx - 1 : 0, j, k)]) == kSolid) return;
    float fs[L::Q], rho, ux, uy, uz;
    bulk.load_inner(face ? g.nx - 2 : 1, j, k, fs);
    macroscopic<L>(fs, bulk.p.force, rho, ux, uy, uz);
    float* st = open.state + 4 * (open.offset[face] + j + Index(g.ny) * k);
    st[0] = rho, st[1] = ux, st[2] = uy, st[3] = uz;
  }

  /// x_face_state of x face `face` for rows j … j + n − 1 of plane k (rows()), found after their
  /// bulk loops from what the cell one in from the face holds then (state_after), as one vector
  /// across the rows (host only: x_after). The quarter-turn test
  /// RowEnds.XFaceStateMatchesTheFacePrepassUnderAQuarterTurn compares the x faces with the y faces,
  /// with either sponge target and a force.
  /// Why after, and why a vector (docs/BENCHMARKS.md, Zen 5 host with AVX-512, 128³): read before the
  /// row's loop (x−), while the row's first cache lines are not in yet, the state cost more than all
  /// the rest of the frame's boundary work (frame without its sponge +31–35 % over the forced
  /// periodic step; found after the loop, a row at a time, +14–27 %). A row at a time it was still
  /// scalar code, two cells a row against the bulk's 16-float vectors; as a vector across the rows
  /// the frame's step took 0.91–0.94 of the row-at-a-time step in one process.
  void x_state_after(int face, int j, int k, int n) const {
    const Grid& g = bulk.g;
    if (!(x_state & (1 << face)) || k < 1 || k > g.nz - 2) return;
    // the rows off the y faces' edges (those stay with FacePrepass): 1 ≤ j ≤ ny − 2, so that every
    // lane's loads stay inside the lattice
    const int j0 = std::max(j, 1), j1 = std::min(j + n, g.ny - 1);
    const int inner = face ? g.nx - 2 : 1;
    const Index to_face = face ? g.ox : -g.ox;  // from the inner cell to the face cell
    const Flag* flags = bulk.flags;
    const UndoTerms u = undo_terms();
    float* st = open.state + 4 * (open.offset[face] + Index(g.ny) * k);  // plane index j + ny k
    // 8 lanes, as a batch holds at most kHostVectorCells rows: with the 16 GCC picks on an AVX-512
    // host (-march=native) a batch would never reach the vector body, only the scalar remainder
#pragma omp simd simdlen(core::kHostVectorCells)
    for (int jr = j0; jr < j1; ++jr) {
      const Index c = g.linear(inner, jr, k);
      // a solid face cell gets no state; its lane stores back what the state holds. The flags are
      // loaded in every lane: under a condition GCC makes them masked loads it cannot vectorize
      const Flag at_face = flags[c + to_face];
      const unsigned keep = 0u - unsigned(flag_type(at_face) != kSolid);
      float fs[L::Q];
      bulk.load_inner(inner, jr, k, fs);
      const FaceState in = state_after(fs, flags[c], Sponged ? bulk.sponge.rate(g, inner, jr, k) : 0.0f, u);
      float* s = st + 4 * jr;
      s[0] = select_bits(keep, in.rho, s[0]), s[1] = select_bits(keep, in.ux, s[1]);
      s[2] = select_bits(keep, in.uy, s[2]), s[3] = select_bits(keep, in.uz, s[3]);
    }
  }

  /// What state_after undoes, as locals of the loop that calls it: read through the functor in the
  /// loop, GCC 12 reloads float members after every float store and does not vectorize it (see
  /// OpenTerms). The uniform force F (Force) and the sponge's target δρ∞, j∞ (Sponged), else 0.
  struct UndoTerms {
    float fx, fy, fz;
    float drho_inf, jx_inf, jy_inf, jz_inf;
  };
  UndoTerms undo_terms() const {
    UndoTerms u{0, 0, 0, 0, 0, 0, 0};
    if constexpr (Force) u.fx = bulk.p.force[0], u.fy = bulk.p.force[1], u.fz = bulk.p.force[2];
    if constexpr (Sponged) {
      const BlendTarget& t = bulk.sponge.target;
      u.drho_inf = t.rho - 1.0f, u.jx_inf = t.j[0], u.jy_inf = t.j[1], u.jz_inf = t.j[2];
    }
    return u;
  }

  /// The state FacePrepass reads from a cell — ρ and u = (j + F/2)/ρ of its pre-step populations —
  /// found after its row's bulk loop from what the cell holds then: fs as load_cell loads them, fl
  /// its flags, sigma its sponge rate (Sponged). Where the bulk has collided the cell
  /// (BulkStep::stores), its pairs are stored swapped (j' = −Σ c f as loaded), and the collision
  /// keeps ρ and moves j by F; the sponge's blend f'' = (1 − σ) f' + σ g is undone on both:
  /// δρ = (δρ'' − σ δρ∞)/(1 − σ), and j = (j'' − σ j∞)/(1 − σ) − F towards the far field or
  /// j = j'' − F with keep_momentum (collide: Σ f'' and Σ c f''). σ < 1 on a cell one in from a
  /// face (Sponge::rate_at: distance ≥ 1, strength ≤ 1). Elsewhere (solid; special, not collided
  /// yet) the populations are the pre-step ones. Equal to FacePrepass's to float rounding (the
  /// tests RowEnds.*UnderAQuarterTurn and RowEnds.FaceRowsWrittenAfterTheirInnerRowMatch…).
  GYRO_INLINE FaceState state_after(const float (&fs)[L::Q], Flag fl, float sigma, const UndoTerms& u) const {
    const unsigned collided = 0u - unsigned(bulk.stores(fl));
    float drho, jx, jy, jz;
    moments<L>(fs, drho, jx, jy, jz);
    // where collided: the pairs swapped, the sponge's blend and F undone; elsewhere as loaded
    float ud = drho, ux = -jx, uy = -jy, uz = -jz;
    if constexpr (Sponged) {
      const float inv_stay = 1.0f / (1.0f - sigma);
      ud = (ud - sigma * u.drho_inf) * inv_stay;
      if constexpr (!Keep) {
        ux = (ux - sigma * u.jx_inf) * inv_stay, uy = (uy - sigma * u.jy_inf) * inv_stay;
        uz = (uz - sigma * u.jz_inf) * inv_stay;
      }
    }
    drho = select_bits(collided, ud, drho);
    jx = select_bits(collided, ux - u.fx, jx), jy = select_bits(collided, uy - u.fy, jy);
    jz = select_bits(collided, uz - u.fz, jz);
    const float rho = 1.0f + drho, inv_rho = 1.0f / rho;
    return {rho, (jx + 0.5f * u.fx) * inv_rho, (jy + 0.5f * u.fy) * inv_rho, (jz + 0.5f * u.fz) * inv_rho};
  }

  /// The host's hook after row (j, k) (core::for_each_cell_with_row_ends, with rows_after): the
  /// open y and z faces' rows whose inner row (FacePrepass's inward along y and z) is this one are
  /// written now, their state found from this row as it is after its bulk loop (open_row_after):
  /// up to three rows, (0, k) or (ny − 1, k) on a y face, (j, 0) or (j, nz − 1) on a z face, and the
  /// edge row on both. A face row is on no other row's list, and its own begin skips it; its open
  /// cells write their own slots only, which no other row touches, so which thread runs it and when
  /// does not matter. Its x ends too (ends_after), and its own operator() leaves them.
  void after_row(int j, int k) const {
    if (!rows_after) return;
    const Grid& g = bulk.g;
    if (row_face(j, k) >= 0) return;           // a face row is no inner row (every axis has 3 cells or more)
    int js[3] = {j, j, j}, ks[3] = {k, k, k};  // three where the axis has 3 cells, both faces open
    int nj = 1, nk = 1;
    if (j == 1 && open.kind[2] != 0) js[nj++] = 0;
    if (j == g.ny - 2 && open.kind[3] != 0) js[nj++] = g.ny - 1;
    if (k == 1 && open.kind[4] != 0) ks[nk++] = 0;
    if (k == g.nz - 2 && open.kind[5] != 0) ks[nk++] = g.nz - 1;
    for (int a = 0; a < nj; ++a)
      for (int b = 0; b < nk; ++b) {
        if (a == 0 && b == 0) continue;  // the row itself
        const int jf = js[a], kf = ks[b];
        const unsigned bits = row_types[jf + Index(g.ny) * kf], types = bits & kRowTypeBits;
        if (types == 1u << kSolid) continue;
        const int face = row_face(jf, kf);
        const bool near = bits & kRowStoresAll;
        if (types == 1u << kOpen) {
          open_row_after<false>(face, jf, kf, j, k, near);
        } else {
          open_row_after<true>(face, jf, kf, j, k, near);
        }
        ends_after(jf, kf, j, k);
      }
  }

  /// The two x ends of face row (j, k) with rows_after, right after its cells (after_row), where
  /// open: their state found from inner row (ji, ki) as it is now (state_after) and put in the face
  /// state, then written as end_cell writes them. The inner cell is one in along every open axis
  /// (FacePrepass's): the inner row's cell 1 or nx − 2, or with x periodic its end cell, which is not
  /// updated yet (the inner row's ends run in its batch, after this hook), hence its wrapped x
  /// neighbours. Two scalar cells a row, in the pass: as FacePrepass's scalar entries they were a pass
  /// of their own over the lattice's edges, 1 % of the frame's bulk pass at 128³ (docs/BENCHMARKS.md).
  void ends_after(int j, int k, int ji, int ki) const {
    const Grid& g = bulk.g;
    const Index wrap = Index(g.nx - 1) * g.ox;
    const UndoTerms u = undo_terms();
    for (int e = 0; e < 2; ++e) {
      const int i = e ? g.nx - 1 : 0;
      if (flag_type(bulk.flags[g.linear(i, j, k)]) != kOpen) continue;
      Index plane = 0;
      const int face = open.face_of(g, i, j, k, plane);
      const int ii = inward(open, i, g.nx, 0);
      const Index xp = ii == g.nx - 1 ? -wrap : g.ox, xm = ii == 0 ? wrap : -g.ox;
      const Index c = g.linear(ii, ji, ki);
      float fs[L::Q];
      bulk.load(c, row_neighbours<L>(g, ji, ki, xp, xm), fs);
      const FaceState st =
          state_after(fs, bulk.flags[c], Sponged ? bulk.sponge.rate(g, ii, ji, ki) : 0.0f, u);
      float* s = open.state + 4 * (open.offset[face] + plane);
      s[0] = st.rho, s[1] = st.ux, s[2] = st.uy, s[3] = st.uz;
      write_open(i, j, k);
    }
  }

  /// open_row of face row (j, k), its state found from inner row (ji, ki) after that row's bulk loop
  /// (state_after), cell by cell in one loop: the state never goes to memory. A loop of its own, not
  /// open_row's with the state's source a template choice: with the state chosen in the loop (an
  /// `if constexpr` or a lambda returning it), GCC 12 vectorized neither variant (2026-12-24). With
  /// FaceRowPrepass before the step, the face rows' state was a pass of its own over their inner rows, 3.5 %
  /// of the frame's bulk pass at 128³ on the Zen 5 host (docs/BENCHMARKS.md).
  /// Its cells store only their live populations where lean, else all (put_open's Face).
  template <bool Mixed>
  void open_row_after(int face, int j, int k, int ji, int ki, bool near) const {
    if (open.profile) return open_row_after<Mixed, true, -1>(face, j, k, ji, ki);
    if (!lean(face, near)) return open_row_after<Mixed, false, -1>(face, j, k, ji, ki);
    switch (face) {
      case 2:
        return open_row_after<Mixed, false, 2>(face, j, k, ji, ki);
      case 3:
        return open_row_after<Mixed, false, 3>(face, j, k, ji, ki);
      case 4:
        return open_row_after<Mixed, false, 4>(face, j, k, ji, ki);
      default:
        return open_row_after<Mixed, false, 5>(face, j, k, ji, ki);
    }
  }
  template <bool Mixed, bool Profile, int Face>
  void open_row_after(int face, int j, int k, int ji, int ki) const {
    const Grid& g = bulk.g;
    const Neighbours<L> nb = row_neighbours<L>(g, j, k, g.ox, -g.ox);
    // an inner row is off the open faces, not off the periodic ones: it may wrap along y or z
    const Neighbours<L> inner_nb = row_neighbours<L>(g, ji, ki, g.ox, -g.ox);
    // the face plane's index of cell (i, j, k) is i + row
    const Index row = open.offset[face] + (face < 4 ? Index(g.nx) * k : Index(g.nx) * j);
    const float* pr = Profile ? open.profile + 3 * row : nullptr;
    const OpenTerms t = open_terms(face);
    const UndoTerms u = undo_terms();
    const Index base = g.linear(0, j, k), inner = g.linear(0, ji, ki);
    const Flag* flags = bulk.flags;
    // as locals: read through the functor in the loop, GCC 12 does not hoist them past the loop's
    // float stores (the functor holds floats) and does not vectorize it (see OpenTerms)
    const float* f = bulk.f;
    const Index N = g.slot;
    const float* rates =
        Sponged ? bulk.sponge.rates + Index(bulk.sponge.row_class(g, ji, ki)) * g.nx : nullptr;
#pragma omp simd
    for (int i = 1; i < g.nx - 1; ++i) {
      float fs[L::Q];
      load_cell<L, Odd>(f, N, inner + i, inner_nb, fs);
      put_open<Profile, Face>(base + i, nb, state_after(fs, flags[inner + i], Sponged ? rates[i] : 0.0f, u),
                              pr, i, t, 0u - unsigned(!Mixed || flag_type(flags[base + i]) == kOpen));
    }
  }

  /// A row's two x ends, on a device and for the host's rows that rows() does not take. None of the
  /// latter needs x_state_after: an x face's open cell makes its row batched() unless the row lies
  /// on an open y or z face, whose ends' state is FacePrepass's, or with rows_after ends_after's,
  /// which has written them already.
  void operator()(int j, int k) const {
    const Grid& g = bulk.g;
    if (g.nx < 2 || (rows_after && row_face(j, k) >= 0)) return;
    const Index wrap = Index(g.nx - 1) * g.ox;
    end_cell(0, j, k, g.ox, wrap);
    end_cell(g.nx - 1, j, k, -wrap, -g.ox);
  }

  /// Whether row (j, k) has its x ends done by rows(): a plain fluid end cell (one the vector of
  /// rows() stores), or, off the open y and z faces, open end cells (the far field's x faces, whose
  /// open cells rows() writes as one vector too). The rest, the rows of an open y or z face, are
  /// finished with their cells: with rows_after by ends_after, else by operator() with FacePrepass's
  /// state. Their open end cells take the first open face in face_of's order (an x face where x is
  /// open), and their state from the cell one in along every open axis, which lies in another row.
  bool batched(int j, int k) const {
    const Grid& g = bulk.g;
    if (g.nx < 2) return false;
    const Flag a = bulk.flags[g.linear(0, j, k)], b = bulk.flags[g.linear(g.nx - 1, j, k)];
    if (plain_end(a) || plain_end(b)) return true;
    return row_face(j, k) < 0 && (flag_type(a) == kOpen || flag_type(b) == kOpen);
  }
  static bool plain_end(Flag fl) { return (fl & Flag(~(kSponge | kNearSolid | kEdge))) == 0; }

  /// The host's operator() for rows j … j + n − 1 of plane k (core::for_each_cell_with_row_ends):
  /// each x end as one vector across the rows, then its open cells as another (open_x_end; rows of
  /// an open y or z face never come here, see batched). A scalar fluid end
  /// cell cost about 15 vector cells' time (two a row were a quarter of the periodic step at 128³;
  /// docs/BENCHMARKS.md). In the vector every end cell is loaded and collided, and those that are
  /// not plain fluid (open, solid, forced) store back what they loaded, as in the bulk; the open ones
  /// are written after it.
  /// Only rows where batched() is true come here, so nx ≥ 2.
  void rows(int j, int k, int n) const {
    const Grid& g = bulk.g;
    const Index wrap = Index(g.nx - 1) * g.ox;
    // an end where no cell of the rows would be stored (a far-field face's open cells) is not run
    bool fluid[2] = {false, false}, opened[2] = {false, false}, all_open[2] = {true, true};
    bool near[2] = {false, false};  // an open end cell a wall link reads: all its populations stored
    for (int r = 0; r < n; ++r)
      for (int e = 0; e < 2; ++e) {
        const Flag fl = bulk.flags[g.linear(e ? g.nx - 1 : 0, j + r, k)];
        const bool is_open = flag_type(fl) == kOpen;
        fluid[e] |= plain_end(fl), opened[e] |= is_open, all_open[e] &= is_open;
        near[e] |= (row_types[j + r + Index(g.ny) * k] & row_end_stores_all(e)) != 0;
      }
    if (fluid[0]) {
#pragma omp simd
      for (int r = 0; r < n; ++r) bulk.update(0, j + r, k, g.ox, wrap, kEdge);
    }
    if (fluid[1]) {
#pragma omp simd
      for (int r = 0; r < n; ++r) bulk.update(g.nx - 1, j + r, k, -wrap, -g.ox, kEdge);
    }
    if (x_after) x_state_after(0, j, k, n), x_state_after(1, j, k, n);
    if (opened[0]) open_x_end(0, j, k, n, g.ox, wrap, all_open[0], near[0]);
    if (opened[1]) open_x_end(1, j, k, n, -wrap, -g.ox, all_open[1], near[1]);
  }

  /// The open cells of x face `face` (x− 0, x+ 1) on rows j … j + n − 1 of plane k, none of them on
  /// an open y or z face, as write_open writes them (open_cell_state, equilibrium, write_cell) with
  /// the face's kind resolved once, as one vector across the rows; the other end cells (fluid,
  /// solid) store back what their slots hold. The x neighbours are at n + xp and n + xm. Written one
  /// by one right after each row (end_cell), the two open cells of every far-field row made the
  /// x-faces-only frame at 64³ 1.10–1.15 times the forced periodic step; as vectors here 1.03–1.06
  /// (docs/BENCHMARKS.md, 2026-12-20). On the AMD hosts since (-march=znver1) GCC 12 leaves this loop
  /// scalar, its stores being a row apart (-fopt-info-vec, 2026-12-21), as it does the fluid x ends
  /// of rows(); on the Zen 5 host of 2026-12-23 (AVX-512) it vectorizes them all.
  /// The open cells store only their live populations where lean, else all (put_open's Face).
  void open_x_end(int face, int j, int k, int n, Index xp, Index xm, bool all_open, bool near) const {
    if (open.profile) {
      all_open ? open_x_end<true, true, -1>(face, j, k, n, xp, xm)
               : open_x_end<true, false, -1>(face, j, k, n, xp, xm);
    } else if (!lean(face, near)) {
      all_open ? open_x_end<false, true, -1>(face, j, k, n, xp, xm)
               : open_x_end<false, false, -1>(face, j, k, n, xp, xm);
    } else if (face == 0) {
      all_open ? open_x_end<false, true, 0>(face, j, k, n, xp, xm)
               : open_x_end<false, false, 0>(face, j, k, n, xp, xm);
    } else {
      all_open ? open_x_end<false, true, 1>(face, j, k, n, xp, xm)
               : open_x_end<false, false, 1>(face, j, k, n, xp, xm);
    }
  }
  /// AllOpen: every end cell of the rows is open (the far field's rows off the ground), so every
  /// lane stores and none loads what its slots held first: the frame's step at 128³ took 0.96–0.99 of
  /// the masked one's in one process on the same solver, six measures (docs/BENCHMARKS.md, 2026-12-24).
  template <bool Profile, bool AllOpen, int Face>
  void open_x_end(int face, int j, int k, int n, Index xp, Index xm) const {
    const Grid& g = bulk.g;
    const int i = face ? g.nx - 1 : 0;
    // the face plane's index of cell (i, j + r, k) is j + r + ny k
    const Index plane = open.offset[face] + j + Index(g.ny) * k;
    const float* st = open.state + 4 * plane;
    const float* pr = Profile ? open.profile + 3 * plane : nullptr;
    const OpenTerms t = open_terms(face);
#pragma omp simd
    for (int r = 0; r < n; ++r) {
      const Index c = g.linear(i, j + r, k);
      put_open<Profile, Face>(c, row_neighbours<L>(g, j + r, k, xp, xm), FaceState::at(st + 4 * r), pr, r, t,
                              AllOpen ? ~0u : 0u - unsigned(flag_type(bulk.flags[c]) == kOpen));
    }
  }

  void end_cell(int i, int j, int k, Index xp, Index xm) const {
    const Flag fl = bulk.flags[bulk.g.linear(i, j, k)];
    if (flag_type(fl) == kOpen) {
      write_open(i, j, k);
      return;
    }
    if (flag_type(fl) == kSolid) return;
    bulk.update(i, j, k, xp, xm, kEdge);
  }

  /// Open cell (i, j, k) takes its face's equilibrium.
  void write_open(int i, int j, int k) const {
    const Grid& g = bulk.g;
    float rho, ux, uy, uz, fs[L::Q];
    open_cell_state(open, g, i, j, k, bulk.p.force, rho, ux, uy, uz);
    equilibrium<L>(rho - 1.0f, ux, uy, uz, fs);
    write_cell<L, Odd>(bulk.f, g, i, j, k, fs);
  }
};

/// Every non-bulk fluid or open cell. `list` is the static special list, or (forced_list = true) the
/// sparse force list, in which case cells that are also static-special are skipped (they are on the
/// static list and find their force there).
template <class L, bool Les, bool Odd>
struct SpecialStep {
  float* f;
  const Flag* flags;
  const Index* list;
  bool forced_list;
  Grid g;
  CollisionParams p;
  OpenFaces open;
  Sponge sponge;
  SparseForces sparse;

  void operator()(Index m) const {
    const Index n = list[m];
    const Flag fl = flags[n];
    if (forced_list && is_static_special(fl)) return;
    if (flag_type(fl) == kSolid) return;
    int i, j, k;
    g.coords(n, i, j, k);
    float fs[L::Q];

    if (flag_type(fl) == kOpen) {  // an open cell sends equilibrium populations; it reads nothing
      float rho, ux, uy, uz;
      const float force[3] = {p.force[0], p.force[1], p.force[2]};
      open_cell_state(open, g, i, j, k, force, rho, ux, uy, uz);
      equilibrium<L>(rho - 1.0f, ux, uy, uz, fs);
      write_cell<L, Odd>(f, g, i, j, k, fs);
      return;
    }

    read_cell<L, Odd>(f, g, i, j, k, fs);

    float fx = p.force[0], fy = p.force[1], fz = p.force[2];
    if (fl & kForced) {
      float sx = 0, sy = 0, sz = 0;
      if (forced_list) {
        sx = sparse.force[3 * m], sy = sparse.force[3 * m + 1], sz = sparse.force[3 * m + 2];
      } else {
        sparse.find(n, sx, sy, sz);
      }
      fx += sx, fy += sy, fz += sz;
    }
    if (!(fl & kSponge)) {
      collide<L, Les>(fs, p, fx, fy, fz);
    } else {
      const float sigma = sponge.rate(g, i, j, k);
      if (sponge.keep_momentum)
        collide<L, Les, true, Blend::Momentum>(fs, p, fx, fy, fz, sigma, sponge.target);
      else
        collide<L, Les, true, Blend::FarField>(fs, p, fx, fy, fz, sigma, sponge.target);
    }
    write_cell<L, Odd>(f, g, i, j, k, fs);
  }
};

/// For each face cell of the open faces: the macroscopic state of the nearest interior cell.
/// `face_cells` lists, per entry, the face index in the low 3 bits and the plane index above them.
template <class L, bool Odd>
struct FacePrepass {
  const float* f;
  const Flag* flags;
  const Index* entries;
  Grid g;
  OpenFaces open;
  float force[3];

  void operator()(Index m) const {
    const Index e = entries[m];
    const int face = int(e & 7);
    const Index plane = e >> 3;
    const int axis = face / 2;
    int i = 0, j = 0, k = 0;
    if (axis == 0) {
      j = int(plane % g.ny), k = int(plane / g.ny);
      i = (face & 1) ? g.nx - 1 : 0;
    } else if (axis == 1) {
      i = int(plane % g.nx), k = int(plane / g.nx);
      j = (face & 1) ? g.ny - 1 : 0;
    } else {
      i = int(plane % g.nx), j = int(plane / g.nx);
      k = (face & 1) ? g.nz - 1 : 0;
    }
    // one cell inwards along every open axis the cell touches
    i = inward(open, i, g.nx, 0), j = inward(open, j, g.ny, 1), k = inward(open, k, g.nz, 2);
    float fs[L::Q];
    read_cell<L, Odd>(f, g, i, j, k, fs);
    float rho, ux, uy, uz;
    macroscopic<L>(fs, force, rho, ux, uy, uz);
    float* s = open.state + 4 * (open.offset[face] + plane);
    s[0] = rho, s[1] = ux, s[2] = uy, s[3] = uz;
  }
};

/// FacePrepass for the cells of a y or z face row between its x ends, a row per index and
/// vectorized along it: the inner row is one step in along every open axis the row touches, and
/// along x the inner cell of face cell i is i itself. `rows` lists, per entry, the face in the low 3
/// bits and above them the row's k (y face) or j (z face); commit_geometry leaves out the rows solid
/// throughout. A solid cell of a listed row keeps its old state (no conditional store: it would keep
/// the loop scalar, see BulkStep::update).
template <class L, bool Odd>
struct FaceRowPrepass {
  const float* f;
  const Flag* flags;
  const Index* rows;
  Grid g;
  OpenFaces open;
  float force[3];

  void operator()(Index m) const {
    const Index e = rows[m];
    const int face = int(e & 7), r = int(e >> 3);
    const int j = face / 2 == 1 ? ((face & 1) ? g.ny - 1 : 0) : r;
    const int k = face / 2 == 2 ? ((face & 1) ? g.nz - 1 : 0) : r;
    const int ji = inward(open, j, g.ny, 1), ki = inward(open, k, g.nz, 2);
    const Neighbours<L> nb = row_neighbours<L>(g, ji, ki, g.ox, -g.ox);
    const Index at = g.linear(0, j, k), inner = g.linear(0, ji, ki), N = g.slot;
    float* st = open.state + 4 * (open.offset[face] + Index(g.nx) * r);  // plane index i + nx r
#pragma omp simd
    for (int i = 1; i < g.nx - 1; ++i) {
      float fs[L::Q], rho, ux, uy, uz;
      load_cell<L, Odd>(f, N, inner + i, nb, fs);
      macroscopic<L>(fs, force, rho, ux, uy, uz);
      const unsigned keep = 0u - unsigned(flag_type(flags[at + i]) != kSolid);
      float* s = st + 4 * i;
      s[0] = select_bits(keep, rho, s[0]), s[1] = select_bits(keep, ux, s[1]);
      s[2] = select_bits(keep, uy, s[2]), s[3] = select_bits(keep, uz, s[3]);
    }
  }
};

}  // namespace gyro::lbm
