#pragma once
/// core/backend.hpp — the one launch mechanism every lattice kernel goes through (DESIGN.md §9).
///
/// A kernel is a trivially copyable functor `f(i, j, k)` (or `f(index)`), built on the host and
/// passed by value; the backend runs it over a box of cells:
///   Host   — `omp parallel for` over (k, j) rows, `omp simd` over i (x is the fastest index);
///   Device — `omp target teams distribute parallel for simd collapse(3)`; data are device-resident
///            (allocated with omp_target_alloc), only small arrays cross per step. The simd matters:
///            GCC's nvptx and amdgcn targets map OpenMP threads to warps (wavefronts) and simd to
///            their 32 (64) lanes, so without it one lane of each worked (libgomp manual, "Offload-
///            Target Specifics"); clang's x86_64 host device vectorizes the loop with it, which made
///            the offload-host suite's lattice cases 1.3–2.3× faster (docs/BENCHMARKS.md).
/// The Device backend exists only in offload builds (GYRO_OFFLOAD). GCC 12 crashes on a lambda
/// defined inside a target region and on firstprivate(f) with collapse(3): f stays implicit.
#include <omp.h>
#include <sys/mman.h>

#include <array>
#include <concepts>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <utility>

#include "core/pragma.hpp"

namespace gyro::core {

using Index = std::int64_t;

struct Extent3 {
  int nx = 0, ny = 0, nz = 0;
  constexpr Index cells() const { return Index(nx) * ny * nz; }
  constexpr Index linear(int i, int j, int k) const { return i + Index(nx) * (j + Index(ny) * k); }
  constexpr bool operator==(const Extent3&) const = default;
};

/// Half-open box of cells [lo, hi).
struct Box3 {
  int lo[3] = {0, 0, 0};
  int hi[3] = {0, 0, 0};
  constexpr bool empty() const { return hi[0] <= lo[0] || hi[1] <= lo[1] || hi[2] <= lo[2]; }
};

struct Host {
  static constexpr bool on_device = false;
  static constexpr const char* name = "host";
};
#if defined(GYRO_OFFLOAD)
struct Device {
  static constexpr bool on_device = true;
  static constexpr const char* name = "device";
};
using DefaultBackend = Device;
#else
using DefaultBackend = Host;
#endif

template <class B, class F>
void for_each_cell(B, Box3 b, F f) {
  const int i0 = b.lo[0], i1 = b.hi[0], j0 = b.lo[1], j1 = b.hi[1], k0 = b.lo[2], k1 = b.hi[2];
  if (b.empty()) return;
  if constexpr (B::on_device) {
#pragma omp target teams distribute parallel for simd collapse(3)
    for (int k = k0; k < k1; ++k)
      for (int j = j0; j < j1; ++j)
        for (int i = i0; i < i1; ++i) f(i, j, k);
  } else {
    // Each thread works on its own copy of the functor: a local whose address does not escape, so
    // GCC keeps its members in registers instead of reloading them after every float store.
#pragma omp parallel
    {
      const F fl = f;
#pragma omp for collapse(2) schedule(static)
      for (int k = k0; k < k1; ++k)
        for (int j = j0; j < j1; ++j) {
#pragma omp simd
          for (int i = i0; i < i1; ++i) fl(i, j, k);
        }
    }
  }
}

/// Cells per vector of the host's row loops: 8 floats fill an AVX2 register, what GCC 12 picks for
/// the bulk step with -march=native on AVX2 machines and on the AVX-512 Intel ones seen (it prefers
/// 256-bit vectors there); on a narrower ISA a block is two vectors or more and stays right, only a
/// little less tight. On the Zen 5 host of 2026-12-23 (AVX-512; GCC 12 tunes for it as znver3) it
/// compiles the bulk's main loop to 512-bit vectors with a 256-bit remainder, and the loops over
/// a batch of rows take simdlen(8) where they must reach their vector body (objdump and
/// -fopt-info-vec; what 16 cells a block would give there is not measured).
inline constexpr int kHostVectorCells = 8;

namespace detail {
/// A row-end functor that can finish several rows at once: ends.rows(j, k, n) does what ends(j', k)
/// does for j' = j … j + n − 1, n ≤ kHostVectorCells, for rows where ends.batched(j', k) is true
/// (the others get ends(j', k) right after their cells, while they are in cache).
template <class E>
concept HasRowBatch = requires(const E& e, int j, int k, int n) {
  e.rows(j, k, n);
  { e.batched(j, k) } -> std::convertible_to<bool>;
};

/// A row-end functor with a host hook after each row: ends.after_row(j, k) right after the row's cells
/// (or after begin where it has skipped them), before the row joins a batch (HasRowBatch), by the
/// thread that ran the row and while its data are in cache. A device never calls it.
template <class E>
concept HasAfterRow = requires(const E& e, int j, int k) {
  e.after_row(j, k);
};

/// The host's pending run of consecutive finished rows of one plane, handed to ends.rows when it
/// holds a vector's worth or the next row does not continue it.
struct RowBatch {
  int j = 0, k = 0, n = 0;
  template <class E>
  void add(const E& ends, int row_j, int row_k) {
    if (n > 0 && (row_k != k || row_j != j + n)) flush(ends);
    if (n == 0) j = row_j, k = row_k;
    if (++n == kHostVectorCells) flush(ends);
  }
  template <class E>
  void flush(const E& ends) {
    if (n > 0) ends.rows(j, k, n);
    n = 0;
  }
};

/// Host: cells [i0, i1) of row (j, k) in whole vectors of kHostVectorCells cells: the whole blocks
/// before the last one as one loop, then `before_last()`, then the last block [i1 − W, i1), run as
/// one vector by `f.masked(i, j, k, on)` with only the cells not yet done switched on (all W of them
/// where the row is a whole number of blocks). A cell switched off must leave memory as it found it
/// (an esoteric-pull cell stores back what it loaded). Without the masked block the loop's
/// remainder, up to 7 cells of every row, ran GCC's scalar copy of the loop at about a vector's cost
/// per cell (docs/BENCHMARKS.md, "The flag word, the slot pad, whole vectors"). A row shorter than a
/// block takes the plain loop, after before_last().
template <class F, class H>
GYRO_INLINE void row_in_blocks(const F& f, int i0, int i1, int j, int k, const H& before_last) {
  constexpr int W = kHostVectorCells;
  if (i1 - i0 < W) {
    before_last();
#pragma omp simd
    for (int i = i0; i < i1; ++i) f(i, j, k);
    return;
  }
  // the last block's first cell not yet done: 1 to W cells are left for it
  const int v = i0 + (i1 - i0 - 1) / W * W;
  // its count a multiple of W: GCC's remainder code never runs
#pragma omp simd
  for (int i = i0; i < v; ++i) f(i, j, k);
  before_last();
  const int base = i1 - W;
  // `&`, not `&&`: the short circuit is control flow, which keeps GCC from vectorizing the loop
#pragma omp simd
  for (int b = 0; b < W; ++b) f.masked(base + b, j, k, base + b >= v);
}

}  // namespace detail

/// For every row (j, k) of the box, even where its i range is empty: ends.begin(j, k), then the row's
/// cells by f, with ends.before_last_block(j, k) before the last block of them, then ends(j, k).
/// begin returns true where it has done the row itself: the host then runs none of its cells, while a
/// device runs f on every cell of the box, so f must leave such a row as begin wrote it (skipping is
/// an optimisation only). On the host in one pass, while the row's data are in cache (the ends of a
/// row that wraps cannot join its vectorized loop, and a pass of their own would miss the cache on
/// every one of their strided accesses), in ascending i and in whole vectors: f also takes
/// `masked(i, j, k, on)`, which is the call itself where on and must leave memory untouched where
/// not, on any cell of the box (see row_in_blocks). before_last_block runs when the row's last cell
/// (i1 − 1) is not yet done, and on the host when every cell below i1 − W is (W =
/// kHostVectorCells): what a row-end functor reads of the cells at the row's far end before they
/// change, it reads there, and the row's accesses stay in ascending order. An `ends` with rows(j, k,
/// n) and batched(j, k) (detail::HasRowBatch) has its batched rows finished on the host up to
/// kHostVectorCells at a time, consecutive rows of one plane, after all their cells and while they
/// are still in L2: it can vectorize across them what it cannot along a row (the periodic x-end
/// cells: one vector for 8 rows took the periodic step at 128³ from 1.0 to 0.86 of its time,
/// docs/BENCHMARKS.md). An `ends` with after_row(j, k) (detail::HasAfterRow) has it called on the
/// host right after each row's cells. On a device as three kernels: begin and before_last_block, the
/// cells, ends.
///
/// Until 2026-12-20 begin could also hand a stretch of the row to a second, leaner functor (the
/// cells off the sponge layer); measured slower than one functor on the whole row (docs/BENCHMARKS.md,
/// "The sponged variant on whole rows"), it was removed.
template <class B, class F, class E>
void for_each_cell_with_row_ends(B, Box3 b, F f, E ends) {
  const int i0 = b.lo[0], i1 = b.hi[0], j0 = b.lo[1], j1 = b.hi[1], k0 = b.lo[2], k1 = b.hi[2];
  if (j1 <= j0 || k1 <= k0) return;
  if constexpr (B::on_device) {
#pragma omp target teams distribute parallel for simd collapse(2)
    for (int k = k0; k < k1; ++k)
      for (int j = j0; j < j1; ++j) {
        (void)ends.begin(j, k);
        ends.before_last_block(j, k);
      }
    for_each_cell(B{}, b, f);
#pragma omp target teams distribute parallel for simd collapse(2)
    for (int k = k0; k < k1; ++k)
      for (int j = j0; j < j1; ++j) ends(j, k);
  } else {
#pragma omp parallel
    {
      const F fl = f;  // thread-local copies, as in for_each_cell
      const E el = ends;
      // rows dealt out 16 at a time: whole blocks of the box (the ground's solid layers, which store
      // nothing) are cheaper than fluid, and one contiguous share per thread left one thread idle for
      // a sixth of the step in the aircraft-frame benchmark. Dealt out dynamically, to the thread that
      // is free: on the shared 2-core hosts the two cores do not run at the same speed (perf's samples
      // had one thread 13–61 % longer in the kernel than the other, then waiting), and a static deal
      // made every step wait for the slower one. Dynamic took the forced periodic step at 128³ 2–26 %
      // faster in one process (docs/BENCHMARKS.md, 2026-12-22); the cells of a row still run in order,
      // by one thread, and no row reads what another row of the pass writes
      constexpr int kChunk = 16;
      detail::RowBatch batch;
      // nowait: each thread's last batch is flushed after its share, the region's end is the barrier
#pragma omp for collapse(2) schedule(dynamic, kChunk) nowait
      for (int k = k0; k < k1; ++k)
        for (int j = j0; j < j1; ++j) {
          // a batch ends with its chunk, so that which rows share a batch does not depend on which
          // thread took the next chunk (a thread may take two chunks in a row): the same bits every run
          if constexpr (detail::HasRowBatch<E>)
            if ((Index(k - k0) * (j1 - j0) + (j - j0)) % kChunk == 0) batch.flush(el);
          if (el.begin(j, k)) {
            el.before_last_block(j, k);
          } else {
            detail::row_in_blocks(fl, i0, i1, j, k, [&el, j, k] { el.before_last_block(j, k); });
          }
          if constexpr (detail::HasAfterRow<E>) el.after_row(j, k);
          if constexpr (detail::HasRowBatch<E>) {
            if (el.batched(j, k)) {
              batch.add(el, j, k);
              continue;
            }
          }
          el(j, k);
        }
      if constexpr (detail::HasRowBatch<E>) batch.flush(el);
    }
  }
}

template <class B, class F>
void for_each_cell(B b, Extent3 e, F f) {
  for_each_cell(b, Box3{{0, 0, 0}, {e.nx, e.ny, e.nz}}, f);
}

/// f(n) for n in [0, count): sparse lists (boundary cells, forcing points, samples).
template <class B, class F>
void for_each_index(B, Index count, F f) {
  if (count <= 0) return;
  if constexpr (B::on_device) {
    // no simd here: GCC 12's nvptx offload compiler crashes on it (segfault in pass ompdevlow, for
    // MacroKernel, 2026-12-21); the lists are short beside the box loops
#pragma omp target teams distribute parallel for
    for (Index n = 0; n < count; ++n) f(n);
  } else {
#pragma omp parallel for schedule(static)
    for (Index n = 0; n < count; ++n) f(n);
  }
}

/// N sums over [0, count) on the host in a fixed order: thread t of T calls f(n, acc), which adds
/// into double (&acc)[N], for its static chunk [count·t/T, count·(t+1)/T) in index order, and the
/// partials are added in thread order after the parallel region. A given thread count therefore gives
/// the same bits on every run (issue 9: determinism); OpenMP's reduction clause combines partials in
/// the order the threads arrive, which with more than two threads changes the rounding from run to
/// run. Another thread count cuts the chunks elsewhere and changes the last bits of the sums (only of
/// the sums: the kernels are pointwise).
template <int N, class F>
std::array<double, N> host_ordered_sums(Index count, F f) {
  constexpr int kMaxThreads = 256;
  double partial[kMaxThreads][N] = {};
  int used = 1;
#pragma omp parallel num_threads(omp_get_max_threads() < kMaxThreads ? omp_get_max_threads() : kMaxThreads)
  {
    const int t = omp_get_thread_num(), threads = omp_get_num_threads();
#pragma omp single
    used = threads;
    double acc[N] = {};
    const Index lo = count * t / threads, hi = count * (t + 1) / threads;
    for (Index n = lo; n < hi; ++n) f(n, acc);
    for (int c = 0; c < N; ++c) partial[t][c] = acc[c];
  }
  std::array<double, N> out{};
  for (int t = 0; t < used; ++t)
    for (int c = 0; c < N; ++c) out[c] += partial[t][c];
  return out;
}

/// Sum of f(n) over [0, count) in double precision; on the host in a fixed order (host_ordered_sums).
template <class B, class F>
double reduce_sum(B, Index count, F f) {
  double s = 0.0;
  if (count <= 0) return s;
  if constexpr (B::on_device) {
#pragma omp target teams distribute parallel for reduction(+ : s) map(tofrom : s)
    for (Index n = 0; n < count; ++n) s += f(n);
  } else {
    s = host_ordered_sums<1>(count, [&f](Index n, double(&acc)[1]) { acc[0] += f(n); })[0];
  }
  return s;
}

/// Maximum of f(n) over [0, count); f must return a double. NaN never wins a max, so kernels that
/// look for NaN return +inf for it.
template <class B, class F>
double reduce_max(B, Index count, F f) {
  double m = -1.0e300;
  if (count <= 0) return m;
  if constexpr (B::on_device) {
#pragma omp target teams distribute parallel for reduction(max : m) map(tofrom : m)
    for (Index n = 0; n < count; ++n) {
      const double v = f(n);
      m = v > m ? v : m;
    }
  } else {
#pragma omp parallel for schedule(static) reduction(max : m)
    for (Index n = 0; n < count; ++n) {
      const double v = f(n);
      m = v > m ? v : m;
    }
  }
  return m;
}

/// Six sums (a force and a moment), in double precision. f(n, out) adds into out[0..5].
struct Sum6 {
  double v[6] = {0, 0, 0, 0, 0, 0};
};
template <class F>
struct Sum6Component {  // one component of a Sum6 functor, as a scalar reduction
  F f;
  int c;
  double operator()(Index n) const {
    double o[6] = {0, 0, 0, 0, 0, 0};
    f(n, o);
    return o[c];
  }
};
template <class B, class F>
Sum6 reduce_sum6(B b, Index count, F f) {
  Sum6 out;
  if (count <= 0) return out;
  if constexpr (B::on_device) {
    // One reduction variable per loop: GCC 12's nvptx target turns two double reductions in one
    // loop into a 16-byte atomic compare-exchange that libgomp's nvptx runtime does not provide.
    for (int c = 0; c < 6; ++c) out.v[c] = reduce_sum(b, count, Sum6Component<F>{f, c});
  } else {
    const auto s = host_ordered_sums<6>(count, [&f](Index n, double(&acc)[6]) {
      double o[6] = {0, 0, 0, 0, 0, 0};  // one cell's links summed first, then added
      f(n, o);
      for (int c = 0; c < 6; ++c) acc[c] += o[c];
    });
    for (int c = 0; c < 6; ++c) out.v[c] = s[c];
  }
  return out;
}

/// Owning array in the memory space of backend B. Move-only. Host memory is 64-byte aligned.
template <class T, class B>
class Buffer {
 public:
  Buffer() = default;
  explicit Buffer(Index n) : n_(n) {
    if (n_ <= 0) return;
    const std::size_t bytes = std::size_t(n_) * sizeof(T);
    if constexpr (B::on_device) {
      ptr_ = static_cast<T*>(omp_target_alloc(bytes, omp_get_default_device()));
    } else {
      // 2 MiB alignment and transparent huge pages: a D3Q19 step walks 19+ population slabs at once,
      // and with 4 KiB pages the TLB misses cost more than the arithmetic.
      constexpr std::size_t kHuge = std::size_t(2) << 20;
      const bool huge = bytes >= kHuge;
      const std::size_t align = huge ? kHuge : 64;
      ptr_ = static_cast<T*>(std::aligned_alloc(align, (bytes + align - 1) / align * align));
      if (ptr_ && huge) madvise(ptr_, (bytes + align - 1) / align * align, MADV_HUGEPAGE);
    }
    if (!ptr_) throw std::bad_alloc();
  }
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  Buffer(Buffer&& o) noexcept : ptr_(std::exchange(o.ptr_, nullptr)), n_(std::exchange(o.n_, 0)) {}
  Buffer& operator=(Buffer&& o) noexcept {
    if (this != &o) {
      release();
      ptr_ = std::exchange(o.ptr_, nullptr);
      n_ = std::exchange(o.n_, 0);
    }
    return *this;
  }
  ~Buffer() { release(); }

