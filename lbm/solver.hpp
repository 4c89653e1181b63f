#pragma once
/// lbm/solver.hpp — the lattice-Boltzmann solver: owns populations and flags in the backend's
/// memory, runs one step through the kernels of lbm/kernels.hpp, and reads results back.
/// All quantities here are in lattice units (dx = dt = 1, ρ0 = 1); core::LatticeUnits converts.
///
/// Memory per cell: Q·4 B populations (one copy, in-place streaming) + 4 B flags. The bulk step
/// moves Q·8 + 4 bytes per cell update (read and write every population once, read the flags).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/archive_fwd.hpp"
#include "core/backend.hpp"
#include "lbm/flags.hpp"
#include "lbm/kernels.hpp"

namespace gyro::lbm {

enum class CollisionKind { Bgk, Trt };

struct SolverConfig {
  core::Extent3 extent{16, 16, 16};
  double tau = 0.6;  // molecular relaxation time, ν = (τ − ½)/3; must exceed ½
  CollisionKind collision = CollisionKind::Trt;
  double trt_lambda = 3.0 / 16.0;
  double smagorinsky_c = 0.0;       // Smagorinsky constant C_s; 0 switches LES off
  std::array<FaceKind, 6> faces{};  // x−, x+, y−, y+, z−, z+ (default periodic)
  double rho_inf = 1.0;
  std::array<double, 3> u_inf{0, 0, 0};
  int sponge_cells = 0;          // sponge layer thickness in front of Outflow faces (0 = none)
  double sponge_strength = 0.1;  // relaxation rate towards the far field at the face
  bool sponge_inflow = false;    // the sponge also in front of Inflow faces (FarField ones included)
  // the sponge relaxes towards feq(ρ∞, j/ρ∞), j the cell's momentum, instead of feq(ρ∞, u∞): it damps
  // the density and the non-equilibrium part but takes no momentum out, for faces that a jet or a
  // wake crosses (hover), where the flow at the face is not u∞
  bool sponge_keeps_momentum = false;
  // the open faces' state (what Inflow and Outflow cells read of the cell one in) found before the
  // step on every face (FacePrepass, and the row-end kernel before each row), as a device finds it,
  // instead of after the inner cells' rows (the host's way, RowEndStep's x_after and rows_after):
  // the reference the tests compare the host's way with; the same flow to float rounding. Its
  // open cells store all their populations, as a device's do, not only those the interior reads
  // (RowEndStep::put_open)
  bool face_state_before_step = false;
  int watchdog_every = 100;  // steps between health checks (0 = never)
  double watchdog_rho_min = 0.7, watchdog_rho_max = 1.3;
};

/// Throws core::ConfigError naming the field and the allowed range.
void validate(const SolverConfig& c);

struct BodyLoads {
  std::array<double, 3> force{0, 0, 0};   // on the body, lattice units
  std::array<double, 3> moment{0, 0, 0};  // about the reference point
};

/// Wall-clock seconds spent in each part of the steps since the solver was built (or the last
/// reset_profile): what the benchmark reports as the boundaries' share of the step. Kernels return
/// only when done (host and device alike), so each span is the kernel's own time.
struct StepProfile {
  double bulk = 0;          // bulk rows and their x ends (row-end kernel, open x-end cells included)
  double face_prepass = 0;  // the state next to the open faces
  double link_prepass = 0;  // the populations that come back from the walls (every refresh)
  double special = 0;       // the special list and the sparse-force list
  long steps = 0;
};

struct Macro {
  float rho, ux, uy, uz;
};
static_assert(sizeof(Macro) == 4 * sizeof(float), "kernels write Macro as 4 packed floats");

template <class L, class B = core::DefaultBackend>
class Solver {
 public:
  using Lattice = L;
  using Backend = B;

  explicit Solver(const SolverConfig& config);

  const SolverConfig& config() const { return cfg_; }
  const Grid& grid() const { return grid_; }
  long step_count() const { return steps_; }

