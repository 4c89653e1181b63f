// tests/core/backend_test.cpp ↔ core/backend.hpp: every launch covers its range exactly once and
// reductions are right, on the host and (offload builds) on the device.
#include "core/backend.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace gyro::core;

namespace {
struct CountCells {
  int* hits;
  Extent3 e;
  void operator()(int i, int j, int k) const {
#pragma omp atomic
    hits[e.linear(i, j, k)] += 1;
  }
};
// adds 1 to the cell's count
struct MarkCells {
  int* hits;
  Extent3 e;
  void operator()(int i, int j, int k) const {
#pragma omp atomic
    hits[e.linear(i, j, k)] += 1;
  }
  // the host's row blocks: a lane switched off counts 1000, so that the test sees where they reach
  void masked(int i, int j, int k, bool on) const {
#pragma omp atomic
    hits[e.linear(i, j, k)] += on ? 1 : 1000;
  }
};
// row (j, k) of a box [1, nx − 1) in x: begin says it did the row where j + k is a multiple of 3;
// each row's end hook counts 100 on its cell i = 0 (outside the box), and its before_last_block
// hook counts on cell nx − 1 (outside the box too) what it finds done in the row: 1 if the last cell
// of the box is not, 2 more if the cell W below it is (each thread does whole rows, so the row's
// cells are not written while it reads them)
struct SkipRows {
  int* hits;
  Extent3 e;
  static bool skipped(int j, int k) { return (j + k) % 3 == 0; }
  bool begin(int j, int k) const { return skipped(j, k); }
  void before_last_block(int j, int k) const {
    int last, below;
#pragma omp atomic read
    last = hits[e.linear(e.nx - 2, j, k)];
#pragma omp atomic read
    below = hits[e.linear(e.nx - 2 - kHostVectorCells, j, k)];
#pragma omp atomic
    hits[e.linear(e.nx - 1, j, k)] += (last % 1000 == 0 ? 1 : 0) + (below % 1000 != 0 ? 2 : 0);
  }
  void operator()(int j, int k) const {
#pragma omp atomic
    hits[e.linear(0, j, k)] += 100;
  }
};
struct Square {
  double operator()(Index n) const { return double(n) * double(n); }
};
struct Fill {
  float* p;
  void operator()(Index n) const { p[n] = float(n % 97); }
};
struct Read {
  const float* p;
  double operator()(Index n) const { return p[n]; }
};
}  // namespace

template <class B>
class BackendTest : public ::testing::Test {};
#if defined(GYRO_OFFLOAD)
using Backends = ::testing::Types<Host, Device>;
#else
using Backends = ::testing::Types<Host>;
#endif
TYPED_TEST_SUITE(BackendTest, Backends);

TYPED_TEST(BackendTest, ForEachCellVisitsEachCellOfTheBoxOnce) {
  const Extent3 e{7, 5, 3};
  Buffer<int, TypeParam> hits(e.cells());
  std::vector<int> zero(std::size_t(e.cells()), 0), host(std::size_t(e.cells()));
  hits.copy_from_host(zero.data(), e.cells());
  const Box3 box{{1, 0, 1}, {6, 5, 3}};
  for_each_cell(TypeParam{}, box, CountCells{hits.data(), e});
  hits.copy_to_host(host.data(), e.cells());
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 7; ++i) {
        const bool inside = i >= 1 && i < 6 && k >= 1;
        EXPECT_EQ(host[std::size_t(e.linear(i, j, k))], inside ? 1 : 0) << i << " " << j << " " << k;
      }
}

