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
// adds `by` to the cell's count: the lean functor 1, the full one 10
struct MarkCells {
  int* hits;
  Extent3 e;
  int by;
  void operator()(int i, int j, int k) const {
#pragma omp atomic
    hits[e.linear(i, j, k)] += by;
  }
  // the host's row blocks: a lane switched off counts 1000, so that the test sees where they reach
  void masked(int i, int j, int k, bool on) const {
#pragma omp atomic
    hits[e.linear(i, j, k)] += on ? by : 1000;
  }
};
// row (j, k) of a box [1, nx − 1) in x: skipped where j + k is a multiple of 3, else lean on [lo, hi)
// below; each row's end hook counts 100 on its cell i = 0 (outside the box), and its
// before_last_block hook counts on cell nx − 1 (outside the box too) what it finds done in the row:
// 1 if the last cell of the box is not, 2 more if the cell W below it is (each thread does whole rows,
// so the row's cells are not written while it reads them)
struct PlanRows {
  int* hits;
  Extent3 e;
  static int lo(int j, int k) { return 1 + 5 * j + k; }
  static int hi(int j, int k) { return 39 - 3 * k - j; }
  RowPlan begin(int j, int k) const { return {(j + k) % 3 == 0, lo(j, k), hi(j, k)}; }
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

// The row plan: every cell of a row that is not skipped is done once, by the lean functor on the
// plan's range and by the full one elsewhere on the host, by the full one everywhere on a device
// (the plan only saves work). A skipped row's cells get nothing on the host; the row hooks run once
// on every row, before_last_block when the row's last cell is not done yet, and on the host (for a
// row that is not skipped) when every cell more than a block below it is.
TYPED_TEST(BackendTest, RowPlanSplitsEachRowBetweenTheLeanAndTheFullFunctor) {
  const Extent3 e{40, 5, 3};
  Buffer<int, TypeParam> hits(e.cells());
  std::vector<int> zero(std::size_t(e.cells()), 0), host(std::size_t(e.cells()));
  hits.copy_from_host(zero.data(), e.cells());
  const Box3 box{{1, 0, 0}, {39, 5, 3}};
  for_each_cell_with_row_ends(TypeParam{}, box, MarkCells{hits.data(), e, 1}, MarkCells{hits.data(), e, 10},
                              PlanRows{hits.data(), e});
  hits.copy_to_host(host.data(), e.cells());
  int lean_rows = 0;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 5; ++j) {
      const int at0 = host[std::size_t(e.linear(0, j, k))];
      EXPECT_EQ(at0, 100) << "row hook, row " << j << " " << k;
      const bool skip = !TypeParam::on_device && (j + k) % 3 == 0;
      int first = -1, last = -1, lean = 0;
      for (int i = 1; i < 39; ++i) {
        const int h = host[std::size_t(e.linear(i, j, k))];
        if (skip) {
          EXPECT_EQ(h, 0) << i << " " << j << " " << k;
          continue;
        }
        // lanes switched off (1000 each) may fall anywhere in the row's box, and only on the host
        const int done = h % 1000;
        EXPECT_TRUE(done == 1 || done == 10) << "done once: " << h << " at " << i << " " << j << " " << k;
        if (TypeParam::on_device) {
          EXPECT_LT(h, 1000);
        }
        if (done == 1) {
          if (first < 0) first = i;
          last = i, ++lean;
        }
      }
      const bool below_done = !TypeParam::on_device && !skip;
      EXPECT_EQ(host[std::size_t(e.linear(39, j, k))], 1 + (below_done ? 2 : 0))
          << "before_last_block, row " << j << " " << k;
      if (skip || lean == 0) continue;
      ++lean_rows;
      EXPECT_FALSE(TypeParam::on_device);
      EXPECT_EQ(lean, last - first + 1) << "one stretch, row " << j << " " << k;
      // the host widens the plan's full stretches to whole blocks counted from the row's ends, so
      // that they add no block to the row: the lean stretch keeps the plan's whole blocks only
      constexpr int W = kHostVectorCells;
      const int wlo = 1 + (PlanRows::lo(j, k) - 1 + W - 1) / W * W;
      const int whi = 39 - (39 - PlanRows::hi(j, k) + W - 1) / W * W;
      EXPECT_EQ(first, wlo) << "row " << j << " " << k;
      EXPECT_EQ(last, whi - 1) << "row " << j << " " << k;
    }
  if (!TypeParam::on_device) {
    // the 15 rows less the 5 skipped ones, less row (3, 2), whose plan [18, 30) holds no whole
    // block once its full stretches are widened: the full functor takes it whole
    EXPECT_EQ(lean_rows, 9);
  }
}

