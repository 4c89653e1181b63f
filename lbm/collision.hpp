#pragma once
/// lbm/collision.hpp — the per-cell collision: BGK or TRT, Smagorinsky–Lilly LES, Guo forcing.
/// Populations are shifted by their weights, fs_i = f_i − w_i, so float32 keeps the small deviations
/// from rest (FluidX3D habit; Lehmann et al. 2022).
///
/// References:
///  [Guo02] Guo, Zheng & Shi, Phys. Rev. E 65, 046308 (2002): forcing term and velocity shift.
///  [Gin08] Ginzburg, Verhaeghe & d'Humières, Commun. Comput. Phys. 3 (2008): TRT, magic Λ.
///  [Hou96] Hou, Sterling, Chen & Doolen, Fields Inst. Commun. 6 (1996): LBM Smagorinsky,
///          τ = ½(τ0 + sqrt(τ0² + 18√2 C_s² |Π_neq| / ρ)) in lattice units (Δ = 1).
#include <cmath>

#include "core/pragma.hpp"
#include "core/select.hpp"
#include "lbm/lattice.hpp"

namespace gyro::lbm {

/// Everything the collision needs, in lattice units; trivially copyable into kernels.
struct CollisionParams {
  float omega = 1.0f;               // 1/τ0, molecular viscosity ν = (τ0 − ½)/3
  float trt_lambda = 3.0f / 16.0f;  // Λ = (τ+ − ½)(τ− − ½); 3/16 puts half-way walls mid-link
  bool bgk = false;                 // BGK: ω− = ω+ (one rate), Λ unused
  float les_k = 0.0f;               // 18√2 C_s², 0 without LES
  float force[3] = {0, 0, 0};       // uniform force density (frame acceleration, gravity-like drives)
};

/// c · v for a lattice direction c with components in {−1, 0, 1}. After the population loops are
/// unrolled the components are constants and the branches fold away, leaving only the additions
/// that matter: a product by 0.0f is not removable in IEEE arithmetic (NaN, signed zero), so writing
/// cx * ux would cost a multiply and an add per zero component (about a third of the kernel's flops).
inline float cdot(int cx, int cy, int cz, float x, float y, float z) {
  float r = 0.0f;
  bool has = false;
  const int c[3] = {cx, cy, cz};
  const float v[3] = {x, y, z};
  for (int a = 0; a < 3; ++a) {
    if (c[a] == 0) continue;
    const float t = c[a] > 0 ? v[a] : -v[a];
    r = has ? r + t : t;
    has = true;
  }
  return r;
}
/// acc += c v for c in {−1, 0, 1}, folded the same way.
inline void accumulate(float& acc, int c, float v) {
  if (c > 0) acc += v;
  if (c < 0) acc -= v;
}

/// Density deviation and momentum of shifted populations.
template <class L>
inline void moments(const float (&fs)[L::Q], float& drho, float& jx, float& jy, float& jz) {
  drho = 0.f, jx = 0.f, jy = 0.f, jz = 0.f;
  GYRO_UNROLL
  for (int i = 0; i < L::Q; ++i) {
    drho += fs[i];
    accumulate(jx, L::cx(i), fs[i]);
    accumulate(jy, L::cy(i), fs[i]);
    accumulate(jz, L::cz(i), fs[i]);
  }
}

/// Shifted second-order equilibrium of population i: feq_i − w_i = w_i (δρ + ρ(3 c·u + 4.5 (c·u)² −
/// 1.5 u²)), u2 = 1.5 u² given. One population at a time, for a kernel that must not hold a second
/// array of Q values (it would spill the vector registers, see collide).
template <class L>
inline float equilibrium_at(int i, float drho, float ux, float uy, float uz, float u2) {
  const float cu = cdot(L::cx(i), L::cy(i), L::cz(i), ux, uy, uz);
  return L::w(i) * (drho + (1.0f + drho) * (3.0f * cu + 4.5f * cu * cu - u2));
}

/// All Q of them.
template <class L>
inline void equilibrium(float drho, float ux, float uy, float uz, float (&feq)[L::Q]) {
  const float u2 = 1.5f * (ux * ux + uy * uy + uz * uz);
  GYRO_UNROLL
  for (int i = 0; i < L::Q; ++i) feq[i] = equilibrium_at<L>(i, drho, ux, uy, uz, u2);
}

/// What the collision blends in at rate σ after relaxing the cell (the sponge layer, kernels.hpp
/// Sponge): nothing; the far field's equilibrium feq(ρ∞, u∞); or feq(ρ∞, j'/ρ∞), j' the cell's own
/// post-collision momentum, which damps the density and the non-equilibrium part and keeps j'.
enum class Blend { None, FarField, Momentum };

/// The moments of the shifted equilibrium feq(ρ, u) that the collision uses (collide), from δρ = ρ − 1,
/// the momentum j = ρ u and u: T = j u (xx, yy, zz, xy, xz, yz) and s = δρ − 1.5 tr T.
inline void equilibrium_moments(float drho, const float (&j)[3], const float (&u)[3], float& s,
                                float (&t)[6]) {
  t[0] = j[0] * u[0], t[1] = j[1] * u[1], t[2] = j[2] * u[2];
  t[3] = j[0] * u[1], t[4] = j[0] * u[2], t[5] = j[1] * u[2];
  s = drho - 1.5f * (t[0] + t[1] + t[2]);
}

/// The blend's target, set once per step: ρ∞ for both, and for FarField the moments of feq(ρ∞, u∞)
/// that the collision uses (collide).
struct BlendTarget {
  float rho = 1.0f, inv_rho = 1.0f;  // ρ∞, 1/ρ∞
  float t[6] = {};                   // ρ∞ u∞ u∞: xx, yy, zz, xy, xz, yz
  float j[3] = {};                   // ρ∞ u∞

