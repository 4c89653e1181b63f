// tests/lbm/streaming_test.cpp ↔ lbm/streaming.hpp, lbm/kernels.hpp, lbm/collision.hpp
// Conservation laws and fixed points of the in-place (esoteric pull) step, on every lattice,
// collision operator and backend.
#include <gtest/gtest.h>

#include "lbm/solver.hpp"
#include "test_support.hpp"

using namespace gyro;
using namespace gyro::lbm;

template <class L, CollisionKind C, bool Les>
struct Variant {
  using Lattice = L;
  static constexpr CollisionKind collision = C;
  static constexpr bool les = Les;
};

template <class V>
class StepTest : public ::testing::Test {
 protected:
  SolverConfig config(core::Extent3 e) const {
    SolverConfig c;
    c.extent = e;
    c.tau = 0.56;
    c.collision = V::collision;
    c.smagorinsky_c = V::les ? 0.17 : 0.0;
    return c;
  }
};
using Variants = ::testing::Types<Variant<D3Q19, CollisionKind::Bgk, false>, Variant<D3Q19, CollisionKind::Trt, false>,
                                  Variant<D3Q19, CollisionKind::Trt, true>, Variant<D3Q27, CollisionKind::Bgk, true>,
                                  Variant<D3Q27, CollisionKind::Trt, false>>;
TYPED_TEST_SUITE(StepTest, Variants);

// Collision conserves mass and momentum; streaming only moves populations. In a periodic box the
// totals are invariant; float32 round-off over 12³ cells and 200 steps stays far below 1e-6.
TYPED_TEST(StepTest, PeriodicBoxConservesMassAndMomentum) {
  Solver<typename TypeParam::Lattice> s(this->config({12, 10, 9}));
  s.initialize(test::random_field(0.05, 7));
  const auto t0 = test::totals(s);
  s.run(200);
  const auto t1 = test::totals(s);
  EXPECT_NEAR(t1[0] / t0[0], 1.0, 1e-6);
  for (int a = 1; a < 4; ++a) EXPECT_NEAR(t1[a], t0[a], 1e-6 * t0[0]) << "momentum component " << a;
}

// A uniform flow is the equilibrium; the step maps it to itself (up to float round-off).
TYPED_TEST(StepTest, UniformFlowIsAFixedPoint) {
  Solver<typename TypeParam::Lattice> s(this->config({8, 6, 5}));
  s.initialize_uniform(1.0, {0.1, -0.03, 0.02});
  s.run(50);
  for (const auto& m : s.macroscopic_field()) {
    EXPECT_NEAR(m.ux, 0.1, 1e-6);
    EXPECT_NEAR(m.uy, -0.03, 1e-6);
    EXPECT_NEAR(m.uz, 0.02, 1e-6);
    EXPECT_NEAR(m.rho, 1.0, 1e-6);
  }
}

// The vectorized bulk path and the general special-cell path compute the same step: run the same
// random field once normally and once with every cell forced through the general path (a zero
// sparse force on every cell sets its forced bit). The two must agree to float round-off.
TYPED_TEST(StepTest, BulkAndGeneralPathsAgree) {
  using L = typename TypeParam::Lattice;
  Solver<L> a(this->config({10, 9, 8})), b(this->config({10, 9, 8}));
  a.initialize(test::random_field(0.05, 3));
  b.initialize(test::random_field(0.05, 3));
  std::vector<core::Index> all;
  for (core::Index n = 0; n < b.grid().n_cells; ++n) all.push_back(n);
  b.set_sparse_forces(all, std::vector<std::array<float, 3>>(all.size(), {0.f, 0.f, 0.f}));
  a.run(21);
  b.run(21);
  const auto fa = a.populations_host(), fb = b.populations_host();
  double worst = 0;
  for (std::size_t q = 0; q < fa.size(); ++q) worst = std::max(worst, double(std::abs(fa[q] - fb[q])));
  EXPECT_LT(worst, 1e-6);
}