namespace {
// A row-end functor with rows(j, k, n), which the host calls in place of the per-row operator: each
// row's end counts 100 on its cell i = 0 (outside the box) by either path, 10000 more if a cell of
// the row's box was not done by then; rows() also counts 1 on cell nx − 1, and 1000 there if it was
// handed more than a vector's worth of rows
struct BatchRows {
  int* hits;
  Extent3 e;
  RowPlan begin(int, int) const { return {false, 1, e.nx - 1}; }
  void before_last_block(int, int) const {}
  static bool batched(int j, int k) { return (j + k) % 4 != 1; }  // the others row by row
  void end_of(int j, int k) const {
    int missing = 0;
    for (int i = 1; i < e.nx - 1; ++i) {
      int h;
#pragma omp atomic read
      h = hits[e.linear(i, j, k)];
      missing += h % 1000 == 1 ? 0 : 1;
    }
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
  for_each_cell_with_row_ends(TypeParam{}, box, MarkCells{hits.data(), e, 1}, BatchRows{hits.data(), e});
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
// counts per cell of a row: calls of the plain operator, lanes switched on, lanes switched off
struct Lanes {
  int* plain;
  int* on;
  int* off;
  void operator()(int i, int, int) const { ++plain[i]; }
  void masked(int i, int, int, bool lane_on) const { ++(lane_on ? on : off)[i]; }
};
// The hook of a stretch: counts its calls and what was done when it ran (cells by the plain call or
// a lane switched on).
struct SeeDone {
  const int* plain;
  const int* on;
  int* calls;
  int* done_below;  // the cells of [lo, hi − W) done
  int* last_done;   // 1 if cell hi − 1 was done
  int lo, hi;
  void operator()() const {
    ++*calls;
    for (int i = lo; i < hi - kHostVectorCells; ++i) *done_below += plain[i] + on[i];
    if (hi > lo) *last_done = plain[hi - 1] + on[hi - 1];
  }
};
}  // namespace

// The host's row blocks (detail::row_in_blocks) for every stretch [lo, hi) of rows [a0, a1) of 1 to
// 20 cells: each cell of the stretch done once and no lane outside the row; where the row holds a
// block, the cells by the plain call but those of the last block, which one masked block of exactly
// W lanes does (so that the compiler can run it as one vector); the hook once, when the stretch's
// last cell is not done and every cell more than a block below it is.
TEST(RowBlocks, EachCellOfTheStretchOnceAndNoLaneOutsideTheRow) {
  constexpr int W = kHostVectorCells, a0 = 3, n = 30;
  for (int a1 = a0 + 1; a1 <= a0 + 20; ++a1)
    for (int lo = a0; lo <= a1; ++lo)
      for (int hi = lo; hi <= a1; ++hi) {
        std::vector<int> plain(n, 0), on(n, 0), off(n, 0);
        int calls = 0, done_below = 0, last_done = 0;
        const SeeDone hook{plain.data(), on.data(), &calls, &done_below, &last_done, lo, hi};
        detail::row_in_blocks(Lanes{plain.data(), on.data(), off.data()}, lo, hi, a0, a1, 0, 0, hook);
        EXPECT_EQ(calls, 1);
        EXPECT_EQ(last_done, 0) << "[" << lo << ", " << hi << ")";
        if (a1 - a0 >= W) {
          EXPECT_EQ(done_below, hi - W > lo ? hi - W - lo : 0) << "[" << lo << ", " << hi << ")";
        }
        int lanes = 0, plain_calls = 0;
        for (int i = 0; i < n; ++i) {
          const bool in = i >= lo && i < hi, in_row = i >= a0 && i < a1;
          EXPECT_EQ(plain[i] + on[i], in ? 1 : 0) << "cell " << i << " of [" << lo << ", " << hi << ")";
          if (!in_row) {
            EXPECT_EQ(off[i], 0) << "lane off the row [" << a0 << ", " << a1 << ") at " << i;
          }
          lanes += on[i] + off[i], plain_calls += plain[i];
        }
        if (a1 - a0 >= W && hi > lo) {
          const int rest = (hi - lo - 1) % W + 1;  // 1 to W cells for the last block
          EXPECT_EQ(plain_calls, hi - lo - rest) << "[" << lo << ", " << hi << ")";
          EXPECT_EQ(lanes, W) << "[" << lo << ", " << hi << ")";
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
