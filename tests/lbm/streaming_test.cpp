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
using Variants =
    ::testing::Types<Variant<D3Q19, CollisionKind::Bgk, false>, Variant<D3Q19, CollisionKind::Trt, false>,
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

// The sponge: its plain cells (no other flag bit) are relaxed by the bulk kernel since 2026-12-13.
// The same case run normally and with every cell through the general path must agree to float
// round-off, with the far field choosing inflow and outflow faces from u∞ (three faces absorb
// without `sponge_inflow`, all six with it), an accelerating frame, and a sponge strong enough to
// matter (checked against the same case without it). The plain sponge cells take no special-list
// entry: the list is as long as without a sponge.
TYPED_TEST(StepTest, SpongeInTheBulkMatchesTheGeneralPath) {
  using L = typename TypeParam::Lattice;
  for (bool inflow : {false, true}) {
    SolverConfig c = this->config({14, 12, 11});
    c.faces.fill(FaceKind::FarField);
    c.u_inf = {0.04, -0.01, 0.02};
    c.sponge_cells = 3;
    c.sponge_strength = 0.2;
    c.sponge_inflow = inflow;
    SolverConfig plain = c;
    plain.sponge_cells = 0;
    Solver<L> a(c), b(c), none(plain);
    EXPECT_EQ(a.special_cell_count(), none.special_cell_count());
    std::vector<core::Index> all;
    for (core::Index n = 0; n < b.grid().n_cells; ++n) all.push_back(n);
    b.set_sparse_forces(all, std::vector<std::array<float, 3>>(all.size(), {0.f, 0.f, 0.f}));
    for (auto* s : {&a, &b, &none}) {
      s->initialize(test::random_field(0.05, 3));
      s->set_uniform_force({2e-6, 0, -1e-6});
      s->run(21);
    }
    const auto fa = a.populations_host(), fb = b.populations_host(), fn = none.populations_host();
    double worst = 0, effect = 0;
    for (std::size_t q = 0; q < fa.size(); ++q) {
      worst = std::max(worst, double(std::abs(fa[q] - fb[q])));
      effect = std::max(effect, double(std::abs(fa[q] - fn[q])));
    }
    EXPECT_LT(worst, 1e-6) << "sponge_inflow " << inflow;
    EXPECT_GT(effect, 1e-3) << "sponge_inflow " << inflow;
  }
}

// Largest difference of ρ and u between a field on nx × ny × nz and its copy turned a quarter about z
// ((x, y) → (−y, x): cell (i, j, k) is (ny−1−j, i, k) there, on ny × nx × nz, with u turned alike).
static double quarter_turn_mismatch(const std::vector<Macro>& a, const std::vector<Macro>& b, int nx, int ny,
                                    int nz) {
  double worst = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Macro& m = a[std::size_t(i + nx * (j + ny * k))];
        const Macro& r = b[std::size_t((ny - 1 - j) + ny * (i + nx * k))];
        worst = std::max({worst, double(std::abs(m.rho - r.rho)), double(std::abs(m.ux - r.uy)),
                          double(std::abs(m.uy + r.ux)), double(std::abs(m.uz - r.uz))});
      }
  return worst;
}

