// tests/core/backend_test.cpp ↔ core/backend.hpp: every launch covers its range exactly once and
// reductions are right, on the host and (offload builds) on the device.
#include "core/backend.hpp"

#include <gtest/gtest.h>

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