  static BlendTarget far_field(float rho, float ux, float uy, float uz) {
    BlendTarget b;
    b.rho = rho, b.inv_rho = 1.0f / rho;
    const float u[3] = {ux, uy, uz};
    for (int a = 0; a < 3; ++a) b.j[a] = rho * u[a];
    float s;  // collide needs only δρ∞ of it (see there)
    equilibrium_moments(rho - 1.0f, b.j, u, s, b.t);
    return b;
  }
};

/// w (s + 4.5 c c : T) for a direction c with components in {−1, 0, 1}, T = (xx, yy, zz, xy, xz, yz):
/// the even part of a shifted second-order equilibrium whose second moment is T. Folded like cdot
/// once the population loop is unrolled; the terms are scaled by constants (4.5 w, 9 w) so that the
/// directions of one weight share them.
inline float even_part(int cx, int cy, int cz, float w, float s, const float (&t)[6]) {
  const int c[3] = {cx, cy, cz};
  float r = w * s;
  for (int a = 0; a < 3; ++a)
    if (c[a] != 0) r += (4.5f * w) * t[a];
  const int pa[3] = {0, 0, 1}, pb[3] = {1, 2, 2};
  for (int m = 0; m < 3; ++m) {
    const int cc = c[pa[m]] * c[pb[m]];
    if (cc > 0) r += (9.0f * w) * t[3 + m];
    if (cc < 0) r -= (9.0f * w) * t[3 + m];
  }
  return r;
}

/// Collide in place. fx, fy, fz: total force density on the cell (uniform + sparse). The velocity
/// used is the Guo-shifted one, u = (Σ c f + F/2)/ρ [Guo02 eq. 20].
/// TRT [Gin08]: ω+ relaxes the even part of each opposite pair (i, ī), ω− the odd part; BGK is
/// ω− = ω+, and the Guo terms then add up to BGK's. One kernel for both halves the solver's
/// compiled variants (each is a template instance of every bulk, row-end and special kernel) and
/// its compile time (D3Q19 115 → 49 s, D3Q27 181 → 93 s, 2026-12-21); BGK gives up the 5–6 % a
/// separate loop was faster with LES (ω− is computed per cell and not used).
///
/// The update is written in the pair's sum a = f_i + f_ī and difference b = f_i − f_ī, with what
/// the equilibrium and the Guo source contribute gathered per cell into three moments [Guo02 eq. 4
/// with Gin08's split]:
///   f_i' = ½(1−ω+) a + w (s + 4.5 c c : T) + ½(1−ω−) b + 3 w c · V,   f_ī' the same with −b, −c·V,
///   T = ω+ ρ u u + (1 − ω+/2)(u F + F u),  s = ω+ δρ − 1.5 tr T,  V = ω− j + F,
/// and the rest population f_0' = (1−ω+) f_0 + w_0 s. That is the textbook update term by term
/// (the Guo source's even part is 4.5 w c c : (u F + F u)(1 − ω+/2) − its trace, its odd part
/// 3 w c · F (1 − ω−/2)), but the work per pair drops from about 17 operations (24 with the force;
/// counted in the source) to 7–9, with or without the force: the force and the blend below cost
/// O(1) per cell (measured: docs/BENCHMARKS.md, "The collision by pairs, the sponge blended in").
/// The equilibrium is never held as an array: with 19–27 populations live, a second array would
/// spill the vector registers (measured: 2000 spill moves in the D3Q19 kernel). Force = false drops
/// the Guo terms at compile time (with a zero force they would still cost their arithmetic: IEEE
/// products by 0.0f are not removable).
///
/// Blend (the sponge): the populations after the collision, f', are relaxed by σ towards a target
/// g, f'' = (1 − σ) f' + σ g. Since g is an equilibrium, that is the same update with (1 − σ) on
/// the rates' complements and the moments blended, s ← (1−σ) s + σ s_g, T ← (1−σ) T + σ T_g,
/// V ← (1−σ) V + σ j_g: O(1) per cell instead of two operations per population. Momentum's target
/// has j_g = j' = j + F (the post-collision momentum, Σ c f'), T_g = j_g j_g / ρ∞ and s_g =
/// δρ∞ − 1.5 tr T_g. The factor 1 − σ is folded into the rates rather than applied to the moments
/// afterwards: ω± → (1 − σ) ω±, 1 − ω± → (1 − σ) − (1 − σ) ω± and the source's 1 − ω+/2 → (1 − σ) −
/// (1 − σ) ω+/2 build the blended T and V directly, σ T_g and σ j_g are added, and s's blend reduces
/// to + σ δρ∞ for both targets. That is about 10 operations per cell fewer than blending the ten
/// moments (the sponge's share of the aircraft frame's step at 128³ fell from 6.3–8.8 to 4.6–6.2
/// points of the forced periodic step, in one process; docs/BENCHMARKS.md, 2026-12-22). With σ = 0
/// it is the unblended update to an ulp of the population's terms (the compiler may fuse the two
/// versions' products into FMAs differently).
template <class L, bool Les, bool Force = true, Blend B = Blend::None>
GYRO_INLINE void collide(float (&fs)[L::Q], const CollisionParams& p, float fx, float fy, float fz,
                         float sigma = 0.0f, const BlendTarget& target = {}) {
  if constexpr (!Force) fx = fy = fz = 0.0f;
  constexpr int P = (L::Q - 1) / 2;
  float a[P], b[P];
  GYRO_UNROLL
  for (int k = 0; k < P; ++k) a[k] = fs[2 * k + 1] + fs[2 * k + 2], b[k] = fs[2 * k + 1] - fs[2 * k + 2];
  float drho = fs[0], jx = 0.0f, jy = 0.0f, jz = 0.0f;
  GYRO_UNROLL
  for (int k = 0; k < P; ++k) {
    const int i = 2 * k + 1;
    drho += a[k];
    accumulate(jx, L::cx(i), b[k]), accumulate(jy, L::cy(i), b[k]), accumulate(jz, L::cz(i), b[k]);
  }
  const float rho = 1.0f + drho;
  const float inv_rho = 1.0f / rho;
  const float rux = jx + 0.5f * fx, ruy = jy + 0.5f * fy, ruz = jz + 0.5f * fz;  // ρ u
  const float ux = rux * inv_rho, uy = ruy * inv_rho, uz = ruz * inv_rho;

  float omega = p.omega;
  if constexpr (Les) {
    // Π_neq = Σ c c (f − feq) = Σ c c fs − δρ c_s² I − ρ u u: the second-order equilibrium carries
    // exactly ρ c_s² I + ρ u u as its second moment, and the weight shift carries c_s² I [Hou96].
    // c c is even: the pair sums carry it
    float pxx = 0, pyy = 0, pzz = 0, pxy = 0, pxz = 0, pyz = 0;
    GYRO_UNROLL
    for (int k = 0; k < P; ++k) {
      const int i = 2 * k + 1;
      const int cx = L::cx(i), cy = L::cy(i), cz = L::cz(i);
      accumulate(pxx, cx * cx, a[k]), accumulate(pyy, cy * cy, a[k]), accumulate(pzz, cz * cz, a[k]);
      accumulate(pxy, cx * cy, a[k]), accumulate(pxz, cx * cz, a[k]), accumulate(pyz, cy * cz, a[k]);
    }
    const float iso = drho * (1.0f / 3.0f);
    pxx -= iso + rux * ux, pyy -= iso + ruy * uy, pzz -= iso + ruz * uz;
    pxy -= rux * uy, pxz -= rux * uz, pyz -= ruy * uz;
    const float q = std::sqrt(pxx * pxx + pyy * pyy + pzz * pzz + 2.0f * (pxy * pxy + pxz * pxz + pyz * pyz));
    const float tau0 = 1.0f / p.omega;
    omega = 2.0f / (tau0 + std::sqrt(tau0 * tau0 + p.les_k * q * inv_rho));  // [Hou96]
  }

  const float om_p = omega;
  // a bitwise select: `p.bgk ? om_p : …` kept GCC 12 from vectorizing the bulk loop (5× slower)
  const float om_m =
      core::select_bits(core::mask_of(p.bgk), om_p, 1.0f / (p.trt_lambda / (1.0f / om_p - 0.5f) + 0.5f));

  // the blend folded in (see above): the rates, and the parts of f' they keep, scaled by 1 − σ
  float stay = 1.0f, op = om_p, om = om_m;
  if constexpr (B != Blend::None) stay = 1.0f - sigma, op = stay * om_p, om = stay * om_m;
  // the moments the equilibrium and the source put into the pairs (see above)
  float t[6] = {op * (rux * ux), op * (ruy * uy), op * (ruz * uz),
                op * (rux * uy), op * (rux * uz), op * (ruy * uz)};
  float v[3] = {om * jx, om * jy, om * jz};
  if constexpr (Force) {
    const float cf_p = stay - 0.5f * op;
    t[0] += cf_p * (2.0f * ux * fx), t[1] += cf_p * (2.0f * uy * fy), t[2] += cf_p * (2.0f * uz * fz);
    t[3] += cf_p * (ux * fy + uy * fx), t[4] += cf_p * (ux * fz + uz * fx);
    t[5] += cf_p * (uy * fz + uz * fy);
    v[0] += fx, v[1] += fy, v[2] += fz;
  }
  if constexpr (B == Blend::FarField) {
    for (int m = 0; m < 6; ++m) t[m] += sigma * target.t[m];
    // (1 − σ) F + σ j∞ = F + σ (j∞ − F): the bracket is per step in the bulk, whose force is uniform
    v[0] += sigma * (target.j[0] - fx), v[1] += sigma * (target.j[1] - fy),
        v[2] += sigma * (target.j[2] - fz);
  } else if constexpr (B == Blend::Momentum) {
    const float jg[3] = {jx + fx, jy + fy, jz + fz};  // j' = Σ c f'
    const float ug[3] = {jg[0] * target.inv_rho, jg[1] * target.inv_rho, jg[2] * target.inv_rho};
    float sg, tg[6];
    equilibrium_moments(target.rho - 1.0f, jg, ug, sg, tg);
    for (int m = 0; m < 6; ++m) t[m] += sigma * tg[m];
    v[0] += sigma * jx, v[1] += sigma * jy, v[2] += sigma * jz;  // σ (j' − F)
  }
  float s = op * drho - 1.5f * (t[0] + t[1] + t[2]);
  // σ s_g + 1.5 σ tr T_g = σ δρ∞ for both targets (s_g = δρ∞ − 1.5 tr T_g)
  if constexpr (B != Blend::None) s += sigma * (target.rho - 1.0f);
  const float rest_p = stay - op, rest_m = stay - om;  // what of f's even and odd parts stays

  const float hp = 0.5f * rest_p, hm = 0.5f * rest_m;
  fs[0] = rest_p * fs[0] + L::w(0) * s;
  GYRO_UNROLL
  for (int k = 0; k < P; ++k) {
    const int i = 2 * k + 1;
    const int cx = L::cx(i), cy = L::cy(i), cz = L::cz(i);
    const float w = L::w(i);
    const float even = hp * a[k] + even_part(cx, cy, cz, w, s, t);
    const float odd = hm * b[k] + cdot(cx, cy, cz, (3.0f * w) * v[0], (3.0f * w) * v[1], (3.0f * w) * v[2]);
    fs[i] = even + odd;
    fs[i + 1] = even - odd;
  }
}

}  // namespace gyro::lbm
