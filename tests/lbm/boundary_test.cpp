// tests/lbm/boundary_test.cpp ↔ lbm/kernels.hpp (bounce-back, open faces, sponge)
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/error.hpp"
#include "lbm/solver.hpp"
#include "test_support.hpp"

using namespace gyro;
using namespace gyro::lbm;

// Half-way bounce-back with TRT (Λ = 3/16) puts the wall exactly mid-link: steady Couette flow is
// linear with u = 0 at y = 0.5 and u = U at y = ny − 1.5 to round-off (Ginzburg et al. 2008).
TEST(BounceBack, CouetteWallsSitMidLink) {
  SolverConfig c;
  c.extent = {1, 10, 1};
  c.tau = 0.9;
  Solver<D3Q19> s(c);
  s.set_solid(0, 0, 0, 0);
  s.set_solid(0, 9, 0, 2);
  s.set_wall_motion(2, {0.04, 0, 0});
  s.commit_geometry();
  s.run(6000);  // diffusion time h²/ν = 64/0.133 ≈ 480 steps; 12 of them
  for (int j = 1; j < 9; ++j)
    EXPECT_NEAR(s.macroscopic({j})[0].ux, 0.04 * (j - 0.5) / 8.0, 1e-6) << "j = " << j;
}

// A tangentially moving wall adds and removes equal momentum on paired links: mass is conserved
// exactly in a closed box with a moving lid.
TEST(BounceBack, MovingLidConservesMass) {
  SolverConfig c;
  c.extent = {10, 10, 6};
  c.tau = 0.7;
  Solver<D3Q19> s(c);
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i)
        if (i == 0 || i == 9 || j == 0 || j == 9 || k == 0 || k == 5) s.set_solid(i, j, k, j == 9 ? 1 : 0);
  s.set_wall_motion(1, {0.05, 0, 0});
  s.commit_geometry();
  const double m0 = s.total_mass();
  s.run(2000);
  EXPECT_NEAR(s.total_mass() / m0, 1.0, 1e-6);
}

// A rotating solid drives the fluid: the ω × r wall term gives the fluid next to a spinning cylinder
// the wall's sense of rotation (tangential velocity positive for ω_z > 0 on the +x side).
TEST(BounceBack, RotatingWallDragsFluidAlong) {
  SolverConfig c;
  c.extent = {24, 24, 1};
  c.tau = 0.8;
  Solver<D3Q19> s(c);
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 24; ++i)
      if ((i - 11.5) * (i - 11.5) + (j - 11.5) * (j - 11.5) <= 16.0) s.set_solid(i, j, 0, 3);
  s.set_wall_motion(3, {0, 0, 0}, {0, 0, 0.01}, {11.5, 11.5, 0});
  s.commit_geometry();
  s.run(500);
  EXPECT_GT(s.sample({{16.5, 11.5, 0}})[0].uy, 1e-3);
  EXPECT_LT(s.sample({{6.5, 11.5, 0}})[0].uy, -1e-3);
}

// Open faces with no obstacle: inflow at u∞ (x−), outflow (x+), equilibrium far field elsewhere: the
// uniform stream passes through unchanged.
TEST(OpenFaces, UniformStreamPassesThrough) {
  SolverConfig c;
  c.extent = {20, 10, 8};
  c.tau = 0.6;
  c.faces = {FaceKind::Inflow,      FaceKind::Outflow,     FaceKind::Equilibrium,
             FaceKind::Equilibrium, FaceKind::Equilibrium, FaceKind::Equilibrium};
  c.u_inf = {0.06, 0.0, 0.01};
  c.sponge_cells = 3;
  Solver<D3Q19> s(c);
  s.run(400);
  for (const auto& m : s.macroscopic_field()) {
    EXPECT_NEAR(m.ux, 0.06, 1e-5);
    EXPECT_NEAR(m.uz, 0.01, 1e-5);
    EXPECT_NEAR(m.rho, 1.0, 1e-5);
  }
}

// A velocity profile on an Equilibrium face (a nozzle in a reservoir face): f = feq(ρ∞, u∞ + profile)
// there. Uniform flow entering through it at w (u∞ = 0) and leaving through an outflow face is a
// steady state, kept to float rounding; were the profile ignored, the face would hold the fluid at
// rest and the stream would change by O(w) within a few cells of it. A profile on a face that
// takes ρ and u from the flow (Outflow) is refused.
TEST(OpenFaces, EquilibriumFaceProfileSetsItsVelocity) {
  SolverConfig c;
  c.extent = {4, 4, 16};
  c.tau = 0.6;
  c.faces = {FaceKind::Periodic, FaceKind::Periodic,    FaceKind::Periodic,
             FaceKind::Periodic, FaceKind::Equilibrium, FaceKind::Outflow};
  const double w = 0.04;
  Solver<D3Q19> s(c);
  s.set_inflow_profile(4, [&](int, int, int) { return std::array<double, 3>{0, 0, w}; });
  s.initialize_uniform(1.0, {0, 0, w});
  s.run(300);
  for (const auto& m : s.macroscopic_field()) {
    EXPECT_NEAR(m.uz, w, 1e-6);
    EXPECT_NEAR(m.rho, 1.0, 1e-6);
  }
  EXPECT_THROW(s.set_inflow_profile(5,
                                    [](int, int, int) {
                                      return std::array<double, 3>{0, 0, 0};
                                    }),
               core::ConfigError);
}

