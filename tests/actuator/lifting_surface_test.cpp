// Lifting surfaces: strip theory on straight panels, checked against its closed form with a linear
// polar (cl = a α exactly below stall), and the reaction handed to the lattice in full.
#include "actuator/lifting_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "actuator/lattice_rotor.hpp"
#include "core/constants.hpp"
#include "lbm/lattice.hpp"
#include "lbm/solver.hpp"

using namespace gyro;
using actuator::Vec3;

namespace {
using gyro::core::kDeg;
std::shared_ptr<const actuator::Polar> linear_polar() {
  actuator::AnalyticPolarParams p;
  p.lift_slope_per_rad = 2 * std::numbers::pi;
  p.cl_max = 1.5;  // stall at 13.7°, above every angle used here
  p.delta0 = 0.01, p.delta1 = 0.0, p.delta2 = 0.0;
  return std::make_shared<actuator::AnalyticPolar>(p);
}
actuator::SurfacePanel panel(const char* name, Vec3 root, Vec3 tip, double chord, double incidence_deg) {
  actuator::SurfacePanel s;
  s.name = name;
  s.root_m = root, s.tip_m = tip, s.chord_m = chord, s.incidence_rad = incidence_deg * kDeg;
  s.elements = 5;
  s.airfoil = linear_polar();
  return s;
}
const core::LatticeUnits kUnits{0.2, 1e-3, 1.225};
const actuator::AirProperties kAir;

/// A 40×24×16 lattice of far-field faces holding a uniform stream −u_lat along x.
std::unique_ptr<lbm::Solver<lbm::D3Q19>> uniform_stream(double u_lat) {
  lbm::SolverConfig cfg;
  cfg.extent = {40, 24, 16};
  cfg.faces.fill(lbm::FaceKind::FarField);
  cfg.u_inf = {-u_lat, 0, 0};
  auto s = std::make_unique<lbm::Solver<lbm::D3Q19>>(cfg);
  s->commit_geometry();
  s->initialize_uniform(1.0, cfg.u_inf);
  return s;
}
}  // namespace

// A tailplane of two halves (span 2 × 1 m, chord 0.44 m: S = 0.88 m², about the VPM M16's) at 3°
// incidence in a 25 m/s stream from ahead: L = ½ρU²S·2π·3° up, D = ½ρU²S·δ0 back, no side force, and
// the two halves' lift directions agree although their spans point opposite ways.
TEST(LiftingSurfaces, TailplaneLiftAndDragMatchStripTheory) {
  const actuator::LiftingSurfaces tail({panel("left", {-2.5, 0, 0}, {-2.5, 1, 0}, 0.44, 3.0),
                                        panel("right", {-2.5, 0, 0}, {-2.5, -1, 0}, 0.44, 3.0)},
                                       kUnits, kAir);
  ASSERT_EQ(tail.element_count(), 10u);
  const double u = 25.0, q = 0.5 * kAir.density_kg_m3 * u * u, s = 0.88;
  const auto l = tail.loads(std::vector<Vec3>(10, Vec3(-u, 0, 0)), core::Quat::Identity());
  const double lift = q * s * 2 * std::numbers::pi * 3 * kDeg, drag = q * s * 0.01;
  // the lift is ⊥ to the air (z) and the drag along it (−x): exact up to round-off
  EXPECT_NEAR(l.force_world_n.z(), lift, 1e-9 * lift);
  EXPECT_NEAR(l.force_world_n.x(), -drag, 1e-9 * lift);
  EXPECT_NEAR(l.force_world_n.y(), 0.0, 1e-9 * lift);
  // 2.5 m behind the c.g. the lift pitches the nose down: M_y = z·F_x − x·F_z = +2.5 L (y is left,
  // positive M_y is nose down in these axes)
  EXPECT_NEAR(l.moment_world_n_m.y(), 2.5 * lift, 1e-6 * lift);
  for (const auto& e : l.elements) EXPECT_NEAR(e.alpha_rad, 3 * kDeg, 1e-12);
}

