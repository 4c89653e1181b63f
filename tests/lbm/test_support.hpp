#pragma once
// Helpers shared by the lbm tests.
#include <array>
#include <cmath>
#include <random>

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