// The x faces' state off their edges is found by the row-end kernel: on the host after the rows'
// bulk loops, undoing the collision's and the sponge's change of the inner cell's moments
// (RowEndStep::x_state_after), on a device before the row and before its last block (RowEndStep::
// begin, before_last_block). The y faces' is found after their inner rows on the host (RowEndStep::
// after_row), by the face pre-pass before the step on a device.
// The lattice is symmetric under a quarter turn about z, so a far-field case and its turned copy —
// x faces become y faces — must give the same flow to float round-off (the moments sum in another
// order). A state read from the wrong cell, or after the cell's update without undoing it, differs at
// the faces by the flow's change per step, ~1e-4 here. A solid block off-centre makes the flow
// three-dimensional. Twice: the sponge relaxing towards the far field with no force, and keeping the
// cell's momentum under a uniform force (the undoing of F and of the two blends).
// 1.2e-7 measured in both. Faults planted in x_state_after were caught (worst mismatch, far-field
// target / keep_momentum): j' not negated (the pairs taken as unswapped) 6.5e-2 / 6.2e-2, the undoing
// applied where the bulk has not collided and not where it has 6.4e-2 / 6.2e-2, the inner cell of x−
// taken at i = 2 4.6e-3 / 4.7e-3 and of x+ at nx − 3 1.0e-2 / 9.4e-3, the far-field blend's σ j∞
// left in 1.8e-3 (the first case only: the second keeps j), the density's blend left in 4.8e-6 /
// 6.0e-6 (the smallest: ρ stays near ρ∞ here), F left in 1.7e-4 (the second case only).
TEST(RowEnds, XFaceStateMatchesTheFacePrepassUnderAQuarterTurn) {
  const int nx = 13, ny = 10, nz = 9;
  for (const bool keep : {false, true}) {
    auto build = [&](bool turned) {
      SolverConfig c;
      c.extent = turned ? core::Extent3{ny, nx, nz} : core::Extent3{nx, ny, nz};
      c.tau = 0.58;
      c.faces.fill(FaceKind::FarField);
      // along z: every x and y face is then an outflow, so the x–y edges (on two faces, the first in
      // x, y, z order taken) are the same face kind in the turned copy
      const std::array<double, 3> u{0.0, 0.0, 0.04};
      c.u_inf = turned ? std::array<double, 3>{-u[1], u[0], u[2]} : u;  // (x, y) → (−y, x)
      c.sponge_cells = 2;
      c.sponge_keeps_momentum = keep;
      Solver<D3Q19> s(c);
      for (int k = 2; k < 6; ++k)
        for (int j = 3; j < 6; ++j)
          for (int i = 4; i < 8; ++i) turned ? s.set_solid(ny - 1 - j, i, k, 0) : s.set_solid(i, j, k, 0);
      s.commit_geometry();
      s.initialize_uniform(1.0, c.u_inf);
      if (keep) {
        const std::array<double, 3> fo{-3e-5, 2e-5, 1e-5};
        s.set_uniform_force(turned ? std::array<double, 3>{-fo[1], fo[0], fo[2]} : fo);
      }
      s.run(60);
      return s.macroscopic_field();
    };
    const auto a = build(false), b = build(true);
    const double worst = quarter_turn_mismatch(a, b, nx, ny, nz);
    double moved = 0;
    for (const Macro& m : a) moved = std::max(moved, double(std::abs(m.ux)) + double(std::abs(m.uy)));
    EXPECT_LT(worst, 2e-6) << "keep_momentum " << keep;
    EXPECT_GT(moved, 1e-3) << "keep_momentum " << keep;  // the block has disturbed the stream
  }
}

// The open cells of the y and z faces' rows are written by the row-end kernel's vectorized open_row
// (the bulk loop skips those rows), the x faces' open cells by its end_cell, one cell at a time. A
// channel with an Inflow face (sheared profile) and an Outflow face, the other faces periodic, under
// a uniform force (the outflow's F/2ρ term) and a sponge, and its copy turned a quarter about z
// (x faces → y faces) must give the same flow to float round-off. `walls`: a solid floor (k = 0, rows
// the bulk loop skips as all solid) and a block on each open face, so that the turned copy's face
// rows mix open and solid cells (open_row's Mixed form). Returns the mismatch; `sheared` the largest
// u_z next to the inlet.
static double open_rows_mismatch(bool walls, double& sheared) {
  const int nx = 12, ny = 9, nz = 7;
  auto build = [&](bool turned) {
    SolverConfig c;
    c.extent = turned ? core::Extent3{ny, nx, nz} : core::Extent3{nx, ny, nz};
    c.tau = 0.6;
    c.faces.fill(FaceKind::Periodic);
    c.faces[turned ? 2 : 0] = FaceKind::Inflow;   // x− → y−
    c.faces[turned ? 3 : 1] = FaceKind::Outflow;  // x+ → y+
    const std::array<double, 3> u{0.03, 0.0, 0.0};
    c.u_inf = turned ? std::array<double, 3>{-u[1], u[0], u[2]} : u;  // (x, y) → (−y, x)
    c.sponge_cells = 2;
    Solver<D3Q19> s(c);
    auto solid = [&](int i, int j, int k) {
      turned ? s.set_solid(ny - 1 - j, i, k, 0) : s.set_solid(i, j, k, 0);
    };
    for (int k = 2; k < 5; ++k)
      for (int j = 3; j < 6; ++j)
        for (int i = 5; i < 7; ++i) solid(i, j, k);
    if (walls) {
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) solid(i, j, 0);
      for (int k = 2; k < 4; ++k)
        for (int j = 1; j < 3; ++j) solid(0, j, k), solid(1, j, k), solid(nx - 1, j + 4, k);
    }
    s.commit_geometry();
    // shear in y and z across the inlet: a cell (i, j, k) of the original is (ny−1−j, i, k) turned
    auto shear = [](int j, int k) {
      return std::array<double, 3>{0.004 * (j - 4), 0.003 * (j - 4), 0.002 * (k - 3)};
    };
    if (turned) {
      s.set_inflow_profile(2, [&](int i, int, int k) {
        const auto v = shear(ny - 1 - i, k);
        return std::array<double, 3>{-v[1], v[0], v[2]};
      });
    } else {
      s.set_inflow_profile(0, [&](int, int j, int k) { return shear(j, k); });
    }
    s.initialize_uniform(1.0, c.u_inf);
    const std::array<double, 3> fo{2e-5, 1e-5, -1e-5};
    s.set_uniform_force(turned ? std::array<double, 3>{-fo[1], fo[0], fo[2]} : fo);
    s.run(50);
    return s.macroscopic_field();
  };
  const auto a = build(false), b = build(true);
  sheared = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      sheared = std::max(sheared, double(std::abs(a[std::size_t(1 + nx * (j + ny * k))].uz)));
  return quarter_turn_mismatch(a, b, nx, ny, nz);
}