// A density pulse released in a box with open faces leaves it: the far field absorbs it, the mass
// returns to that of the rest state, and nothing is reflected back to keep the pulse alive.
TEST(OpenFaces, PressurePulseLeavesTheDomain) {
  SolverConfig c;
  c.extent = {24, 24, 24};
  c.tau = 0.6;
  c.faces = {FaceKind::Outflow, FaceKind::Outflow, FaceKind::Outflow,
             FaceKind::Outflow, FaceKind::Outflow, FaceKind::Outflow};
  c.sponge_cells = 4;
  Solver<D3Q19> s(c);
  s.initialize([](int i, int j, int k, double& rho, std::array<double, 3>& u) {
    const double r2 = (i - 11.5) * (i - 11.5) + (j - 11.5) * (j - 11.5) + (k - 11.5) * (k - 11.5);
    rho = 1.0 + 0.01 * std::exp(-r2 / 8.0);
    u = {0, 0, 0};
  });
  const double excess0 = s.total_mass() - double(s.grid().n_cells);
  s.run(600);
  const double excess = s.total_mass() - double(s.grid().n_cells);
  EXPECT_GT(excess0, 1.0);
  EXPECT_LT(std::abs(excess), 0.02 * excess0);
}

// The sponge's rate from its table (Sponge::rates, (thickness + 1) × nx values filled from rate_at,
// as Solver::sponge fills it): at every cell of a box, the quadratic ramp strength ((t − d)/t)² with
// d the distance to the nearest face that absorbs (here x−, y+ and z−), capped at t, in double.
// Tolerance 1e-7: the kernel's float ramp against double, rates of at most 0.2.
TEST(OpenFaces, SpongeRateTableIsTheRampFromTheNearestAbsorbingFace) {
  const Grid g = Grid::make({13, 9, 7});
  Sponge sp;
  sp.thickness = 3, sp.inv_thickness = 1.0f / 3.0f, sp.strength = 0.2f;
  const int beyond = 13 + 3;
  const bool absorbs[6] = {true, false, false, true, true, false};
  for (int a = 0; a < 6; ++a) sp.skip[a] = absorbs[a] ? 0 : beyond;
  std::vector<float> table(std::size_t(sp.thickness + 1) * std::size_t(g.nx));
  for (int c = 0; c <= sp.thickness; ++c)
    for (int i = 0; i < g.nx; ++i) table[std::size_t(c * g.nx + i)] = sp.rate_at(g.nx, c, i);
  sp.rates = table.data();
  double worst = 0;
  int in_layer = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const int d = std::min({3, i, g.ny - 1 - j, k});
        const double expected = 0.2 * std::pow((3.0 - d) / 3.0, 2);
        in_layer += expected > 0;
        worst = std::max(worst, std::abs(double(sp.rate(g, i, j, k)) - expected));
      }
  EXPECT_LT(worst, 1e-7);
  EXPECT_GT(in_layer, 100);  // the layer is there: the cells within 2 of the three faces
}

// The bulk kernel relaxes a cell by the rate table without looking at its sponge bit (BulkStep): so
// every fluid cell with a rate above 0 must carry the bit that commit_geometry sets, in every face
// arrangement a step can meet. Cases: far-field faces with u∞ oblique (some faces inflow, without and
// with the inflow-face sponge), with the ground covering the bottom face and with the ground below
// the domain (the bottom face a far field again), u∞ turned the other way (the faces swap between
// inflow and outflow), and fixed inflow/outflow faces beside equilibrium and periodic ones.
TEST(OpenFaces, SpongeRateIsZeroOffTheSpongeLayer) {
  const auto check = [](const Solver<D3Q19>& s, const char* what) {
    const Grid& g = s.grid();
    int relaxed = 0, outside = 0;
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const Flag fl = s.host_flags()[std::size_t(g.linear(i, j, k))];
          if (flag_type(fl) != kFluid || !(s.sponge_rate(i, j, k) > 0.0f)) continue;
          ++relaxed;
          outside += (fl & kSponge) == 0;
        }
    EXPECT_EQ(outside, 0) << what;
    EXPECT_GT(relaxed, 100) << what;  // the layer is there (at least a face's worth of it)
  };
  for (bool inflow_sponge : {false, true}) {
    SolverConfig c;
    c.extent = {20, 12, 10};
    c.faces.fill(FaceKind::FarField);
    c.u_inf = {-0.05, 0.01, -0.02};
    c.sponge_cells = 3;
    c.sponge_inflow = inflow_sponge;
    Solver<D3Q19> s(c);
    s.set_ground(2.3, {-0.05, 0.0, 0.0});
    s.initialize_uniform(1.0, {-0.05, 0.01, -0.02});
    check(s, inflow_sponge ? "far field, ground, inflow sponge" : "far field, ground");
    s.step();
    s.set_frame({0.04, -0.01, 0.02}, {0.0, 0.0, 0.0});  // the faces swap inflow and outflow
    check(s, "far field turned");
    s.set_ground(-4.0, {0.04, 0.0, 0.0});  // below the domain: the bottom face is far field again
    check(s, "far field, ground below");
  }
  SolverConfig c;
  c.extent = {20, 12, 10};
  c.faces = {FaceKind::Inflow,      FaceKind::Outflow,  FaceKind::Equilibrium,
             FaceKind::Equilibrium, FaceKind::Periodic, FaceKind::Periodic};
  c.u_inf = {0.05, 0.0, 0.0};
  c.sponge_cells = 4;
  Solver<D3Q19> s(c);
  s.initialize_uniform(1.0, {0.05, 0.0, 0.0});
  check(s, "inflow, outflow, equilibrium, periodic");
}