// The row-end pass: every cell of a row whose begin() did not say "done" is done once, on the host
// and on a device; a row begin() did gets nothing on the host (a device runs every cell: skipping
// only saves work); the row hooks run once on every row, before_last_block when the row's last cell
// is not done yet, and on the host (for a row not skipped) when every cell more than a block below
// it is. 38 cells a row: four whole blocks and a last one masked to its 6 cells not yet done.
TYPED_TEST(BackendTest, RowEndsPassDoesEachRowOnceAndSkipsTheRowsBeginDid) {
  const Extent3 e{40, 5, 3};
  Buffer<int, TypeParam> hits(e.cells());
  std::vector<int> zero(std::size_t(e.cells()), 0), host(std::size_t(e.cells()));
  hits.copy_from_host(zero.data(), e.cells());
  const Box3 box{{1, 0, 0}, {39, 5, 3}};
  for_each_cell_with_row_ends(TypeParam{}, box, MarkCells{hits.data(), e}, SkipRows{hits.data(), e});
  hits.copy_to_host(host.data(), e.cells());
  int masked_lanes = 0;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 5; ++j) {
      EXPECT_EQ(host[std::size_t(e.linear(0, j, k))], 100) << "row hook, row " << j << " " << k;
      const bool skip = !TypeParam::on_device && SkipRows::skipped(j, k);
      for (int i = 1; i < 39; ++i) {
        const int h = host[std::size_t(e.linear(i, j, k))];
        masked_lanes += h / 1000;
        EXPECT_EQ(h % 1000, skip ? 0 : 1) << "done once: " << h << " at " << i << " " << j << " " << k;
        if (skip || TypeParam::on_device) {
          EXPECT_LT(h, 1000) << "no masked lanes here, " << i << " " << j << " " << k;
        }
      }
      const bool below_done = !TypeParam::on_device && !skip;
      EXPECT_EQ(host[std::size_t(e.linear(39, j, k))], 1 + (below_done ? 2 : 0))
          << "before_last_block, row " << j << " " << k;
    }
  if (!TypeParam::on_device) {
    // the last block [31, 39) of each of the 10 rows not skipped has its 2 cells below 33 off
    EXPECT_EQ(masked_lanes, 10 * 2);
  }
}

namespace {
// How many cells of row (j, k)'s box [1, nx − 1) MarkCells has not done exactly once by now.
int cells_not_done(const int* hits, Extent3 e, int j, int k) {
  int missing = 0;
  for (int i = 1; i < e.nx - 1; ++i) {
    int h;
#pragma omp atomic read
    h = hits[e.linear(i, j, k)];
    missing += h % 1000 == 1 ? 0 : 1;
  }
  return missing;
}

// A row-end functor with rows(j, k, n), which the host calls in place of the per-row operator: each
// row's end counts 100 on its cell i = 0 (outside the box) by either path, 10000 more if a cell of
// the row's box was not done by then; rows() also counts 1 on cell nx − 1, and 1000 there if it was
// handed more than a vector's worth of rows
struct BatchRows {
  int* hits;
  Extent3 e;
  static bool begin(int, int) { return false; }
  void before_last_block(int, int) const {}
  static bool batched(int j, int k) { return (j + k) % 4 != 1; }  // the others row by row
  void end_of(int j, int k) const {
    const int missing = cells_not_done(hits, e, j, k);
#pragma omp atomic
    hits[e.linear(0, j, k)] += 100 + (missing > 0 ? 10000 : 0);
  }
  void operator()(int j, int k) const { end_of(j, k); }
  void rows(int j, int k, int n) const {
    for (int r = 0; r < n; ++r) {
      end_of(j + r, k);
#pragma omp atomic
      hits[e.linear(e.nx - 1, j + r, k)] += 1 + (n > kHostVectorCells ? 1000 : 0);
    }
  }
};
}  // namespace

// Rows finished in batches (a row-end functor with rows()): on the host every row's end runs once,
// after all the row's cells, through rows() with at most a vector's worth of rows where batched()
// says so and through the per-row operator elsewhere; on a device through the per-row operator.
// 11 rows a plane and chunks of 16 rows a thread: batches break at planes, at the threads' shares
// and at the rows not batched.
TYPED_TEST(BackendTest, RowBatchesFinishEachRowOnceAfterItsCells) {
  const Extent3 e{20, 11, 3};
  Buffer<int, TypeParam> hits(e.cells());
  std::vector<int> zero(std::size_t(e.cells()), 0), host(std::size_t(e.cells()));
  hits.copy_from_host(zero.data(), e.cells());
  const Box3 box{{1, 0, 0}, {19, 11, 3}};
  for_each_cell_with_row_ends(TypeParam{}, box, MarkCells{hits.data(), e}, BatchRows{hits.data(), e});
  hits.copy_to_host(host.data(), e.cells());
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 11; ++j) {
      EXPECT_EQ(host[std::size_t(e.linear(0, j, k))], 100)
          << "row end once, after its cells: " << j << " " << k;
      const bool by_rows = !TypeParam::on_device && BatchRows::batched(j, k);
      EXPECT_EQ(host[std::size_t(e.linear(19, j, k))], by_rows ? 1 : 0) << "by rows(): " << j << " " << k;
    }
}

