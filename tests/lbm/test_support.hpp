#pragma once
// Helpers shared by the lbm tests.
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "lbm/kernels.hpp"
#include "lbm/solver.hpp"

namespace gyro::lbm::test {

/// Sum of ρ and of ρu over all non-solid cells.
template <class S>
std::array<double, 4> totals(const S& s) {
  std::array<double, 4> t{0, 0, 0, 0};
  const auto field = s.macroscopic_field();
  for (std::size_t n = 0; n < field.size(); ++n) {
    if (flag_type(s.host_flags()[n]) == kSolid) continue;
    const auto& m = field[n];
    t[0] += m.rho, t[1] += m.rho * m.ux, t[2] += m.rho * m.uy, t[3] += m.rho * m.uz;
  }
  return t;
}

/// The pre-collision populations of every fluid cell (Q per cell, zero for solid and open cells),
/// as the next step reads them: what two runs must agree in when their open cells may leave
/// different values in slots that nothing reads (RowEndStep::put_open stores only the live ones on
/// the host, a device all of them).
template <class L, class S>
std::vector<float> fluid_populations(const S& s) {
  const std::vector<float> f = s.populations_host();
  const Grid& g = s.grid();
  std::vector<float> out(std::size_t(g.n_cells) * L::Q, 0.0f);
  const bool odd = (s.step_count() % 2) == 1;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const Index n = g.linear(i, j, k);
        if (flag_type(s.host_flags()[std::size_t(n)]) != kFluid) continue;
        float fs[L::Q];
        odd ? read_cell<L, true>(f.data(), g, i, j, k, fs) : read_cell<L, false>(f.data(), g, i, j, k, fs);
        for (int q = 0; q < L::Q; ++q) out[std::size_t(n) * L::Q + std::size_t(q)] = fs[q];
      }
  return out;
}

/// A smooth random-phase perturbation so that every population differs from the rest state.
inline auto random_field(double amplitude, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> phase(0.0, 6.283185307179586);
  const double p[6] = {phase(gen), phase(gen), phase(gen), phase(gen), phase(gen), phase(gen)};
  return [=](int i, int j, int k, double& rho, std::array<double, 3>& u) {
    rho = 1.0 + 0.01 * std::sin(0.3 * i + p[0]) * std::cos(0.2 * j + p[1]);
    u = {amplitude * std::sin(0.25 * j + p[2]), amplitude * std::cos(0.35 * k + p[3]),
         amplitude * std::sin(0.15 * i + 0.2 * j + p[4])};
  };
}

}  // namespace gyro::lbm::test
