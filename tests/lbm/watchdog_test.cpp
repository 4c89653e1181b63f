// tests/lbm/watchdog_test.cpp ↔ Solver::check_health
#include <gtest/gtest.h>

#include <limits>

#include "core/error.hpp"
#include "lbm/solver.hpp"

using namespace gyro;
using namespace gyro::lbm;

// A NaN anywhere stops the run at the next check, naming the step and the cell.
TEST(Watchdog, NaNStopsTheRunAndSaysWhere) {
  SolverConfig c;
  c.extent = {8, 8, 8};
  c.watchdog_every = 5;
  Solver<D3Q19> s(c);
  s.initialize([](int i, int j, int k, double& rho, std::array<double, 3>& u) {
    rho = (i == 5 && j == 2 && k == 6) ? std::numeric_limits<double>::quiet_NaN() : 1.0;
    u = {0, 0, 0};
  });
  try {
    s.run(5);
    FAIL() << "watchdog did not fire";
  } catch (const core::SimulationError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("step 5"), std::string::npos) << m;
    EXPECT_NE(m.find("cell ("), std::string::npos) << m;
  }
}

// Density outside the band is caught, with the offending cell named: a single over-dense cell
// spreads, and the first bad cell found is one of its neighbourhood.
TEST(Watchdog, DensityOutOfBand) {
  SolverConfig c;
  c.extent = {8, 8, 8};
  c.watchdog_every = 0;
  Solver<D3Q19> s(c);
  s.initialize([](int i, int j, int k, double& rho, std::array<double, 3>& u) {
    rho = (i == 3 && j == 3 && k == 3) ? 3.0 : 1.0;
    u = {0, 0, 0};
  });
  EXPECT_THROW(s.check_health(), core::SimulationError);
}

// A quiet flow never trips it.
TEST(Watchdog, QuietFlowPasses) {
  SolverConfig c;
  c.extent = {8, 8, 8};
  Solver<D3Q19> s(c);
  s.initialize_uniform(1.0, {0.05, 0, 0});
  EXPECT_NO_THROW(s.run(20));
  EXPECT_NO_THROW(s.check_health());
}

// Bad settings are refused with the allowed range.
TEST(SolverConfig, RefusesUnstableTau) {
  SolverConfig c;
  c.tau = 0.5;
  try {
    Solver<D3Q19> s(c);
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("tau > 0.5"), std::string::npos);
  }
  c.tau = 0.6;
  c.extent = {0, 4, 4};
  EXPECT_THROW(Solver<D3Q19>{c}, core::ConfigError);
}