namespace {
// A row-end functor with after_row(j, k), the host's hook right after each row's cells: it counts 1
// on the row's cell i = 0 (outside the box), 1000 more if a cell of the row's box was not done by
// then, 100000 more if the row's end (operator() or rows(), which count 100 on cell nx − 1) had run
// already; begin skips the rows where j + k is a multiple of 3, which still get the hook
struct AfterRows {
  int* hits;
  Extent3 e;
  static bool begin(int j, int k) { return (j + k) % 3 == 0; }
  void before_last_block(int, int) const {}
  static bool batched(int j, int k) { return (j + k) % 4 != 1; }
  void after_row(int j, int k) const {
    const int missing = begin(j, k) ? 0 : cells_not_done(hits, e, j, k);
    int ended;
#pragma omp atomic read
    ended = hits[e.linear(e.nx - 1, j, k)];
#pragma omp atomic
    hits[e.linear(0, j, k)] += 1 + (missing > 0 ? 1000 : 0) + (ended > 0 ? 100000 : 0);
  }
  void end(int j, int k) const {
#pragma omp atomic
    hits[e.linear(e.nx - 1, j, k)] += 100;
  }
  void operator()(int j, int k) const { end(j, k); }
  void rows(int j, int k, int n) const {
    for (int r = 0; r < n; ++r) end(j + r, k);
  }
};
}  // namespace

// The host's hook after each row (detail::HasAfterRow): once on every row, skipped by begin or not,
// after all the row's cells and before the row's end (per row or in a batch); a device never calls
// it. 11 rows a plane, as above. Faults planted in the backend were caught: the hook before the
// row's cells (1001 on a row), after the row's end (100001).
TYPED_TEST(BackendTest, AfterRowHookRunsOnceOnEveryRowAfterItsCellsAndBeforeItsEnd) {
  const Extent3 e{20, 11, 3};
  Buffer<int, TypeParam> hits(e.cells());
  std::vector<int> zero(std::size_t(e.cells()), 0), host(std::size_t(e.cells()));
  hits.copy_from_host(zero.data(), e.cells());
  const Box3 box{{1, 0, 0}, {19, 11, 3}};
  for_each_cell_with_row_ends(TypeParam{}, box, MarkCells{hits.data(), e}, AfterRows{hits.data(), e});
  hits.copy_to_host(host.data(), e.cells());
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 11; ++j) {
      EXPECT_EQ(host[std::size_t(e.linear(0, j, k))], TypeParam::on_device ? 0 : 1)
          << "the hook once, after the row's cells, before its end: " << j << " " << k;
      EXPECT_EQ(host[std::size_t(e.linear(19, j, k))], 100) << "the row's end once: " << j << " " << k;
    }
}

namespace {
// counts per cell of a row: calls of the plain operator, lanes switched on, lanes switched off
struct Lanes {
  int* plain;
  int* on;
  int* off;
  void operator()(int i, int, int) const { ++plain[i]; }
  void masked(int i, int, int, bool lane_on) const { ++(lane_on ? on : off)[i]; }
};
// The hook of a row: counts its calls and what was done when it ran (cells by the plain call or a
// lane switched on).
struct SeeDone {
  const int* plain;
  const int* on;
  int* calls;
  int* done_below;  // the cells of [i0, i1 − W) done
  int* last_done;   // 1 if cell i1 − 1 was done
  int i0, i1;
  void operator()() const {
    ++*calls;
    for (int i = i0; i < i1 - kHostVectorCells; ++i) *done_below += plain[i] + on[i];
    *last_done = plain[i1 - 1] + on[i1 - 1];
  }
};
}  // namespace