  // --- geometry: edit host flags, then commit ---------------------------------------------------
  /// Mark a cell solid with a material (0 = fixed wall, 1..7 bodies).
  void set_solid(int i, int j, int k, int material = 0);
  void set_fluid(int i, int j, int k);
  bool is_solid(int i, int j, int k) const;
  const std::vector<Flag>& host_flags() const { return flags_host_; }
  /// The sponge's relaxation rate at cell (i, j, k) in the next step (0 off the layer, and without
  /// a sponge): the value of the kernels' rate table, with this step's inflow/outflow faces.
  float sponge_rate(int i, int j, int k) const;
  /// Recompute derived flag bits (edges, open faces, near-solid, sponge), the special lists, and
  /// upload flags. Must be called after geometry edits and before stepping.
  void commit_geometry();
  void set_wall_motion(int material, std::array<double, 3> u, std::array<double, 3> omega = {0, 0, 0},
                       std::array<double, 3> centre = {0, 0, 0});
  /// The true surface of a material's solid cells (inside test in lattice coordinates): its links
  /// get interpolated bounce-back with the wall fraction found by bisection along each link. Without
  /// one the wall is half-way (q = ½). Takes effect at the next commit_geometry.
  void set_surface(int material, std::function<bool(const std::array<double, 3>&)> inside);
  /// What move_body changed: cells covered and uncovered, and the mass budget as the ground's
  /// (`measured` the domain's mass change, `expected` the refilled cells' mass minus the covered ones').
  struct BodyMove {
    long covered = 0, uncovered = 0;
    double measured = 0.0, expected = 0.0;
  };
  /// Moves body `material` (1 … kMaxMaterials − 2) to the cells whose centre lies inside `inside`
  /// (lattice coordinates, the test of voxelize), looking at the cells of the box [lo, hi] only: the
  /// body must lie in it before and after. Its wall takes the true surface of `inside`. A cell it
  /// leaves is refilled with the equilibrium at the mean ρ and u of its fluid neighbours (the wall's
  /// velocity there if it has none); a cell it covers is removed with its mass. Commits the geometry;
  /// a rotating body (a 6-DOF fuselage) calls it when it has turned far enough to change its cells.
  BodyMove move_body(int material, std::function<bool(const std::array<double, 3>&)> inside,
                     std::array<int, 3> lo, std::array<int, 3> hi);

  // --- the aircraft frame -------------------------------------------------------------------------
  /// Far field u∞ and frame acceleration a (lattice units): the uniform body force −ρ∞ a keeps the
  /// physics inertial in the accelerating frame. Cheap: call it every step.
  void set_frame(std::array<double, 3> u_inf, std::array<double, 3> a_frame);
  /// Ground plane z = z_g (lattice coordinates, cell centres at integers) of `material`, moving at u.
  /// Cells with centre at or below z_g are solid; the links that cross the plane get interpolated
  /// bounce-back with q = k − z_g. Moving it within a cell costs nothing; crossing a cell centre
  /// changes a layer of cells (refilled from the fluid above, or removed), and the mass this adds or
  /// removes is kept in ground_mass_change(). Below z = 0 the ground has left the domain and the z−
  /// face is the far field it was configured as.
  void set_ground(double z, std::array<double, 3> u, int material = kMaxMaterials - 1);
  int ground_layers() const { return ground_layers_; }
  /// Mass budget of the ground's layer changes so far: `measured` is Σ (domain mass after − before),
  /// `expected` the mass of the cells refilled minus that of the cells covered. Their difference is
  /// what the refill rule itself created or lost.
  struct GroundMassBudget {
    double measured = 0.0, expected = 0.0;
  };
  GroundMassBudget ground_mass_budget() const { return ground_mass_; }
  /// What the fluid does to the ground over the last step (momentum exchange), as gauge loads
  /// relative to the far-field pressure ρ∞ c_s²: `pressure` holds p − p∞ under each (i, j) column
  /// (nx·ny values, i fastest; 0 where no fluid touches the ground), `force` the total.
  struct GroundLoads {
    std::array<double, 3> force{0, 0, 0};
    std::vector<float> pressure;
  };
  GroundLoads ground_loads() const;
  /// Velocity added to u∞ on an Inflow or Equilibrium face, per face cell (i, j, k) (e.g. a parabolic
  /// profile, or a jet's nozzle in an Equilibrium face: a reservoir at ρ∞ and rest around it).
  void set_inflow_profile(int face, const std::function<std::array<double, 3>(int, int, int)>& profile);