// 1.2e-7 measured. Faults planted in open_row were caught: Inflow's ρ not taken from the face state
// 3.6e-3, the profile's or the state's plane index off by one 1.5e-2 and 4.5e-3, the Outflow's F/2ρ
// term left out along the flow 4.4e-5 and across it 6.8e-6 (the smallest, hence the bound).
TEST(RowEnds, OpenRowsMatchTheXEndsUnderAQuarterTurn) {
  double sheared = 0;
  const double worst = open_rows_mismatch(false, sheared);
  EXPECT_LT(worst, 2e-6) << "worst " << worst;
  EXPECT_GT(sheared, 1e-3);  // the inlet's shear has reached the flow next to it
}

// The same with solid cells in the faces' rows and solid rows: 1.2e-7 measured. Faults planted: a
// mixed row's open cells left unwritten (and its solid ones written) 3.2e-2, the bulk loop skipped on
// every row with a solid cell 4.7e-2.
TEST(RowEnds, MixedOpenRowsAndSolidRowsMatchUnderAQuarterTurn) {
  double sheared = 0;
  const double worst = open_rows_mismatch(true, sheared);
  EXPECT_LT(worst, 2e-6) << "worst " << worst;
  EXPECT_GT(sheared, 1e-3);
}

// On the host the open y and z faces' rows are written after their inner row, their state and
// that of their open x-end cells found there from what the inner cells hold after their collision
// (RowEndStep::after_row, open_row_after, ends_after, state_after); with face_state_before_step the
// solver finds every face's state before the step instead (FacePrepass, FaceRowPrepass, and the x
// faces' before each row: a device's way). The two must give the same flow to float rounding, on
// both lattices. Three cases between them reach every path: (a) every face far field, u∞ oblique
// so that each axis has an inflow and an outflow face, a sponge towards the far field, a block on
// the y− and z+ faces (mixed rows), and the edge rows (y and z faces both: their inner row is the
// diagonal one), whose x ends are x-face cells; (b) y periodic (the inner rows of its edge rows
// wrap along y), z− an Inflow face with a sheared profile, z+ Outflow, a uniform force and the
// momentum-keeping sponge; (c) x periodic, so that the face rows' x ends are y and z face cells
// whose inner cell is the inner row's end cell, not yet updated. A state read from the wrong row or
// before undoing the collision differs by the flow's change per step, ~1e-4 here. Worst mismatch
// measured: 1.2e-7 in all six (one float step of ρ ≈ 1). Faults planted were caught (D3Q19; case
// a / b, or a / b / c for those planted after case c was added; – where the case cannot see it):
// the inner row's y wrap left out – / 7.9e-3, its pairs taken as unswapped 1.7e-1 / 1.4e-1, the
// edge rows not written 3.0e-2 / –, the state read from the face row itself 3.5e-2 / 2.4e-2, the
// sponge's blend not undone 9.9e-4 / 2.8e-5, F not undone – / 9.6e-5, the profile's index off by
// one – / 1.7e-3; the face rows' x ends not written 4.1e-2 / 3.5e-2 / 3.2e-2, their state not
// stored 9.5e-3 / 6.3e-3 / 1.0e-2, taken from the x-face cell itself 4.0e-3 / 3.1e-3 / –, the inner
// end cell's x wrap left out – / – / 1.1e-2. D3Q27 alike in each.
template <class L>
static double face_rows_mismatch(int variant, double& moved) {
  const int nx = 11, ny = 9, nz = 8;
  const auto g_index = [&](int i, int j, int k) { return i + nx * (j + ny * k); };
  auto build = [&](bool before) {
    SolverConfig c;
    c.extent = {nx, ny, nz};
    c.tau = 0.58;
    c.faces.fill(FaceKind::FarField);
    c.u_inf = {0.03, -0.02, 0.025};
    c.sponge_cells = 2;
    if (variant == 1) {
      c.faces[2] = c.faces[3] = FaceKind::Periodic;
      c.faces[4] = FaceKind::Inflow, c.faces[5] = FaceKind::Outflow;
      c.sponge_keeps_momentum = true;
    }
    if (variant == 2) c.faces[0] = c.faces[1] = FaceKind::Periodic;
    c.face_state_before_step = before;
    Solver<L> s(c);
    for (int k = 3; k < nz; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 4; i < 7; ++i) s.set_solid(i, j, k, 0);  // on the y− face and the z+ face
    s.commit_geometry();
    if (variant == 1)
      s.set_inflow_profile(4, [](int i, int j, int) {
        return std::array<double, 3>{0.003 * (j - 4), -0.002 * (i - 5), 0.002 * (j - 4)};
      });
    s.initialize_uniform(1.0, c.u_inf);
    if (variant == 1) s.set_uniform_force({2e-5, -1e-5, 3e-5});
    s.run(40);
    auto m = s.macroscopic_field();
    if (!before)  // how far the fluid's flow is from the uniform one it started from
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i)
            if (!s.is_solid(i, j, k))
              moved = std::max(moved, double(std::abs(m[std::size_t(g_index(i, j, k))].uz - c.u_inf[2])));
    return m;
  };
  moved = 0;
  const auto a = build(false), b = build(true);
  double worst = 0;
  for (std::size_t n = 0; n < a.size(); ++n)
    worst = std::max({worst, double(std::abs(a[n].rho - b[n].rho)), double(std::abs(a[n].ux - b[n].ux)),
                      double(std::abs(a[n].uy - b[n].uy)), double(std::abs(a[n].uz - b[n].uz))});
  return worst;
}