// The sponge in front of an inflow face (sponge_inflow): a checkerboard disturbance of the stream
// next to the inflow face at τ = 0.51 (hardly damped by viscosity) is relaxed away there: within 3
// cells of the face the sponge's rate is at least 0.1 (3/6)² = 0.025 per step, so in 60 steps it
// takes off at least a further factor e^-1.5 = 0.22 of what is left without it (bound: half); and a
// uniform stream passes through the sponge unchanged, since its target is the inflow state itself.
TEST(OpenFaces, InflowSpongeDampsDisturbancesAndKeepsTheStream) {
  const auto run = [](bool inflow_sponge, bool disturb) {
    SolverConfig c;
    c.extent = {24, 8, 8};
    c.tau = 0.51;
    c.faces = {FaceKind::Inflow,      FaceKind::Outflow,     FaceKind::Equilibrium,
               FaceKind::Equilibrium, FaceKind::Equilibrium, FaceKind::Equilibrium};
    c.u_inf = {0.05, 0.0, 0.0};
    c.sponge_cells = 6;
    c.sponge_inflow = inflow_sponge;
    Solver<D3Q19> s(c);
    s.initialize([disturb](int i, int j, int k, double& rho, std::array<double, 3>& u) {
      rho = 1.0;
      const double sign = ((i + j + k) % 2 == 0) ? 1.0 : -1.0;
      u = {0.05, disturb && i < 8 ? 0.01 * sign : 0.0, 0.0};
    });
    s.run(60);
    double worst = 0.0;  // largest disturbance left in the 3 layers behind the inflow face
    const auto field = s.macroscopic_field();
    for (int k = 1; k < 7; ++k)
      for (int j = 1; j < 7; ++j)
        for (int i = 1; i <= 3; ++i) {
          const auto& m = field[std::size_t(s.grid().linear(i, j, k))];
          worst = std::max(
              {worst, std::abs(double(m.ux) - 0.05), std::abs(double(m.uy)), std::abs(double(m.uz))});
        }
    return worst;
  };
  const double without = run(false, true), with = run(true, true);
  std::printf("[inflow sponge] disturbance left: %.3e with, %.3e without\n", with, without);
  EXPECT_GT(without, 1e-3);  // the disturbance is still there without the sponge
  EXPECT_LT(with, without / 2.0) << "with " << with << ", without " << without;
  EXPECT_LT(run(true, false), 1e-5);  // the undisturbed stream stays uniform
}

// A stream crossing open faces at rest (u∞ = 0: every face an outflow, as in hover) with a 3-cell
// sponge in front of them. With the momentum target the uniform stream is a steady state of faces
// and sponge alike and stays as it is (1e-5 of float noise over 200 steps); with the far-field
// target the sponge takes momentum out of what crosses it, σ ρ u per step in each sponge cell, and
// the stream slows by more than 10 % (measured: to 0.0042, a twelfth of it) — the drag that made the ground
// load 1.2–1.4 T in the hover cases (docs/VALIDATION.md).
TEST(OpenFaces, MomentumSpongeLetsAStreamThroughAndTheFarFieldOneSlowsIt) {
  const auto run = [](bool keep) {
    SolverConfig c;
    c.extent = {16, 12, 12};
    c.tau = 0.6;
    c.faces.fill(FaceKind::FarField);
    c.sponge_cells = 3;
    c.sponge_keeps_momentum = keep;
    Solver<D3Q19> s(c);
    s.initialize_uniform(1.0, {0.05, 0.0, 0.02});
    s.run(200);
    double worst = 0.0, mean_ux = 0.0;
    const auto field = s.macroscopic_field();
    for (const auto& m : field) {
      worst = std::max({worst, std::abs(double(m.ux) - 0.05), std::abs(double(m.uy)),
                        std::abs(double(m.uz) - 0.02), std::abs(double(m.rho) - 1.0)});
      mean_ux += m.ux / double(field.size());
    }
    return std::array<double, 2>{worst, mean_ux};
  };
  const auto keep = run(true), drag = run(false);
  std::printf("[momentum sponge] deviation %.2e; far-field sponge: mean ux %.4f of 0.05\n", keep[0], drag[1]);
  EXPECT_LT(keep[0], 1e-5);
  EXPECT_LT(drag[1], 0.9 * 0.05);
}