  // --- state ------------------------------------------------------------------------------------
  void initialize_uniform(double rho, std::array<double, 3> u);
  /// Equilibrium at every cell from a (ρ, u) field given per cell.
  void initialize(const std::function<void(int, int, int, double&, std::array<double, 3>&)>& field);
  void set_uniform_force(std::array<double, 3> force_density);
  /// Sparse forces (lattice force density per cell). Replaces the previous list.
  void set_sparse_forces(std::vector<Index> cells, std::vector<std::array<float, 3>> forces);
  void set_far_field(double rho, std::array<double, 3> u);

  /// One LBM step. Runs the watchdog every `watchdog_every` steps (throws core::SimulationError).
  void step();
  void run(long n_steps) {
    for (long s = 0; s < n_steps; ++s) step();
  }

  // --- results ----------------------------------------------------------------------------------
  /// ρ and u at the listed cells (pre-collision state of the next step).
  std::vector<Macro> macroscopic(const std::vector<Index>& cells) const;
  /// ρ and u at every cell (solid cells: ρ = 1, u = 0), x fastest.
  std::vector<Macro> macroscopic_field() const;
  /// Trilinear interpolation at points in lattice coordinates (cell centres at integers).
  std::vector<Macro> sample(const std::vector<std::array<double, 3>>& points) const;
  /// Plane normal to `axis` (0, 1, 2) at cell index `index`: (n_a × n_b) values, first in-plane axis fastest.
  std::vector<Macro> slice(int axis, int index) const;
  /// Force and moment on the solid cells of `material`, by momentum exchange over the last step
  /// (Ladd 1994; Krüger et al., The Lattice Boltzmann Method, 2017, §11.4).
  BodyLoads body_loads(int material, std::array<double, 3> reference = {0, 0, 0}) const;
  /// Σρ over all non-solid cells.
  double total_mass() const;
  /// Watchdog now: throws core::SimulationError naming the step, the first bad cell and its state.
  void check_health() const;
  std::size_t special_cell_count() const { return std::size_t(special_count_); }
  const StepProfile& profile() const { return profile_; }
  void reset_profile() { profile_ = {}; }
  std::vector<float> populations_host() const;  // raw storage, for tests

  // --- checkpoints (issue 9) --------------------------------------------------------------------
  /// What a restart needs to go on bit-identically: populations, the flags (the ground's layers), the ground
  /// plane and its mass budget, wall motions, far field, uniform force, the sparse force list and the step
  /// count (its parity selects the streaming direction). Load into a solver built with the same configuration
  /// and geometry calls; the extent is checked.
  void save_state(core::ArchiveOut& ar) const;
  void load_state(core::ArchiveIn& ar);

 private:
  template <class Fn>
  void dispatch(bool odd, Fn&& fn) const;
  CollisionParams collision_params() const;
  /// MacroKernel over `cells` (device pointer, or null for every cell) into `out` (4 floats each).
  void macroscopic_into(const Index* cells, Index count, float* out) const;
  void add_sparse_half_force(const Index* cells, std::vector<Macro>& out) const;
  OpenFaces open_faces() const;
  /// The sponge of this step: sponge_layout's, with its rate table (built and sent when it changes).
  Sponge sponge(const OpenFaces& open) const;
  /// The sponge's thickness, strength, target and the faces that absorb in this step, no table.
  Sponge sponge_layout(const OpenFaces& open) const;
  /// The populations that come back from the walls put in place (LinkPrepass) if the state, the
  /// geometry or a wall's motion changed since: every step and readout goes through here first.
  void refresh_links() const;
  /// The wall links for a kernel, refreshed first.
  WallLinks links() const {
    refresh_links();
    return link_view();
  }
  WallLinks link_view() const;  // as they are, without the refresh
  /// Parity of the step that left the state in memory (initialize stores it as an odd one).
  bool last_step_odd() const { return (steps_ % 2) == 0; }
  void compute_link_fractions(const std::vector<Index>& near);
  /// Whether the link from cell (i, j, k) along c_q is a wall link: it ends in a solid, and it does
  /// not leave through an open face the cell lies on. Such a link wraps to the far side of the
  /// lattice (the ground's bottom layer, for the top face's cells), where no wall is: the open cell
  /// sends its face's equilibrium whatever would come back, so a wall link there would load the
  /// wall with a force that is not there and make the cell near-solid for nothing.
  bool is_wall_link(int i, int j, int k, int q) const;
  // moves the ground's links that fill whole rows [1, nx − 1) out of the sorted table, as rows
  std::vector<GroundLinkRow> take_ground_rows(std::vector<WallLink>& table) const;
  /// Whether the host writes the open y and z faces' rows after their inner rows (RowEndStep::
  /// rows_after), finding their state there, not in FaceRowPrepass: with 3 cells or more on every
  /// axis, where every face row's inner row is an interior row.
  bool face_rows_after() const {
    return !B::on_device && !cfg_.face_state_before_step && grid_.nx >= 3 && grid_.ny >= 3 && grid_.nz >= 3;
  }
  /// Bit f (x− 0, x+ 1) set where the x face's state is found by the row-end kernel: an open face
  /// that reads the inner cell (not Equilibrium), with an inner cell one in (nx ≥ 3).
  int x_face_state_by_rows() const {
    int bits = 0;
    for (int f = 0; f < 2; ++f)
      if (cfg_.faces[f] != FaceKind::Periodic && cfg_.faces[f] != FaceKind::Equilibrium && grid_.nx >= 3)
        bits |= 1 << f;
    return bits;
  }
  void refill(const std::vector<Index>& cells, const std::vector<Macro>& state);