// A fin in sideslip: air from the left at β = 5° gives a side force to the right, −½ρU²S·2π·β.
TEST(LiftingSurfaces, FinSideForceInSideslip) {
  const actuator::LiftingSurfaces fin({panel("fin", {-2.5, 0, 0}, {-2.5, 0, 1.0}, 0.6, 0.0)}, kUnits, kAir);
  const double u = 20.0, beta = 5 * kDeg, s = 0.6;
  const Vec3 air(-u * std::cos(beta), -u * std::sin(beta), 0);  // moving to −y: coming from the left
  const auto l = fin.loads(std::vector<Vec3>(5, air), core::Quat::Identity());
  const double y = -0.5 * kAir.density_kg_m3 * u * u * s * 2 * std::numbers::pi * beta;
  // the lift is ⊥ to the air, so F_y = L cos β and F_x adds L sin β: compare the part ⊥ to the air
  const Vec3 d = air.normalized();
  const Vec3 perp = l.force_world_n - l.force_world_n.dot(d) * d;
  EXPECT_NEAR(perp.norm(), std::abs(y), 1e-9 * std::abs(y));
  EXPECT_LT(perp.y(), 0.0);
}

// The reaction reaches the lattice in full: the spread cell forces sum to −(the surfaces' load).
TEST(LiftingSurfaces, ReactionSpreadIntoTheLatticeSumsToTheLoad) {
  const double u_lat = 0.05;
  auto solver_ptr = uniform_stream(u_lat);
  auto& solver = *solver_ptr;
  actuator::LiftingSurfaces tail({panel("left", {-1.0, 0, 0}, {-1.0, 1, 0}, 0.44, 3.0),
                                  panel("right", {-1.0, 0, 0}, {-1.0, -1, 0}, 0.44, 3.0)},
                                 kUnits, kAir);
  actuator::SourceSpreader sp(solver.grid());
  const auto sampler = actuator::lattice_sampler(solver);
  const auto& l = tail.update(sampler, Vec3(25, 11.5, 8), core::Quat::Identity(), sp, solver.host_flags());
  // the sampled stream is the far field: 0.05 dx/dt = 10 m/s from ahead
  const double u = kUnits.to_si_velocity(u_lat);
  const double lift = 0.5 * kAir.density_kg_m3 * u * u * 0.88 * 2 * std::numbers::pi * 3 * kDeg;
  EXPECT_NEAR(l.force_world_n.z(), lift, 1e-5 * lift);  // float32 lattice velocity
  const double spread_z = kUnits.to_si_force(sp.spread_total()[2] + sp.lost_total()[2]);
  EXPECT_NEAR(spread_z, -l.force_world_n.z(), 1e-9 * lift);
}

// A nose-up pitch rate q (about −y in these axes) moves a tail 1 m behind the c.g. down at q·1 m, so
// the air meets it from below: its lift is that of strip theory in the air (−U, 0, q l), larger, and
// its nose-down moment grows — the tail's pitch damping.
TEST(LiftingSurfaces, PitchRateMovesTheAirAtTheTail) {
  auto solver_ptr = uniform_stream(0.05);
  auto& solver = *solver_ptr;
  actuator::LiftingSurfaces tail({panel("left", {-1.0, 0, 0}, {-1.0, 1, 0}, 0.44, 3.0),
                                  panel("right", {-1.0, 0, 0}, {-1.0, -1, 0}, 0.44, 3.0)},
                                 kUnits, kAir);
  actuator::SourceSpreader sp(solver.grid());
  const auto sampler = actuator::lattice_sampler(solver);
  const double q = 0.5, u = kUnits.to_si_velocity(0.05);
  const auto still = tail.update(sampler, Vec3(25, 11.5, 8), core::Quat::Identity(), sp, solver.host_flags());
  const auto turning = tail.update(sampler, Vec3(25, 11.5, 8), core::Quat::Identity(), sp,
                                   solver.host_flags(), Vec3(0, -q, 0));
  const auto ref = tail.loads(std::vector<Vec3>(10, Vec3(-u, 0, q * 1.0)), core::Quat::Identity());
  EXPECT_NEAR(turning.force_world_n.z(), ref.force_world_n.z(), 1e-5 * ref.force_world_n.z());
  EXPECT_NEAR(turning.force_world_n.x(), ref.force_world_n.x(), 1e-5 * ref.force_world_n.z());
  EXPECT_GT(turning.moment_world_n_m.y(), 1.2 * still.moment_world_n_m.y());  // Δα = q l/U = 2.9° on 3°
}