  T* data() const { return ptr_; }
  Index size() const { return n_; }

  void copy_from_host(const T* src, Index count, Index offset = 0) {
    if (count <= 0) return;
    if constexpr (B::on_device) {
      omp_target_memcpy(ptr_, const_cast<T*>(src), std::size_t(count) * sizeof(T),
                        std::size_t(offset) * sizeof(T), 0, omp_get_default_device(),
                        omp_get_initial_device());
    } else {
      std::memcpy(ptr_ + offset, src, std::size_t(count) * sizeof(T));
    }
  }
  void copy_to_host(T* dst, Index count, Index offset = 0) const {
    if (count <= 0) return;
    if constexpr (B::on_device) {
      omp_target_memcpy(dst, ptr_, std::size_t(count) * sizeof(T), 0, std::size_t(offset) * sizeof(T),
                        omp_get_initial_device(), omp_get_default_device());
    } else {
      std::memcpy(dst, ptr_ + offset, std::size_t(count) * sizeof(T));
    }
  }

 private:
  void release() {
    if (!ptr_) return;
    if constexpr (B::on_device) {
      omp_target_free(ptr_, omp_get_default_device());
    } else {
      std::free(ptr_);
    }
    ptr_ = nullptr;
    n_ = 0;
  }
  T* ptr_ = nullptr;
  Index n_ = 0;
};

}  // namespace gyro::core