  SolverConfig cfg_;
  Grid grid_;
  long steps_ = 0;
  std::array<float, 3> uniform_force_{0, 0, 0};
  WallMotion walls_;

  core::Buffer<float, B> f_;
  core::Buffer<Flag, B> flags_;
  std::vector<Flag> flags_host_;
  core::Buffer<std::uint8_t, B> row_types_;  // bit t: row (j, k) has a cell of type t between its x ends
  core::Buffer<Index, B> special_;
  Index special_count_ = 0;
  core::Buffer<Index, B> near_solid_;
  std::vector<Index> near_host_;  // the same list on the host
  Index near_solid_count_ = 0;
  core::Buffer<float, B> link_q_;         // Q per near-solid cell
  core::Buffer<WallLink, B> wall_links_;  // the wall links not in ground_rows_, for the pre-pass
  Index wall_link_count_ = 0;
  core::Buffer<GroundLinkRow, B> ground_rows_;  // the ground's links by rows (GroundRowPrepass)
  int ground_row_count_ = 0;
  mutable bool links_stale_ = true;
  std::array<std::function<bool(const std::array<double, 3>&)>, kMaxMaterials> surfaces_{};
  GroundPlane ground_;
  int ground_layers_ = 0;
  // a fluid cell whose link up into the ground crosses a periodic z axis (−1: none); step() refuses
  // to run with one, since the ground's wall fraction k − z_g assumes links from above
  Index ground_wrap_cell_ = -1;
  GroundMassBudget ground_mass_;
  std::vector<Index> forced_host_;
  std::vector<float> forced_values_host_;
  core::Buffer<Index, B> forced_cells_;
  core::Buffer<float, B> forced_values_;
  Index forced_count_ = 0;
  core::Buffer<Index, B> face_entries_;
  Index face_entry_count_ = 0;
  core::Buffer<Index, B> face_rows_;  // the y and z faces' rows for FaceRowPrepass
  Index face_row_count_ = 0;
  core::Buffer<float, B> face_state_;
  // the sponge's rate table (Sponge::rates) and the x faces' skips it was made for: a cache of the
  // configuration and the faces' inflow/outflow choice, refreshed by sponge()
  mutable core::Buffer<float, B> sponge_rates_;
  mutable std::array<int, 2> sponge_rates_key_{};
  core::Buffer<float, B> face_profile_;
  bool has_profile_ = false;
  std::array<Index, 6> face_offset_{};
  Index face_cells_ = 0;
  bool geometry_committed_ = false;
  mutable StepProfile profile_;
};

// an offload build defines no Solver<D3Q27, Host> (lbm/CMakeLists.txt): a use of it fails to link
extern template class Solver<D3Q19, core::Host>;
extern template class Solver<D3Q27, core::Host>;
#if defined(GYRO_OFFLOAD)
extern template class Solver<D3Q19, core::Device>;
extern template class Solver<D3Q27, core::Device>;
#endif

}  // namespace gyro::lbm
