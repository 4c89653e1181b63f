#pragma once
/// lbm/grid.hpp — lattice geometry as kernels see it: linear index, coordinates, periodic neighbours.
#include "core/backend.hpp"

namespace gyro::lbm {

using core::Index;

/// Grid geometry as kernels see it. Offsets along a dimension of size 1 are 0 (periodic onto itself).
struct Grid {
  int nx = 1, ny = 1, nz = 1;
  Index n_cells = 0;
  /// Distance in floats between two populations' slots: n_cells rounded up to 1024 (4 KiB) plus 16
  /// (one cache line). Slots a multiple of 4 KiB apart put the Q streams of a cell into one set of
  /// the 8-way L1 and L2 caches, which cannot hold them: 128³ D3Q19 ran at 0.55–0.6× the speed it has
  /// with the pad (docs/BENCHMARKS.md, "The flag word, the slot pad, whole vectors"). With an odd
  /// number of lines mod 4 KiB every slot starts in a set of its own, and on a cache line.
  Index slot = 0;
  Index ox = 0, oy = 0, oz = 0;  // neighbour offsets per unit step in x, y, z

  static Grid make(core::Extent3 e) {
    Grid g;
    g.nx = e.nx, g.ny = e.ny, g.nz = e.nz;
    g.n_cells = e.cells();
    g.slot = (g.n_cells + 1023) / 1024 * 1024 + 16;
    g.ox = e.nx > 1 ? 1 : 0;
    g.oy = e.ny > 1 ? Index(e.nx) : 0;
    g.oz = e.nz > 1 ? Index(e.nx) * e.ny : 0;
    return g;
  }
  Index linear(int i, int j, int k) const { return i + Index(nx) * (j + Index(ny) * k); }
  void coords(Index n, int& i, int& j, int& k) const {
    i = int(n % nx);
    const Index r = n / nx;
    j = int(r % ny);
    k = int(r / ny);
  }
  static int wrap(int a, int n) { return a < 0 ? a + n : (a >= n ? a - n : a); }
  Index neighbour(int i, int j, int k, int cx, int cy, int cz) const {
    return linear(wrap(i + cx, nx), wrap(j + cy, ny), wrap(k + cz, nz));
  }
};

/// Position of n in the ascending list v[0..count), −1 if absent (binary search; sparse cell lists).
inline Index find_sorted(const Index* v, Index count, Index n) {
  Index lo = 0, hi = count;
  while (lo < hi) {
    const Index mid = (lo + hi) / 2;
    if (v[mid] < n)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo < count && v[lo] == n ? lo : -1;
}

}  // namespace gyro::lbm
