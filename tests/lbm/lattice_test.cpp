// tests/lbm/lattice_test.cpp ↔ lbm/lattice.hpp
#include "lbm/lattice.hpp"

#include <gtest/gtest.h>

using namespace gyro::lbm;

template <class L>
class LatticeTest : public ::testing::Test {};
using Lattices = ::testing::Types<D3Q19, D3Q27>;
TYPED_TEST_SUITE(LatticeTest, Lattices);

TYPED_TEST(LatticeTest, MomentsOfTheWeightsAreIsotropic) {
  using L = TypeParam;
  double s0 = 0, sxx = 0, syy = 0, szz = 0, sxy = 0, sxxyy = 0, sxxxx = 0;
  for (int i = 0; i < L::Q; ++i) {
    const double w = L::w(i), x = L::cx(i), y = L::cy(i), z = L::cz(i);
    s0 += w, sxx += w * x * x, syy += w * y * y, szz += w * z * z, sxy += w * x * y;
    sxxyy += w * x * x * y * y, sxxxx += w * x * x * x * x;
  }
  EXPECT_NEAR(s0, 1.0, 1e-7);
  EXPECT_NEAR(sxx, 1.0 / 3, 1e-7);  // c_s² = 1/3
  EXPECT_NEAR(syy, 1.0 / 3, 1e-7);
  EXPECT_NEAR(szz, 1.0 / 3, 1e-7);
  EXPECT_NEAR(sxy, 0.0, 1e-7);
  EXPECT_NEAR(sxxyy, 1.0 / 9, 1e-7);  // fourth-order isotropy: Σw c_x⁴ = 3 Σw c_x² c_y² = 1/3
  EXPECT_NEAR(sxxxx, 1.0 / 3, 1e-7);
}

TYPED_TEST(LatticeTest, DirectionsComeInOppositePairsAndAreDistinct) {
  using L = TypeParam;
  for (int i = 1; i < L::Q; i += 2) {
    EXPECT_EQ(L::cx(i), -L::cx(i + 1));
    EXPECT_EQ(L::cy(i), -L::cy(i + 1));
    EXPECT_EQ(L::cz(i), -L::cz(i + 1));
  }
  for (int a = 0; a < L::Q; ++a)
    for (int b = a + 1; b < L::Q; ++b)
      EXPECT_FALSE(L::cx(a) == L::cx(b) && L::cy(a) == L::cy(b) && L::cz(a) == L::cz(b)) << a << " " << b;
}
