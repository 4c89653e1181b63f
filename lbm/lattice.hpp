#pragma once
/// lbm/lattice.hpp — velocity sets as constexpr tables (waLBerla habit), checked at compile time.
///
/// Directions come in opposite pairs: for odd i, c[i+1] = -c[i]. The esoteric-pull streaming
/// (lbm/streaming.hpp) and TRT both work pair by pair. Weights: D3Q19 1/3, 1/18, 1/36;
/// D3Q27 8/27, 2/27, 1/54, 1/216 (Qian, d'Humières & Lallemand 1992).
/// The tables are namespace-scope constexpr arrays inside `declare target`: static member arrays
/// indexed at run time are not emitted for GCC's nvptx/amdgcn targets (DESIGN.md §9).

namespace gyro::lbm {

#pragma omp declare target
constexpr int kD3Q27c[27][3] = {
    {0, 0, 0},                                                                   //
    {1, 0, 0},  {-1, 0, 0},   {0, 1, 0},  {0, -1, 0},  {0, 0, 1},  {0, 0, -1},   // faces
    {1, 1, 0},  {-1, -1, 0},  {1, 0, 1},  {-1, 0, -1}, {0, 1, 1},  {0, -1, -1},  // edges
    {1, -1, 0}, {-1, 1, 0},   {1, 0, -1}, {-1, 0, 1},  {0, 1, -1}, {0, -1, 1},   //
    {1, 1, 1},  {-1, -1, -1}, {1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {-1, 1, -1},  // corners
    {-1, 1, 1}, {1, -1, -1}};
constexpr float kD3Q19w[19] = {1.f / 3,  1.f / 18, 1.f / 18, 1.f / 18, 1.f / 18, 1.f / 18, 1.f / 18,
                               1.f / 36, 1.f / 36, 1.f / 36, 1.f / 36, 1.f / 36, 1.f / 36, 1.f / 36,
                               1.f / 36, 1.f / 36, 1.f / 36, 1.f / 36, 1.f / 36};
constexpr float kD3Q27w[27] = {8.f / 27,  2.f / 27,  2.f / 27,  2.f / 27,  2.f / 27,  2.f / 27,  2.f / 27,
                               1.f / 54,  1.f / 54,  1.f / 54,  1.f / 54,  1.f / 54,  1.f / 54,  1.f / 54,
                               1.f / 54,  1.f / 54,  1.f / 54,  1.f / 54,  1.f / 54,  1.f / 216, 1.f / 216,
                               1.f / 216, 1.f / 216, 1.f / 216, 1.f / 216, 1.f / 216, 1.f / 216};
#pragma omp end declare target

/// D3Q19 uses the first 19 directions of the D3Q27 table (rest, 6 faces, 12 edges).
struct D3Q19 {
  static constexpr int Q = 19;
  static constexpr const char* name = "D3Q19";
  static constexpr int cx(int i) { return kD3Q27c[i][0]; }
  static constexpr int cy(int i) { return kD3Q27c[i][1]; }
  static constexpr int cz(int i) { return kD3Q27c[i][2]; }
  static constexpr float w(int i) { return kD3Q19w[i]; }
};

struct D3Q27 {
  static constexpr int Q = 27;
  static constexpr const char* name = "D3Q27";
  static constexpr int cx(int i) { return kD3Q27c[i][0]; }
  static constexpr int cy(int i) { return kD3Q27c[i][1]; }
  static constexpr int cz(int i) { return kD3Q27c[i][2]; }
  static constexpr float w(int i) { return kD3Q27w[i]; }
};

/// Σw = 1, Σw c = 0, Σw c_a c_b = δ_ab/3, Σw c_a c_b c_c = 0, opposite pairs, Σw c_x^2 c_y^2 = 1/9.
template <class L>
constexpr bool is_isotropic() {
  double s0 = 0, s1[3] = {0, 0, 0}, s2[3][3] = {}, s3 = 0, s4 = 0;
  for (int i = 0; i < L::Q; ++i) {
    const int c[3] = {L::cx(i), L::cy(i), L::cz(i)};
    s0 += L::w(i);
    s4 += L::w(i) * c[0] * c[0] * c[1] * c[1];
    for (int a = 0; a < 3; ++a) {
      s1[a] += L::w(i) * c[a];
      s3 += L::w(i) * c[a] * c[a] * c[a];
      for (int b = 0; b < 3; ++b) s2[a][b] += L::w(i) * c[a] * c[b];
    }
  }
  auto near = [](double a, double b) { return (a - b) < 1e-6 && (b - a) < 1e-6; };
  bool ok = near(s0, 1) && near(s3, 0) && near(s4, 1.0 / 9);
  for (int a = 0; a < 3; ++a) {
    ok = ok && near(s1[a], 0);
    for (int b = 0; b < 3; ++b) ok = ok && near(s2[a][b], a == b ? 1.0 / 3 : 0.0);
  }
  for (int i = 1; i < L::Q; i += 2)
    ok = ok && L::cx(i + 1) == -L::cx(i) && L::cy(i + 1) == -L::cy(i) && L::cz(i + 1) == -L::cz(i);
  return ok;
}
static_assert(is_isotropic<D3Q19>());
static_assert(is_isotropic<D3Q27>());

}  // namespace gyro::lbm