TEST(RowEnds, FaceRowsWrittenAfterTheirInnerRowMatchTheStateFoundBeforeTheStep) {
  for (const int variant : {0, 1, 2}) {
    double moved19 = 0, moved27 = 0;
    const double w19 = face_rows_mismatch<D3Q19>(variant, moved19);
    const double w27 = face_rows_mismatch<D3Q27>(variant, moved27);
    EXPECT_LT(w19, 2e-6) << "D3Q19, case " << variant;
    EXPECT_LT(w27, 2e-6) << "D3Q27, case " << variant;
    // the block has disturbed the stream
    EXPECT_GT(moved19, 1e-3) << "D3Q19, case " << variant;
    EXPECT_GT(moved27, 1e-3) << "D3Q27, case " << variant;
  }
}

// On the host the open cells store only the populations the interior reads (RowEndStep::put_open),
// but all of them where a wall link reads them (kRowStoresAll): a near-solid open cell (its own
// populations) and an open cell behind one's link (the interpolated bounce-back reads f*_d of the
// cell behind, links.hpp). The momentum exchange counts those links, so the ground's and a body's
// loads must be what they are when every open cell stores all (face_state_before_step, where the
// row-end kernel writes all 19 or 27, a device's way), to float rounding. A far-field frame over a
// sliding ground at a fractional height (q ≠ ½, so the cell behind is read), u∞ oblique, a block
// standing on the ground against the y− face. Returns the worst difference relative to the largest
// footprint value; `footprint` that value. Measured 5.2e-7 (D3Q19) and 6.2e-6 (D3Q27): the two ways'
// face states differ by float rounding (1.2e-7 in ρ and u, the tests above), which the footprint, a
// sum of population differences, carries over; the bound 1e-4 lies well between that and the faults
// planted, which were caught: the cells behind the links left out of kRowStoresAll 0.16 / 0.14,
// none of the open cells storing all 1.0 / 1.0.
template <class L>
static double open_wall_loads_mismatch(double& footprint) {
  const int nx = 12, ny = 10, nz = 9;
  struct Loads {
    std::vector<float> pressure;
    std::array<double, 3> ground, body;
  };
  auto build = [&](bool before) {
    SolverConfig c;
    c.extent = {nx, ny, nz};
    c.tau = 0.58;
    c.faces.fill(FaceKind::FarField);
    c.u_inf = {-0.03, 0.012, 0.006};
    c.sponge_cells = 2;
    c.face_state_before_step = before;
    Solver<L> s(c);
    for (int k = 3; k < 6; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 4; i < 7; ++i) s.set_solid(i, j, k, 1);  // on the ground, against the y− face
    s.set_ground(2.3, {-0.03, 0, 0});
    s.commit_geometry();
    s.initialize_uniform(1.0, c.u_inf);
    s.run(40);
    const auto gl = s.ground_loads();
    const auto bl = s.body_loads(1);
    return Loads{
        gl.pressure, {gl.force[0], gl.force[1], gl.force[2]}, {bl.force[0], bl.force[1], bl.force[2]}};
  };
  const Loads a = build(false), b = build(true);
  footprint = 0;
  for (float p : a.pressure) footprint = std::max(footprint, double(std::abs(p)));
  double worst = 0;
  for (std::size_t n = 0; n < a.pressure.size(); ++n)
    worst = std::max(worst, double(std::abs(a.pressure[n] - b.pressure[n])));
  for (int d = 0; d < 3; ++d)
    worst = std::max({worst, std::abs(a.ground[d] - b.ground[d]) / double(nx * ny),
                      std::abs(a.body[d] - b.body[d]) / double(nx * ny)});
  return worst / footprint;
}