// The host's row blocks (detail::row_in_blocks) for rows [i0, i1) of 1 to 30 cells: each cell of the
// row done once and no lane outside it; where the row holds a block, the cells by the plain call but
// those of the last block, which one masked block of exactly W lanes does (so that the compiler can
// run it as one vector); the hook once, when the row's last cell is not done and every cell more
// than a block below it is.
TEST(RowBlocks, EachCellOfTheRowOnceAndNoLaneOutsideIt) {
  constexpr int W = kHostVectorCells, i0 = 3, n = 40;
  for (int i1 = i0 + 1; i1 <= i0 + 30; ++i1) {
    std::vector<int> plain(n, 0), on(n, 0), off(n, 0);
    int calls = 0, done_below = 0, last_done = 0;
    const SeeDone hook{plain.data(), on.data(), &calls, &done_below, &last_done, i0, i1};
    detail::row_in_blocks(Lanes{plain.data(), on.data(), off.data()}, i0, i1, 0, 0, hook);
    EXPECT_EQ(calls, 1);
    EXPECT_EQ(last_done, 0) << "[" << i0 << ", " << i1 << ")";
    if (i1 - i0 >= W) {
      EXPECT_EQ(done_below, i1 - W - i0) << "[" << i0 << ", " << i1 << ")";
    }
    int lanes = 0, plain_calls = 0;
    for (int i = 0; i < n; ++i) {
      const bool in = i >= i0 && i < i1;
      EXPECT_EQ(plain[i] + on[i], in ? 1 : 0) << "cell " << i << " of [" << i0 << ", " << i1 << ")";
      if (!in) {
        EXPECT_EQ(off[i], 0) << "lane off the row [" << i0 << ", " << i1 << ") at " << i;
      }
      lanes += on[i] + off[i], plain_calls += plain[i];
    }
    if (i1 - i0 >= W) {
      const int rest = (i1 - i0 - 1) % W + 1;  // 1 to W cells for the last block
      EXPECT_EQ(plain_calls, i1 - i0 - rest) << "[" << i0 << ", " << i1 << ")";
      EXPECT_EQ(lanes, W) << "[" << i0 << ", " << i1 << ")";
    } else {
      EXPECT_EQ(lanes, 0) << "a row shorter than a block takes the plain loop";
    }
  }
}

TYPED_TEST(BackendTest, ReductionsMatchClosedForms) {
  const Index n = 1000;
  // Σ n² for n < N = (N−1)N(2N−1)/6
  EXPECT_DOUBLE_EQ(reduce_sum(TypeParam{}, n, Square{}), 999.0 * 1000.0 * 1999.0 / 6.0);
  EXPECT_DOUBLE_EQ(reduce_max(TypeParam{}, n, Square{}), 999.0 * 999.0);
  Buffer<float, TypeParam> b(n);
  for_each_index(TypeParam{}, n, Fill{b.data()});
  double expect = 0;
  for (Index m = 0; m < n; ++m) expect += double(m % 97);
  EXPECT_DOUBLE_EQ(reduce_sum(TypeParam{}, n, Read{b.data()}), expect);
  std::vector<float> host(n);
  b.copy_to_host(host.data(), n);
  EXPECT_EQ(host[500], float(500 % 97));
}

namespace {
/// Terms spread over 30 orders of magnitude with both signs: every change of summation order changes
/// the rounded sum.
struct Wild {
  double operator()(Index n) const {
    const double m = std::sin(0.37 * double(n)) * std::pow(10.0, double(n % 31) - 15.0);
    return n % 3 == 0 ? -m : m;
  }
};
}  // namespace

TEST(HostReductions, FixedOrderGivesTheSameBitsEveryRun) {
  // issue 9 (determinism): the host sum is Σ_t (Σ_{n ∈ chunk t} f(n)), chunks [N t/T, N (t+1)/T) —
  // rebuilt here serially, it must agree to the bit, on every repetition, for 1 to 5 threads
  const Index n = 100003;
  const int saved = omp_get_max_threads();
  for (int threads = 1; threads <= 5; ++threads) {
    omp_set_num_threads(threads);
    double expect = 0;
    for (int t = 0; t < threads; ++t) {
      double part = 0;
      for (Index m = n * t / threads; m < n * (t + 1) / threads; ++m) part += Wild{}(m);
      expect += part;
    }
    for (int rep = 0; rep < 20; ++rep) {
      const double s = reduce_sum(Host{}, n, Wild{});
      ASSERT_EQ(s, expect) << threads << " threads, repetition " << rep;  // bit-identical
    }
    const Sum6 s6 = reduce_sum6(Host{}, n, [](Index m, double(&o)[6]) {
      for (int c = 0; c < 6; ++c) o[c] += Wild{}(m + c);
    });
    double e0 = 0;
    for (int t = 0; t < threads; ++t) {
      double part = 0;
      for (Index m = n * t / threads; m < n * (t + 1) / threads; ++m) part += Wild{}(m);
      e0 += part;
    }
    EXPECT_EQ(s6.v[0], e0);
  }
  omp_set_num_threads(saved);
}
