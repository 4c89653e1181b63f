// tests/lbm/collision_test.cpp ↔ lbm/collision.hpp
#include "lbm/collision.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>

using namespace gyro::lbm;

template <class L>
class CollisionTest : public ::testing::Test {};
using Lattices = ::testing::Types<D3Q19, D3Q27>;
TYPED_TEST_SUITE(CollisionTest, Lattices);

namespace {

/// A cell away from equilibrium: shifted populations of a few per cent, as in a sheared flow.
template <class L>
void random_cell(unsigned seed, float (&fs)[L::Q]) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<float> d(-0.02f, 0.02f);
  for (int i = 0; i < L::Q; ++i) fs[i] = L::w(i) * d(gen) * 5.0f;
}

/// The shifted second-order equilibrium of population i in double: w (ρ (1 + 3 c·u + 4.5 (c·u)² −
/// 1.5 u²) − 1).
template <class L>
double textbook_feq(int i, double rho, const double (&u)[3]) {
  const double cu = L::cx(i) * u[0] + L::cy(i) * u[1] + L::cz(i) * u[2];
  const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  return L::w(i) * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * uu) - L::w(i);
}

/// The textbook BGK update with Guo forcing, in double [Guo02 eqs. 4, 20]:
/// f_i += ω (feq_i − f_i) + (1 − ω/2) w_i (3 (c_i − u)·F + 9 (c_i·u)(c_i·F)), u = (Σ c f + F/2)/ρ.
template <class L>
void textbook_bgk(const float (&fs)[L::Q], double omega, const double (&F)[3], double (&out)[L::Q]) {
  double rho = 1.0, j[3] = {0, 0, 0};
  for (int i = 0; i < L::Q; ++i) {
    rho += fs[i];
    j[0] += L::cx(i) * double(fs[i]), j[1] += L::cy(i) * double(fs[i]), j[2] += L::cz(i) * double(fs[i]);
  }
  double u[3];
  for (int a = 0; a < 3; ++a) u[a] = (j[a] + 0.5 * F[a]) / rho;
  const double uF = u[0] * F[0] + u[1] * F[1] + u[2] * F[2];
  for (int i = 0; i < L::Q; ++i) {
    const double cu = L::cx(i) * u[0] + L::cy(i) * u[1] + L::cz(i) * u[2];
    const double cF = L::cx(i) * F[0] + L::cy(i) * F[1] + L::cz(i) * F[2];
    const double feq = textbook_feq<L>(i, rho, u);
    out[i] =
        fs[i] + omega * (feq - fs[i]) + (1.0 - 0.5 * omega) * L::w(i) * (3.0 * (cF - uF) + 9.0 * cu * cF);
  }
}

}  // namespace

// BGK runs through the TRT pair loop with ω− = ω+ (CollisionParams::bgk): it must be the one-rate
// update of the textbook. Tolerance: float round-off on populations of order 0.05 (ε·0.05 ≈ 3e-9
// a rounding, a few dozen operations each: measured at most 4.6e-9), with a margin of ten.
TYPED_TEST(CollisionTest, BgkIsTheOneRateUpdateWithGuoForcing) {
  using L = TypeParam;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    float fs[L::Q];
    random_cell<L>(seed, fs);
    CollisionParams p;
    p.omega = 1.0f / 0.56f;  // τ = 0.56: ω− from Λ = 3/16 would differ from ω+ by a factor 3.6
    p.bgk = true;
    const double F[3] = {1e-4, -2e-4, 3e-5};
    double ref[L::Q];
    textbook_bgk<L>(fs, p.omega, F, ref);
    collide<L, false, true>(fs, p, float(F[0]), float(F[1]), float(F[2]));
    for (int i = 0; i < L::Q; ++i)
      EXPECT_NEAR(fs[i], ref[i], 5e-8) << "seed " << seed << ", population " << i;
  }
}