TEST(RowEnds, OpenCellsThatWallLinksReadStoreAllTheirPopulations) {
  double p19 = 0, p27 = 0;
  const double w19 = open_wall_loads_mismatch<D3Q19>(p19), w27 = open_wall_loads_mismatch<D3Q27>(p27);
  EXPECT_LT(w19, 1e-4) << "D3Q19";
  EXPECT_LT(w27, 1e-4) << "D3Q27";
  EXPECT_GT(p19, 1e-4);  // the sliding ground and the block load the ground
  EXPECT_GT(p27, 1e-4);
}

#if defined(GYRO_OFFLOAD)
// Host and device agree (waLBerla-style equivalence test): the same case with walls, a moving
// body, open faces, sponge, LES, uniform and sparse forces, through the host backend and the offload
// backend. A missing map or update in the device path shows up as a mismatch.
template <class L>
void run_mixed_case(auto& s) {
  const auto& g = s.grid();
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) s.set_solid(i, j, 0, 0);
  for (int k = 3; k < 6; ++k)
    for (int j = 4; j < 7; ++j) s.set_solid(6, j, k, 2);
  s.set_wall_motion(2, {0.01, 0, 0}, {0, 0, 0.002}, {6, 5, 4});
  s.commit_geometry();
  s.initialize(test::random_field(0.03, 5));
  s.set_uniform_force({1e-5, 0, -2e-6});
  s.set_sparse_forces({g.linear(3, 3, 3), g.linear(10, 2, 6)}, {{1e-4f, 0, 0}, {0, -1e-4f, 2e-5f}});
  s.run(30);
}
TEST(HostDevice, SameStepOnBothBackends) {
  SolverConfig c;
  c.extent = {14, 9, 8};
  c.tau = 0.55;
  c.smagorinsky_c = 0.15;
  c.faces = {FaceKind::Inflow,   FaceKind::Outflow,  FaceKind::Periodic,
             FaceKind::Periodic, FaceKind::Periodic, FaceKind::Equilibrium};
  c.u_inf = {0.04, 0, 0};
  c.sponge_cells = 3;
  Solver<D3Q19, core::Host> h(c);
  Solver<D3Q19, core::Device> d(c);
  run_mixed_case<D3Q19>(h);
  run_mixed_case<D3Q19>(d);
  // what the fluid cells read: the host's open cells leave slots that nothing reads as they were
  const auto fh = test::fluid_populations<D3Q19>(h), fd = test::fluid_populations<D3Q19>(d);
  ASSERT_EQ(fh.size(), fd.size());
  double worst = 0;
  for (std::size_t q = 0; q < fh.size(); ++q) worst = std::max(worst, double(std::abs(fh[q] - fd[q])));
  EXPECT_LT(worst, 1e-6);
  const auto lh = h.body_loads(2), ld = d.body_loads(2);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(lh.force[a], ld.force[a], 1e-6);
  EXPECT_NEAR(h.total_mass(), d.total_mass(), 1e-6 * h.total_mass());
}
#endif
