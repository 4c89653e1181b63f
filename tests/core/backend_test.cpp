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