// TRT with Λ = (τ − ½)² has τ− = τ+ and is BGK [Gin08]: the TRT path itself, with the magic
// parameter chosen so, must give the one-rate update (same tolerance), and with Λ = 3/16 at
// τ = 0.56 it must not (the odd part then relaxes at another rate: 2.3e-3 and 2.6e-3 measured).
TYPED_TEST(CollisionTest, TrtWithEqualRatesIsBgkAndWithMagicLambdaIsNot) {
  using L = TypeParam;
  float fs[L::Q], fs_magic[L::Q];
  random_cell<L>(7, fs);
  for (int i = 0; i < L::Q; ++i) fs_magic[i] = fs[i];
  CollisionParams p;
  p.omega = 1.0f / 0.56f;
  p.trt_lambda = (0.56f - 0.5f) * (0.56f - 0.5f);
  const double F[3] = {0, 0, 0};
  double ref[L::Q];
  textbook_bgk<L>(fs, p.omega, F, ref);
  collide<L, false, false>(fs, p, 0, 0, 0);
  p.trt_lambda = 3.0f / 16.0f;
  collide<L, false, false>(fs_magic, p, 0, 0, 0);
  double most = 0;
  for (int i = 0; i < L::Q; ++i) {
    EXPECT_NEAR(fs[i], ref[i], 5e-8) << "population " << i;
    most = std::max(most, std::abs(fs_magic[i] - ref[i]));
  }
  EXPECT_GT(most, 1e-4);
}

namespace {

/// Post-collision populations relaxed by σ towards the sponge's target, as a second pass over the
/// Q populations in double (how the sponge worked until 2026-12-21): f'' = f' + σ (g − f'), g =
/// feq(ρ∞, u∞) or, keeping momentum, feq(ρ∞, j'/ρ∞) with j' = Σ c f'.
template <class L>
void relax_after(const float (&fs)[L::Q], double sigma, double rho_inf, const double (&u_inf)[3], bool keep,
                 double (&out)[L::Q]) {
  double u[3] = {u_inf[0], u_inf[1], u_inf[2]};
  if (keep) {
    double j[3] = {0, 0, 0};
    for (int i = 0; i < L::Q; ++i)
      j[0] += L::cx(i) * double(fs[i]), j[1] += L::cy(i) * double(fs[i]), j[2] += L::cz(i) * double(fs[i]);
    for (int a = 0; a < 3; ++a) u[a] = j[a] / rho_inf;
  }
  for (int i = 0; i < L::Q; ++i) out[i] = fs[i] + sigma * (textbook_feq<L>(i, rho_inf, u) - fs[i]);
}

}  // namespace

// The sponge is blended into the collision (Blend, O(1) per cell): collide with a blend must be the
// collision followed by the relaxation of every population towards the target (relax_after), for
// both targets, with the uniform force and with LES. Tolerance as above: float round-off on
// populations of order 0.05, a few dozen operations each, with a margin. With σ = 0 the blend must
// give the unblended collision's values, to a few roundings (1e-8: the ulp of 0.05 is 3.7e-9; the
// compiler may fuse the two versions' products into FMAs differently: measured up to 7e-10 in D3Q19
// and 1.5e-9 in D3Q27, an ulp of the terms of order 0.01 that make up a population).
TYPED_TEST(CollisionTest, SpongeBlendIsTheCollisionThenTheRelaxation) {
  using L = TypeParam;
  const double u_inf[3] = {0.03, 0.0, -0.01};
  const double rho_inf = 1.01;
  const BlendTarget target = BlendTarget::far_field(float(rho_inf), 0.03f, 0.0f, -0.01f);
  CollisionParams p;
  p.omega = 1.0f / 0.56f;
  p.les_k = 0.3f;
  const float F[3] = {1e-4f, -2e-4f, 3e-5f};
  for (unsigned seed = 1; seed <= 10; ++seed)
    for (bool keep : {false, true}) {
      float plain[L::Q], blended[L::Q], same[L::Q];
      random_cell<L>(seed, plain);
      std::copy(std::begin(plain), std::end(plain), blended);
      std::copy(std::begin(plain), std::end(plain), same);
      const float sigma = 0.25f;
      collide<L, true, true>(plain, p, F[0], F[1], F[2]);
      double ref[L::Q];
      relax_after<L>(plain, sigma, rho_inf, u_inf, keep, ref);
      if (keep) {
        collide<L, true, true, Blend::Momentum>(blended, p, F[0], F[1], F[2], sigma, target);
        collide<L, true, true, Blend::Momentum>(same, p, F[0], F[1], F[2], 0.0f, target);
      } else {
        collide<L, true, true, Blend::FarField>(blended, p, F[0], F[1], F[2], sigma, target);
        collide<L, true, true, Blend::FarField>(same, p, F[0], F[1], F[2], 0.0f, target);
      }
      for (int i = 0; i < L::Q; ++i) {
        EXPECT_NEAR(blended[i], ref[i], 5e-8) << "seed " << seed << ", keep " << keep << ", population " << i;
        EXPECT_NEAR(same[i], plain[i], 1e-8) << "seed " << seed << ", keep " << keep << ", population " << i;
      }
    }
}

// What each target keeps (exact in the algebra of the update; float round-off, 1e-7 of moments of
// order 0.05, allowed). Momentum (hover wakes): j' of the collision is unchanged while δρ' shrinks by
// 1 − σ towards δρ∞. Far field: the momentum moves to (1 − σ) j' + σ ρ∞ u∞, and a cell at rest in
// the far field's equilibrium (no force) stays there.
TYPED_TEST(CollisionTest, SpongeTargetsKeepWhatTheyShould) {
  using L = TypeParam;
  const BlendTarget target = BlendTarget::far_field(1.0f, 0.03f, 0.0f, -0.01f);
  CollisionParams p;
  p.omega = 1.0f / 0.6f;
  const float sigma = 0.25f;
  float f[L::Q];
  equilibrium<L>(0.02f, -0.04f, 0.05f, 0.02f, f);  // a cell at ρ = 1.02 with its own velocity
  for (int q = 0; q < L::Q; ++q) f[q] += 1e-3f * float((q % 3) - 1);  // and a stress part
  float plain[L::Q], kept[L::Q], far[L::Q];
  std::copy(std::begin(f), std::end(f), plain);
  std::copy(std::begin(f), std::end(f), kept);
  std::copy(std::begin(f), std::end(f), far);
  collide<L, false, false>(plain, p, 0, 0, 0);
  collide<L, false, false, Blend::Momentum>(kept, p, 0, 0, 0, sigma, target);
  collide<L, false, false, Blend::FarField>(far, p, 0, 0, 0, sigma, target);
  float d0, jx0, jy0, jz0, d, jx, jy, jz;
  moments<L>(plain, d0, jx0, jy0, jz0);
  moments<L>(kept, d, jx, jy, jz);
  EXPECT_NEAR(jx, jx0, 1e-7);
  EXPECT_NEAR(jy, jy0, 1e-7);
  EXPECT_NEAR(jz, jz0, 1e-7);
  EXPECT_NEAR(d, (1.0f - sigma) * d0, 1e-7);  // ρ∞ = 1: δρ∞ = 0
  moments<L>(far, d, jx, jy, jz);
  EXPECT_NEAR(jx, (1.0f - sigma) * jx0 + sigma * 0.03f, 1e-7);
  EXPECT_NEAR(jy, (1.0f - sigma) * jy0, 1e-7);
  EXPECT_NEAR(jz, (1.0f - sigma) * jz0 + sigma * -0.01f, 1e-7);

  float g[L::Q], g0[L::Q];
  equilibrium<L>(0.0f, 0.03f, 0.0f, -0.01f, g);
  std::copy(std::begin(g), std::end(g), g0);
  collide<L, false, false, Blend::FarField>(g, p, 0, 0, 0, sigma, target);
  for (int q = 0; q < L::Q; ++q) EXPECT_NEAR(g[q], g0[q], 1e-8) << "population " << q;
}
