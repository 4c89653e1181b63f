#pragma once
/// lbm/solver_impl.hpp — the member functions of lbm::Solver, included by the one translation unit
/// per lattice (solver_d3q19.cpp, solver_d3q27.cpp) that instantiates them: the kernels of the two
/// lattices are the largest compile of the project and build in parallel this way.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <type_traits>
#include <utility>

#include "core/archive.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "lbm/readout.hpp"
#include "lbm/solver.hpp"

namespace gyro::lbm {

namespace {
using TimePoint = std::chrono::steady_clock::time_point;
inline TimePoint now() { return std::chrono::steady_clock::now(); }
inline double since(TimePoint t0) { return std::chrono::duration<double>(now() - t0).count(); }
}  // namespace

using core::ConfigError;
using core::fmt;

namespace detail {
/// fn.template operator()<B>() with the run-time flag b made a template argument.
template <class Fn>
decltype(auto) with_flag(bool b, Fn&& fn) {
  return b ? fn.template operator()<true>() : fn.template operator()<false>();
}
/// The same for the parity of a step.
template <class Fn>
decltype(auto) with_parity(bool odd, Fn&& fn) {
  return with_flag(odd, std::forward<Fn>(fn));
}

/// GYRO_FEW_KERNELS (the sanitizer build and the CI's GPU compile check, lbm/CMakeLists.txt): the
/// step compiles only the variants that do the most arithmetic — LES on (its constant 0 without LES:
/// ω is then the set rate to within a few ulps) and the Guo terms on (a zero force where there is
/// none) — and both parities and sponge modes. Their loads and stores, what the sanitizers check, are
/// those of the variants left out, which differ only in arithmetic; 6 variants per lattice instead of
/// 16. The 10 left out are these 6 with the LES or Guo terms compiled out (`collide`), so the 6 hold
/// all of the kernels' code: what a compile check needs.
#if defined(GYRO_FEW_KERNELS)
inline constexpr bool kFewKernels = true;
#else
inline constexpr bool kFewKernels = false;
#endif
/// The 6 variants for backend B, and for a backend that is not the build's default: in an offload
/// build the host solver is only the reference that the host-against-device test compares with
/// (HostDevice.*, LES, sponge and force on: one of the 6), and its 16 variants are compiled and
/// tested by every other build; with 6 its file compiled in 22 s of CPU instead of 36 s (clang,
/// offload-host, 2026-12-21).
template <class B>
inline constexpr bool kFewKernelsFor = kFewKernels || !std::is_same_v<B, core::DefaultBackend>;
}  // namespace detail
using detail::with_flag;
using detail::with_parity;

template <class L, class B>
Solver<L, B>::Solver(const SolverConfig& config)
    : cfg_(config),
      grid_(Grid::make(config.extent)),
      f_(Index(L::Q) * grid_.slot),
      flags_(config.extent.cells()),
      flags_host_(std::size_t(config.extent.cells()), kFluid) {
  validate(cfg_);
  commit_geometry();
  initialize_uniform(cfg_.rho_inf, cfg_.u_inf);
}

template <class L, class B>
template <class Fn>
void Solver<L, B>::dispatch(bool odd, Fn&& fn) const {
  // BGK and TRT share the kernels (collide: BGK is TRT with ω− = ω+, CollisionParams::bgk)
  if constexpr (detail::kFewKernelsFor<B>) {
    with_parity(odd, [&]<bool Odd>() { fn.template operator()<true, Odd>(); });
  } else {
    with_flag(cfg_.smagorinsky_c > 0.0,
              [&]<bool Les>() { with_parity(odd, [&]<bool Odd>() { fn.template operator()<Les, Odd>(); }); });
  }
}

template <class L, class B>
CollisionParams Solver<L, B>::collision_params() const {
  CollisionParams p;
  p.omega = float(1.0 / cfg_.tau);
  p.trt_lambda = float(cfg_.trt_lambda);
  p.bgk = cfg_.collision == CollisionKind::Bgk;
  p.les_k = float(18.0 * std::sqrt(2.0) * cfg_.smagorinsky_c * cfg_.smagorinsky_c);
  for (int a = 0; a < 3; ++a) p.force[a] = uniform_force_[a];
  return p;
}

template <class L, class B>
OpenFaces Solver<L, B>::open_faces() const {
  OpenFaces o;
  for (int f = 0; f < 6; ++f) {
    o.kind[f] = int(cfg_.faces[f]);
    if (cfg_.faces[f] == FaceKind::FarField) {
      // outward normal of face f is ±e_(f/2): u∞ enters through it when u∞·n < 0
      const double un = (f & 1) ? cfg_.u_inf[f / 2] : -cfg_.u_inf[f / 2];
      o.kind[f] = int(un < 0.0 ? FaceKind::Inflow : FaceKind::Outflow);
    }
    if (f == 4 && ground_layers_ > 0) o.kind[f] = int(FaceKind::Periodic);  // under the ground
    o.offset[f] = face_offset_[f];
    o.any = o.any || o.kind[f] != 0;
  }
  o.rho_inf = float(cfg_.rho_inf);
  for (int a = 0; a < 3; ++a) o.u_inf[a] = float(cfg_.u_inf[a]);
  o.state = face_state_.data();
  o.profile = has_profile_ ? face_profile_.data() : nullptr;
  return o;
}

template <class L, class B>
Sponge Solver<L, B>::sponge_layout(const OpenFaces& open) const {
  // the faces that absorb, with this step's inflow/outflow choice of the far-field faces
  Sponge b;
  b.thickness = std::max(cfg_.sponge_cells, 1);
  b.inv_thickness = 1.0f / float(b.thickness);
  b.strength = cfg_.sponge_cells > 0 ? float(cfg_.sponge_strength) : 0.0f;
  const Index beyond = std::max({grid_.nx, grid_.ny, grid_.nz}) + b.thickness;
  for (int a = 0; a < 6; ++a) {
    const bool absorbs = open.kind[a] == int(FaceKind::Outflow) ||
                         (cfg_.sponge_inflow && open.kind[a] == int(FaceKind::Inflow));
    b.skip[a] = absorbs ? 0 : int(beyond);
  }
  b.target = BlendTarget::far_field(open.rho_inf, open.u_inf[0], open.u_inf[1], open.u_inf[2]);
  b.keep_momentum = cfg_.sponge_keeps_momentum;
  return b;
}

template <class L, class B>
float Solver<L, B>::sponge_rate(int i, int j, int k) const {
  if (cfg_.sponge_cells <= 0) return 0.0f;
  const Sponge b = sponge_layout(open_faces());
  return b.rate_at(grid_.nx, b.row_class(grid_, j, k), i);  // what the table holds (sponge)
}

template <class L, class B>
Sponge Solver<L, B>::sponge(const OpenFaces& open) const {
  Sponge b = sponge_layout(open);
  // the rate table, rebuilt and sent to the backend only when what it depends on changed: the x
  // faces' choice of inflow or outflow (their skip); thickness, strength and nx are the configuration's
  const std::array<int, 2> key{b.skip[0], b.skip[1]};
  if (sponge_rates_.size() == 0 || key != sponge_rates_key_) {
    const int nx = grid_.nx;
    std::vector<float> rates(std::size_t(b.thickness + 1) * std::size_t(nx));
    for (int c = 0; c <= b.thickness; ++c)
      for (int i = 0; i < nx; ++i)
        rates[std::size_t(c) * std::size_t(nx) + std::size_t(i)] = b.rate_at(nx, c, i);
    if (sponge_rates_.size() != Index(rates.size()))
      sponge_rates_ = core::Buffer<float, B>(Index(rates.size()));
    sponge_rates_.copy_from_host(rates.data(), Index(rates.size()));
    sponge_rates_key_ = key;
  }
  b.rates = sponge_rates_.data();
  return b;
}

template <class L, class B>
void Solver<L, B>::refresh_links() const {
  if (links_stale_) {
    // the links are a cache of the state: recompute what comes back from the walls (LinkPrepass)
    links_stale_ = false;
    const TimePoint t0 = now();
    with_parity(last_step_odd(), [&]<bool LastOdd>() {
      // it writes into the populations' wall slots, which hold nothing of the state (links.hpp)
      if (wall_link_count_ > 0) {
        LinkPrepass<L, LastOdd> k{f_.data(), wall_links_.data(), grid_.slot, ground_, walls_};
        core::for_each_index(B{}, wall_link_count_, k);
      }
      if (ground_row_count_ > 0) {
        GroundRowPrepass<L, LastOdd> k{f_.data(), ground_rows_.data(), ground_, walls_};
        core::for_each_cell(B{}, core::Box3{{1, 0, 0}, {grid_.nx - 1, ground_row_count_, 1}}, k);
      }
    });
    profile_.link_prepass += since(t0);
  }
}

template <class L, class B>
WallLinks Solver<L, B>::link_view() const {
  return WallLinks{near_solid_.data(), link_q_.data(), near_solid_count_, ground_};
}

template <class L, class B>
bool Solver<L, B>::is_wall_link(int i, int j, int k, int q) const {
  const Grid& g = grid_;
  if (flag_type(flags_host_[std::size_t(g.neighbour(i, j, k, L::cx(q), L::cy(q), L::cz(q)))]) != kSolid)
    return false;
  const int x[3] = {i, j, k}, n[3] = {g.nx, g.ny, g.nz}, c[3] = {L::cx(q), L::cy(q), L::cz(q)};
  for (int a = 0; a < 3; ++a) {
    if (c[a] < 0 && x[a] == 0 && cfg_.faces[2 * a] != FaceKind::Periodic) return false;
    if (c[a] > 0 && x[a] == n[a] - 1 && cfg_.faces[2 * a + 1] != FaceKind::Periodic) return false;
  }
  return true;
}

template <class L, class B>
void Solver<L, B>::compute_link_fractions(const std::vector<Index>& near) {
  const Grid& g = grid_;
  std::vector<float> q(near.size() * L::Q, 0.5f);
  std::vector<WallLink> table;
  ground_wrap_cell_ = -1;
  for (std::size_t m = 0; m < near.size(); ++m) {
    int i, j, k;
    g.coords(near[m], i, j, k);
    for (int d = 1; d < L::Q; ++d) {
      if (!is_wall_link(i, j, k, d)) continue;
      const Index ahead = g.neighbour(i, j, k, L::cx(d), L::cy(d), L::cz(d));
      const Flag fb = flags_host_[std::size_t(ahead)];
      // the ground fills the bottom layers, so a link up into it crosses the z axis's wrap; from a
      // fluid cell (a periodic z axis) its wall fraction k − z_g would be wrong. An open top face's
      // cells have no such link (is_wall_link); an open side face's cell takes its equilibrium
      // whatever such a link returns
      if (flag_material(fb) == ground_.material && L::cz(d) > 0 &&
          flag_type(flags_host_[std::size_t(near[m])]) != kOpen && ground_wrap_cell_ < 0)
        ground_wrap_cell_ = near[m];
      const Index behind = g.neighbour(i, j, k, -L::cx(d), -L::cy(d), -L::cz(d));
      const int gap = flag_type(flags_host_[std::size_t(behind)]) == kSolid;
      table.push_back(
          {near[m], ahead, behind, i, j, k, std::int16_t(d), std::int16_t(flag_material(fb)), 0.5f, gap});
      const auto& inside = surfaces_[std::size_t(flag_material(fb))];
      if (!inside) continue;
      // bisection on t in (0, 1] for the first point inside along x_n + t c_d (x_n is outside)
      const std::array<double, 3> x{double(i), double(j), double(k)};
      const std::array<double, 3> c{double(L::cx(d)), double(L::cy(d)), double(L::cz(d))};
      auto at = [&](double t) {
        return std::array<double, 3>{x[0] + t * c[0], x[1] + t * c[1], x[2] + t * c[2]};
      };
      if (inside(at(0.0)) || !inside(at(1.0))) continue;  // voxel and surface disagree: half-way
      double lo = 0.0, hi = 1.0;
      for (int it = 0; it < 30; ++it) {
        const double mid = 0.5 * (lo + hi);
        (inside(at(mid)) ? hi : lo) = mid;
      }
      q[m * L::Q + std::size_t(d)] = float(0.5 * (lo + hi));
      table.back().q = q[m * L::Q + std::size_t(d)];
    }
  }
  link_q_ = core::Buffer<float, B>(Index(q.size()));
  link_q_.copy_from_host(q.data(), Index(q.size()));
  // by direction, then cell: neighbouring links of the pre-pass touch neighbouring addresses
  std::sort(table.begin(), table.end(),
            [](const WallLink& a, const WallLink& b) { return a.d != b.d ? a.d < b.d : a.n < b.n; });
  const std::vector<GroundLinkRow> rows = take_ground_rows(table);
  ground_row_count_ = int(rows.size());
  ground_rows_ = core::Buffer<GroundLinkRow, B>(Index(rows.size()));
  ground_rows_.copy_from_host(rows.data(), Index(rows.size()));
  wall_link_count_ = Index(table.size());
  wall_links_ = core::Buffer<WallLink, B>(wall_link_count_);
  wall_links_.copy_from_host(table.data(), wall_link_count_);
}

template <class L, class B>
std::vector<GroundLinkRow> Solver<L, B>::take_ground_rows(std::vector<WallLink>& table) const {
  // the table is sorted by direction, then cell: a row's links are consecutive in it
  const Grid& g = grid_;
  const int len = g.nx - 2;
  std::vector<GroundLinkRow> rows;
  if (ground_.material < 0 || len < 1) return rows;
  // a link that continues first's row: same direction and row, the ground, no gap, the same offsets
  auto regular = [&](const WallLink& l, const WallLink& first) {
    return l.material == ground_.material && !l.gap && l.d == first.d && l.j == first.j && l.k == first.k &&
           l.ahead - l.n == first.ahead - first.n && l.behind - l.n == first.behind - first.n;
  };
  std::vector<WallLink> rest;
  rest.reserve(table.size());
  for (std::size_t a = 0; a < table.size();) {
    const WallLink& first = table[a];
    const bool starts = first.i == 1 && first.material == ground_.material && !first.gap;
    std::size_t b = a + 1;
    if (starts)
      while (b < table.size() && b - a < std::size_t(len) && table[b].i == first.i + int(b - a) &&
             regular(table[b], first))
        ++b;
    if (starts && b - a == std::size_t(len)) {
      rows.push_back(GroundLinkRow::make(g.slot, first.n - 1, first.ahead - first.n, first.behind - first.n,
                                         first.j, first.k, first.d));
    } else {
      rest.insert(rest.end(), table.begin() + std::ptrdiff_t(a), table.begin() + std::ptrdiff_t(b));
    }
    a = b;
  }
  table.swap(rest);
  return rows;
}

template <class L, class B>
void Solver<L, B>::set_surface(int material, std::function<bool(const std::array<double, 3>&)> inside) {
  if (material < 0 || material >= kMaxMaterials)
    throw ConfigError(fmt("solver: material {}; allowed: 0 … {}", material, kMaxMaterials - 1));
  surfaces_[std::size_t(material)] = std::move(inside);
  geometry_committed_ = false;
}

template <class L, class B>
void Solver<L, B>::set_solid(int i, int j, int k, int material) {
  if (material < 0 || material >= kMaxMaterials)
    throw ConfigError(fmt("solver: material {}; allowed: 0 … {}", material, kMaxMaterials - 1));
  flags_host_[std::size_t(grid_.linear(i, j, k))] = solid_flag(material);
  geometry_committed_ = false;
}

template <class L, class B>
void Solver<L, B>::set_fluid(int i, int j, int k) {
  flags_host_[std::size_t(grid_.linear(i, j, k))] = kFluid;
  geometry_committed_ = false;
}

template <class L, class B>
bool Solver<L, B>::is_solid(int i, int j, int k) const {
  return flag_type(flags_host_[std::size_t(grid_.linear(i, j, k))]) == kSolid;
}

template <class L, class B>
void Solver<L, B>::commit_geometry() {
  const Grid& g = grid_;
  const int n[3] = {g.nx, g.ny, g.nz};
  bool open[6];
  bool absorbs[6];  // faces with a sponge in front: outflows and far fields not under the ground
  for (int f = 0; f < 6; ++f) {
    open[f] = cfg_.faces[f] != FaceKind::Periodic;
    absorbs[f] = cfg_.faces[f] == FaceKind::Outflow || cfg_.faces[f] == FaceKind::FarField ||
                 (cfg_.sponge_inflow && cfg_.faces[f] == FaceKind::Inflow);
  }
  if (ground_layers_ > 0) absorbs[4] = false;

  std::vector<Index> special, near;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const Index c = g.linear(i, j, k);
        Flag& fl = flags_host_[std::size_t(c)];
        if (flag_type(fl) == kSolid) continue;
        const int x[3] = {i, j, k};
        fl = kFluid;
        int dist = 1 << 30;
        for (int a = 0; a < 3; ++a) {
          if (a == 0 && n[a] > 1 && (x[a] == 0 || x[a] == n[a] - 1)) fl |= kEdge;  // x-row ends only
          if (open[2 * a] && x[a] == 0) fl = Flag((fl & ~kTypeMask) | kOpen);
          if (open[2 * a + 1] && x[a] == n[a] - 1) fl = Flag((fl & ~kTypeMask) | kOpen);
          if (absorbs[2 * a]) dist = std::min(dist, x[a]);
          if (absorbs[2 * a + 1]) dist = std::min(dist, n[a] - 1 - x[a]);
        }
        if (flag_type(fl) == kFluid && dist < cfg_.sponge_cells) fl |= kSponge;
        for (int q = 1; q < L::Q; ++q)
          if (is_wall_link(i, j, k, q)) {
            fl |= kNearSolid;
            break;
          }
        // the row ends do the x edges, and the open cells of the y and z faces' rows (RowEndStep)
        if (is_static_special(fl) && !(fl & kEdge) && flag_type(fl) != kOpen) special.push_back(c);
        if (fl & kNearSolid) near.push_back(c);
      }
  // the forced bit survives geometry changes
  for (Index c : forced_host_) {
    Flag& fl = flags_host_[std::size_t(c)];
    if (flag_type(fl) != kSolid) fl |= kForced;
  }

  flags_.copy_from_host(flags_host_.data(), Index(flags_host_.size()));
  // per row, the cell types between its x ends (RowEndStep::begin skips the solid rows' bulk loop)
  std::vector<std::uint8_t> types(std::size_t(g.ny) * g.nz, 0);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 1; i < g.nx - 1; ++i)
        types[std::size_t(j + g.ny * k)] |= 1u << flag_type(flags_host_[std::size_t(g.linear(i, j, k))]);
  // and the open cells a wall link reads, which store all their populations (kRowStoresAll): a
  // near-solid open cell, and the open cell behind each of its links (n − c_d)
  const auto stores_all = [&](Index c) {
    if (flag_type(flags_host_[std::size_t(c)]) != kOpen) return;
    int i, j, k;
    g.coords(c, i, j, k);
    types[std::size_t(j + g.ny * k)] |=
        i == 0 ? row_end_stores_all(0) : (i == g.nx - 1 ? row_end_stores_all(1) : kRowStoresAll);
  };
  for (Index c : near) {
    if (flag_type(flags_host_[std::size_t(c)]) != kOpen) continue;
    stores_all(c);
    int i, j, k;
    g.coords(c, i, j, k);
    for (int q = 1; q < L::Q; ++q)
      if (is_wall_link(i, j, k, q)) stores_all(g.neighbour(i, j, k, -L::cx(q), -L::cy(q), -L::cz(q)));
  }
  row_types_ = core::Buffer<std::uint8_t, B>(Index(types.size()));
  row_types_.copy_from_host(types.data(), Index(types.size()));
  special_count_ = Index(special.size());
  special_ = core::Buffer<Index, B>(special_count_);
  special_.copy_from_host(special.data(), special_count_);
  near_solid_count_ = Index(near.size());
  near_solid_ = core::Buffer<Index, B>(near_solid_count_);
  near_solid_.copy_from_host(near.data(), near_solid_count_);
  compute_link_fractions(near);
  near_host_ = std::move(near);

  // face planes of the open faces that need the neighbour state
  std::vector<Index> entries, rows;
  // the face whose state a cell reads, as the kernels find it (under the ground the bottom face is
  // none, but its cells there are solid and listed by no face)
  const OpenFaces faces = open_faces();
  const auto reads_face = [&](const int(&x)[3]) {
    Index plane = 0;
    return faces.face_of(g, x[0], x[1], x[2], plane);
  };
  const int x_rows = x_face_state_by_rows();
  const bool rows_after = face_rows_after();
  Index offset = 0;
  for (int f = 0; f < 6; ++f) {
    face_offset_[f] = offset;
    if (!open[f]) continue;
    const int a = f / 2;
    const Index plane = a == 0 ? Index(g.ny) * g.nz : (a == 1 ? Index(g.nx) * g.nz : Index(g.nx) * g.ny);
    if (cfg_.faces[f] != FaceKind::Equilibrium)
      for (Index p = 0; p < plane; ++p) {
        int x[3];
        const int b1 = a == 0 ? 1 : 0, b2 = a == 2 ? 1 : 2;
        x[a] = (f & 1) ? n[a] - 1 : 0;
        x[b1] = int(p % n[b1]), x[b2] = int(p / n[b1]);
        // a solid face cell (the ground's layers, a body) sends nothing: no state to read for it; the
        // list is rebuilt here whenever the geometry changes
        if (flag_type(flags_host_[std::size_t(g.linear(x[0], x[1], x[2]))]) == kSolid) continue;
        // an edge or corner cell takes the state of the first open face it lies on (OpenFaces::face_of):
        // none is read from the later ones (a third of the entries of the aircraft frame, whose x-end
        // cells of the y and z faces are the x faces')
        if (reads_face(x) != f) continue;
        // the x faces off their edges: the row-end kernel finds it (RowEndStep::begin)
        if (((x_rows >> f) & 1) && x[1] >= 1 && x[1] <= n[1] - 2 && x[2] >= 1 && x[2] <= n[2] - 2) continue;
        // the y and z faces between the x ends: FaceRowPrepass, a row at a time
        if (a > 0 && x[0] >= 1 && x[0] <= n[0] - 2) continue;
        // the x ends of the y and z faces' rows, where those are written after their inner rows
        // (RowEndStep::ends_after)
        if (rows_after && (x[0] == 0 || x[0] == n[0] - 1) && faces.row_face(g, x[1], x[2]) >= 0) continue;
        entries.push_back((p << 3) | f);
      }
    // the rows of a y or z face, but those solid throughout
    if (a > 0 && cfg_.faces[f] != FaceKind::Equilibrium && g.nx >= 3)
      for (int r = 0; r < n[a == 1 ? 2 : 1]; ++r) {
        const int j = a == 1 ? ((f & 1) ? g.ny - 1 : 0) : r, k = a == 2 ? ((f & 1) ? g.nz - 1 : 0) : r;
        const int x[3] = {1, j, k};  // its cells between the x ends are on the same faces as this one
        if ((types[std::size_t(j + g.ny * k)] & kRowTypeBits) != 1u << kSolid && reads_face(x) == f)
          rows.push_back((Index(r) << 3) | f);
      }
    offset += plane;
  }
  if (offset != face_cells_) {
    face_cells_ = offset;
    face_state_ = core::Buffer<float, B>(4 * face_cells_);
    std::vector<float> init(std::size_t(4 * face_cells_));
    for (Index p = 0; p < face_cells_; ++p) {
      init[std::size_t(4 * p)] = float(cfg_.rho_inf);
      for (int a = 0; a < 3; ++a) init[std::size_t(4 * p + 1 + a)] = float(cfg_.u_inf[a]);
    }
    face_state_.copy_from_host(init.data(), Index(init.size()));
    has_profile_ = false;
  }
  face_entry_count_ = Index(entries.size());
  face_entries_ = core::Buffer<Index, B>(face_entry_count_);
  face_entries_.copy_from_host(entries.data(), face_entry_count_);
  face_row_count_ = Index(rows.size());
  face_rows_ = core::Buffer<Index, B>(face_row_count_);
  face_rows_.copy_from_host(rows.data(), face_row_count_);
  geometry_committed_ = true;
  links_stale_ = true;
}

template <class L, class B>
void Solver<L, B>::set_wall_motion(int material, std::array<double, 3> u, std::array<double, 3> omega,
                                   std::array<double, 3> centre) {
  if (material < 0 || material >= kMaxMaterials)
    throw ConfigError(fmt("solver: material {}; allowed: 0 … {}", material, kMaxMaterials - 1));
  bool moving = false;
  for (int a = 0; a < 3; ++a) {
    walls_.u[material][a] = float(u[a]);
    walls_.omega[material][a] = float(omega[a]);
    walls_.centre[material][a] = float(centre[a]);
    moving = moving || u[a] != 0.0 || omega[a] != 0.0;
  }
  walls_.moving[material] = moving;
  links_stale_ = true;
}

template <class L, class B>
void Solver<L, B>::set_inflow_profile(int face,
                                      const std::function<std::array<double, 3>(int, int, int)>& profile) {
  if (face < 0 || face > 5 ||
      (cfg_.faces[face] != FaceKind::Inflow && cfg_.faces[face] != FaceKind::Equilibrium))
    throw ConfigError(
        fmt("solver: inflow profile on face {}, which is neither an Inflow nor an Equilibrium face", face));
  std::vector<float> host(std::size_t(3 * face_cells_), 0.0f);
  if (has_profile_) face_profile_.copy_to_host(host.data(), Index(host.size()));
  const Grid& g = grid_;
  const int a = face / 2;
  const int fixed = (face & 1) ? (a == 0 ? g.nx : (a == 1 ? g.ny : g.nz)) - 1 : 0;
  const int n1 = a == 0 ? g.ny : g.nx, n2 = a == 2 ? g.ny : g.nz;
  for (int v = 0; v < n2; ++v)
    for (int u = 0; u < n1; ++u) {
      int i = u, j = v, k = fixed;
      if (a == 0) i = fixed, j = u, k = v;
      if (a == 1) i = u, j = fixed, k = v;
      const auto p = profile(i, j, k);
      const Index idx = face_offset_[face] + u + Index(n1) * v;
      for (int c = 0; c < 3; ++c) host[std::size_t(3 * idx + c)] = float(p[c]);
    }
  if (!has_profile_) face_profile_ = core::Buffer<float, B>(3 * face_cells_);
  face_profile_.copy_from_host(host.data(), Index(host.size()));
  has_profile_ = true;
}

template <class L, class B>
void Solver<L, B>::initialize_uniform(double rho, std::array<double, 3> u) {
  initialize([&](int, int, int, double& r, std::array<double, 3>& v) { r = rho, v = u; });
}

template <class L, class B>
void Solver<L, B>::initialize(
    const std::function<void(int, int, int, double&, std::array<double, 3>&)>& field) {
  const Grid& g = grid_;
  std::vector<float> host(std::size_t(f_.size()), 0.0f);  // the slots' pads stay 0
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        double rho = 1.0;
        std::array<double, 3> u{0, 0, 0};
        if (flag_type(flags_host_[std::size_t(g.linear(i, j, k))]) != kSolid) field(i, j, k, rho, u);
        float fs[L::Q];
        equilibrium<L>(float(rho - 1.0), float(u[0]), float(u[1]), float(u[2]), fs);
        // stored as if the previous step had been odd: step 0 is even
        write_cell<L, true>(host.data(), g, i, j, k, fs);
      }
  f_.copy_from_host(host.data(), Index(host.size()));
  steps_ = 0;
  links_stale_ = true;
}

template <class L, class B>
void Solver<L, B>::set_uniform_force(std::array<double, 3> force_density) {
  for (int a = 0; a < 3; ++a) uniform_force_[a] = float(force_density[a]);
}

template <class L, class B>
void Solver<L, B>::set_sparse_forces(std::vector<Index> cells, std::vector<std::array<float, 3>> forces) {
  if (cells.size() != forces.size())
    throw ConfigError(fmt("solver: {} force cells but {} force vectors", cells.size(), forces.size()));
  // sort by cell and merge duplicates (the spreading of several points may reach the same cell)
  std::vector<std::size_t> order(cells.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cells[a] < cells[b]; });
  std::vector<Index> c;
  std::vector<float> v;
  for (std::size_t o : order) {
    if (cells[o] < 0 || cells[o] >= grid_.n_cells)
      throw ConfigError(fmt("solver: sparse force at cell {} outside 0 … {}", cells[o], grid_.n_cells - 1));
    if (!c.empty() && c.back() == cells[o]) {
      for (int a = 0; a < 3; ++a) v[v.size() - 3 + a] += forces[o][a];
    } else {
      c.push_back(cells[o]);
      for (int a = 0; a < 3; ++a) v.push_back(forces[o][a]);
    }
  }
  for (Index old : forced_host_) flags_host_[std::size_t(old)] &= Flag(~kForced);
  for (Index n : c)
    if (flag_type(flags_host_[std::size_t(n)]) != kSolid) flags_host_[std::size_t(n)] |= kForced;
  // only the changed bytes travel: old and new forced cells, applied by a sparse kernel
  std::vector<Index> changed(forced_host_);
  changed.insert(changed.end(), c.begin(), c.end());
  std::vector<Flag> values(changed.size());
  for (std::size_t m = 0; m < changed.size(); ++m) values[m] = flags_host_[std::size_t(changed[m])];
  const Index n_changed = Index(changed.size());
  core::Buffer<Index, B> dev_cells(n_changed);
  core::Buffer<Flag, B> dev_values(n_changed);
  dev_cells.copy_from_host(changed.data(), n_changed);
  dev_values.copy_from_host(values.data(), n_changed);
  core::for_each_index(B{}, n_changed, FlagUpdate{flags_.data(), dev_cells.data(), dev_values.data()});
  forced_host_ = c;
  forced_values_host_ = v;
  forced_count_ = Index(c.size());
  if (forced_cells_.size() < forced_count_) {
    forced_cells_ = core::Buffer<Index, B>(forced_count_);
    forced_values_ = core::Buffer<float, B>(3 * forced_count_);
  }
  forced_cells_.copy_from_host(c.data(), forced_count_);
  forced_values_.copy_from_host(v.data(), 3 * forced_count_);
}

template <class L, class B>
void Solver<L, B>::set_far_field(double rho, std::array<double, 3> u) {
  cfg_.rho_inf = rho;
  cfg_.u_inf = u;
}

template <class L, class B>
void Solver<L, B>::set_frame(std::array<double, 3> u_inf, std::array<double, 3> a_frame) {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(u_inf[a]) || !std::isfinite(a_frame[a]))
      throw ConfigError("solver: set_frame with a non-finite far-field velocity or acceleration");
  set_far_field(cfg_.rho_inf, u_inf);
  set_uniform_force({-cfg_.rho_inf * a_frame[0], -cfg_.rho_inf * a_frame[1], -cfg_.rho_inf * a_frame[2]});
}

template <class L, class B>
void Solver<L, B>::set_ground(double z, std::array<double, 3> u, int material) {
  if (material < 1 || material >= kMaxMaterials)
    throw ConfigError(fmt("solver: ground material {}; allowed: 1 … {}", material, kMaxMaterials - 1));
  if (ground_.material >= 0 && material != ground_.material && ground_layers_ > 0)
    throw ConfigError(fmt("solver: ground material changed from {} to {} while the ground is in the domain",
                          ground_.material, material));
  if (!std::isfinite(z) || !std::isfinite(u[0]) || !std::isfinite(u[1]) || !std::isfinite(u[2]))
    throw ConfigError(
        fmt("solver: set_ground with z = {}, u = ({}, {}, {}); allowed: finite values", z, u[0], u[1], u[2]));
  const Grid& g = grid_;
  ground_.material = material;
  ground_.z = float(z);
  set_wall_motion(material, u);  // also marks the links stale: q and u_w changed

  const int layers = z < 0.0 ? 0 : int(std::min<double>(g.nz, std::floor(z) + 1.0));
  if (layers == ground_layers_) return;  // the links are recomputed once, by the next step or readout
  const double before = total_mass();
  std::vector<Index> uncovered;
  std::vector<Macro> state;
  if (layers < ground_layers_) {
    // falling: refill from the first fluid layer above the old ground, with the velocity interpolated
    // linearly between the wall (at z) and that layer
    const int src = ground_layers_;
    std::vector<Macro> above;
    if (src < g.nz) {
      std::vector<Index> cells;
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) cells.push_back(g.linear(i, j, src));
      above = macroscopic(cells);
    }
    for (int k = layers; k < ground_layers_; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const Flag fl = flags_host_[std::size_t(g.linear(i, j, k))];
          if (flag_type(fl) != kSolid || flag_material(fl) != material) continue;
          set_fluid(i, j, k);
          Macro m{float(cfg_.rho_inf), float(cfg_.u_inf[0]), float(cfg_.u_inf[1]), float(cfg_.u_inf[2])};
          if (!above.empty()) m = above[std::size_t(i + g.nx * j)];
          const double t = std::clamp((k - z) / (src - z), 0.0, 1.0);
          m.ux = float(u[0] + t * (m.ux - u[0])), m.uy = float(u[1] + t * (m.uy - u[1])),
          m.uz = float(u[2] + t * (m.uz - u[2]));
          uncovered.push_back(g.linear(i, j, k));
          state.push_back(m);
        }
  } else {
    std::vector<Index> covered;
    for (int k = ground_layers_; k < layers; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
          if (!is_solid(i, j, k)) {
            set_solid(i, j, k, material);
            covered.push_back(g.linear(i, j, k));
          }
    for (const Macro& m : macroscopic(covered)) ground_mass_.expected -= m.rho;
  }
  for (const Macro& m : state) ground_mass_.expected += m.rho;
  ground_layers_ = layers;
  commit_geometry();
  refill(uncovered, state);
  ground_mass_.measured += total_mass() - before;
}

template <class L, class B>
typename Solver<L, B>::BodyMove Solver<L, B>::move_body(
    int material, std::function<bool(const std::array<double, 3>&)> inside, std::array<int, 3> lo,
    std::array<int, 3> hi) {
  if (material < 1 || material >= kMaxMaterials - 1 || material == ground_.material)
    throw ConfigError(fmt("solver: move_body of material {}; allowed: 1 … {}, not the ground's", material,
                          kMaxMaterials - 2));
  const Grid& g = grid_;
  const int n[3] = {g.nx, g.ny, g.nz};
  for (int a = 0; a < 3; ++a) lo[a] = std::max(lo[a], 0), hi[a] = std::min(hi[a], n[a] - 1);
  std::vector<Index> covered, uncovered;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const Index c = g.linear(i, j, k);
        const Flag fl = flags_host_[std::size_t(c)];
        const bool solid = flag_type(fl) == kSolid;
        const bool mine = solid && flag_material(fl) == material;
        const bool in = inside({double(i), double(j), double(k)});
        if (mine && !in) uncovered.push_back(c);
        if (!solid && in) covered.push_back(c);
      }
  BodyMove move;
  move.covered = long(covered.size());
  move.uncovered = long(uncovered.size());
  surfaces_[std::size_t(material)] = inside;
  if (covered.empty() && uncovered.empty()) {
    geometry_committed_ = false;  // the same cells, a new surface: the link fractions change
    return move;
  }
  const double before = total_mass();
  // the refill state from each uncovered cell's fluid neighbours, read before any flag changes
  std::vector<Index> sources;
  std::vector<int> source_count(uncovered.size(), 0);
  for (std::size_t m = 0; m < uncovered.size(); ++m) {
    int i, j, k;
    g.coords(uncovered[m], i, j, k);
    for (int q = 1; q < L::Q; ++q) {
      const Index nb = g.neighbour(i, j, k, L::cx(q), L::cy(q), L::cz(q));
      if (flag_type(flags_host_[std::size_t(nb)]) == kSolid) continue;
      sources.push_back(nb);
      ++source_count[m];
    }
  }
  const std::vector<Macro> source_state = macroscopic(sources);
  std::vector<Macro> state(uncovered.size());
  for (std::size_t m = 0, s = 0; m < uncovered.size(); ++m) {
    double sum[4] = {0, 0, 0, 0};
    for (int c = 0; c < source_count[m]; ++c, ++s) {
      const Macro& src = source_state[s];
      sum[0] += src.rho, sum[1] += src.ux, sum[2] += src.uy, sum[3] += src.uz;
    }
    int i, j, k;
    g.coords(uncovered[m], i, j, k);
    float uw[3];
    walls_.velocity(material, float(i), float(j), float(k), uw);
    if (source_count[m] > 0) {
      // the velocity a linear profile gives at the cell: its centre lies ~½ cell from the wall it has
      // just left, its neighbours' one cell farther (1½): a third of the way from the wall's velocity
      const double w = 1.0 / source_count[m];
      auto at_cell = [&](float wall, double nb) { return float(wall + (nb * w - wall) / 3.0); };
      state[m] = {float(sum[0] * w), at_cell(uw[0], sum[1]), at_cell(uw[1], sum[2]), at_cell(uw[2], sum[3])};
    } else {
      state[m] = {float(cfg_.rho_inf), uw[0], uw[1], uw[2]};
    }
    move.expected += state[m].rho;
  }
  for (const Macro& m : macroscopic(covered)) move.expected -= m.rho;
  for (Index c : covered) flags_host_[std::size_t(c)] = solid_flag(material);
  for (Index c : uncovered) flags_host_[std::size_t(c)] = kFluid;
  commit_geometry();
  refill(uncovered, state);
  move.measured = total_mass() - before;
  return move;
}

template <class L, class B>
void Solver<L, B>::refill(const std::vector<Index>& cells, const std::vector<Macro>& state) {
  const Index count = Index(cells.size());
  if (count == 0) return;
  core::Buffer<Index, B> dev_cells(count);
  dev_cells.copy_from_host(cells.data(), count);
  core::Buffer<float, B> dev_state(4 * count);
  dev_state.copy_from_host(reinterpret_cast<const float*>(state.data()), 4 * count);
  with_parity(last_step_odd(), [&]<bool LastOdd>() {
    core::for_each_index(B{}, count,
                         RefillKernel<L, LastOdd>{f_.data(), dev_cells.data(), dev_state.data(), grid_});
  });
  links_stale_ = true;
}

template <class L, class B>
void Solver<L, B>::step() {
  if (!geometry_committed_) commit_geometry();
  refresh_links();  // before the face pre-pass too: it reads the cells next to the faces
  if (ground_wrap_cell_ >= 0) {
    int i, j, k;
    grid_.coords(ground_wrap_cell_, i, j, k);
    throw ConfigError(
        fmt("solver: fluid cell ({}, {}, {}) reaches the ground through the periodic z axis; "
            "make the z+ face open or close it with a solid layer",
            i, j, k));
  }
  const bool odd = (steps_ % 2) == 1;
  const CollisionParams p = collision_params();
  const OpenFaces open = open_faces();
  const Grid g = grid_;
  float* f = f_.data();
  const Flag* flags = flags_.data();
  const B backend{};

  TimePoint t0 = now();
  if (face_entry_count_ > 0) {
    const Index* entries = face_entries_.data();
    with_parity(odd, [&]<bool Odd>() {
      FacePrepass<L, Odd> k{f, flags, entries, g, open, {p.force[0], p.force[1], p.force[2]}};
      core::for_each_index(backend, face_entry_count_, k);
    });
  }
  const bool rows_after = face_rows_after();
  if (face_row_count_ > 0 && !rows_after) {
    const Index* rows = face_rows_.data();
    with_parity(odd, [&]<bool Odd>() {
      FaceRowPrepass<L, Odd> k{f, flags, rows, g, open, {p.force[0], p.force[1], p.force[2]}};
      core::for_each_index(backend, face_row_count_, k);
    });
  }

  profile_.face_prepass += since(t0);

  const SparseForces sparse{forced_cells_.data(), forced_values_.data(), forced_count_};
  const Sponge sp = sponge(open);
  const Index* special = special_.data();
  const Index* forced = forced_cells_.data();
  const Index n_special = special_count_, n_forced = forced_count_;
  const bool has_force = p.force[0] != 0.0f || p.force[1] != 0.0f || p.force[2] != 0.0f;
  const int x_rows = x_face_state_by_rows();
  // the host finds the x faces' state after the rows (RowEndStep::x_after)
  const bool after = !B::on_device && !cfg_.face_state_before_step;
  // the faces whose open cells store only their live populations (RowEndStep::lean_faces): on the
  // host's way, where the outward ones wrap to cells that read nothing (the opposite face open, or
  // under the top face the ground's solid layers), an x face only with nx ≥ 3
  int lean_faces = 0;
  for (int face = 0; face < 6 && after; ++face)
    if ((open.kind[face ^ 1] != 0 || (face == 5 && ground_layers_ > 0)) && (face > 1 || g.nx >= 3))
      lean_faces |= 1 << face;
  const std::uint8_t* row_types = row_types_.data();
  dispatch(odd, [&]<bool Les, bool Odd>() {
    t0 = now();
    // every row, without its two end cells (they wrap in x: the row-end kernel does them)
    const core::Box3 box{{g.nx > 1 ? 1 : 0, 0, 0}, {g.nx > 1 ? g.nx - 1 : 1, g.ny, g.nz}};
    if (cfg_.sponge_cells > 0) {
      // the sponged variant on every cell, its rate zero off the layer (and its force terms zero
      // with no force). Splitting each row between it and a lean variant on the cells off the layer
      // measured slower (docs/BENCHMARKS.md, "The sponged variant on whole rows"), and with the rows
      // dealt out dynamically no faster (2026-12-22)
      with_flag(cfg_.sponge_keeps_momentum, [&]<bool Keep>() {
        const BulkStep<L, Les, Odd, true, true, Keep> bulk{f, flags, g, p, sp};
        core::for_each_cell_with_row_ends(backend, box, bulk,
                                          RowEndStep<L, Les, Odd, true, true, Keep>{
                                              bulk, open, row_types, x_rows, after, rows_after, lean_faces});
      });
    } else if (has_force || detail::kFewKernelsFor<B>) {
      const BulkStep<L, Les, Odd, true> bulk{f, flags, g, p, {}};
      core::for_each_cell_with_row_ends(
          backend, box, bulk,
          RowEndStep<L, Les, Odd, true>{bulk, open, row_types, x_rows, after, rows_after, lean_faces});
    } else if constexpr (!detail::kFewKernelsFor<B>) {
      const BulkStep<L, Les, Odd, false> bulk{f, flags, g, p, {}};
      core::for_each_cell_with_row_ends(
          backend, box, bulk,
          RowEndStep<L, Les, Odd, false>{bulk, open, row_types, x_rows, after, rows_after, lean_faces});
    }
    const TimePoint t1 = now();
    profile_.bulk += since(t0);
    core::for_each_index(backend, n_special,
                         SpecialStep<L, Les, Odd>{f, flags, special, false, g, p, open, sp, sparse});
    core::for_each_index(backend, n_forced,
                         SpecialStep<L, Les, Odd>{f, flags, forced, true, g, p, open, sp, sparse});
    profile_.special += since(t1);
  });
  ++steps_;
  ++profile_.steps;
  links_stale_ = true;  // recomputed once, by the next step or readout (after any set_ground in between)
  if (cfg_.watchdog_every > 0 && steps_ % cfg_.watchdog_every == 0) check_health();
}

template <class L, class B>
void Solver<L, B>::macroscopic_into(const Index* cells, Index count, float* out) const {
  refresh_links();
  with_parity((steps_ % 2) == 1, [&]<bool Odd>() {
    MacroKernel<L, Odd> k{f_.data(),
                          flags_.data(),
                          cells,
                          out,
                          grid_,
                          open_faces(),
                          {uniform_force_[0], uniform_force_[1], uniform_force_[2]}};
    core::for_each_index(B{}, count, k);
  });
}

template <class L, class B>
std::vector<Macro> Solver<L, B>::macroscopic(const std::vector<Index>& cells) const {
  const Index count = Index(cells.size());
  std::vector<Macro> out(cells.size());
  if (count == 0) return out;
  core::Buffer<Index, B> dev_cells(count);
  dev_cells.copy_from_host(cells.data(), count);
  core::Buffer<float, B> dev_out(4 * count);
  macroscopic_into(dev_cells.data(), count, dev_out.data());
  dev_out.copy_to_host(reinterpret_cast<float*>(out.data()), 4 * count);
  add_sparse_half_force(cells.data(), out);
  return out;
}

template <class L, class B>
void Solver<L, B>::add_sparse_half_force(const Index* cells, std::vector<Macro>& out) const {
  // The kernels shift u by half the uniform force only; the sparse forces' half shift (Guo 2002:
  // u = (Σ c f + F/2)/ρ) is added here on the host, where the forced cells are few.
  if (forced_count_ == 0) return;
  for (std::size_t m = 0; m < out.size(); ++m) {
    const Index n = cells ? cells[m] : Index(m);
    const Index at = find_sorted(forced_host_.data(), forced_count_, n);
    if (at < 0) continue;
    if (flag_type(flags_host_[std::size_t(n)]) == kSolid) continue;
    const float* f = forced_values_host_.data() + 3 * at;
    const float half_over_rho = 0.5f / out[m].rho;
    out[m].ux += f[0] * half_over_rho, out[m].uy += f[1] * half_over_rho, out[m].uz += f[2] * half_over_rho;
  }
}

template <class L, class B>
std::vector<Macro> Solver<L, B>::macroscopic_field() const {
  const Index count = grid_.n_cells;
  core::Buffer<float, B> dev_out(4 * count);
  macroscopic_into(nullptr, count, dev_out.data());
  std::vector<Macro> out(static_cast<std::size_t>(count));
  dev_out.copy_to_host(reinterpret_cast<float*>(out.data()), 4 * count);
  add_sparse_half_force(nullptr, out);
  return out;
}

template <class L, class B>
std::vector<Macro> Solver<L, B>::sample(const std::vector<std::array<double, 3>>& points) const {
  const Grid& g = grid_;
  std::vector<Index> cells;
  std::vector<std::array<double, 3>> frac;
  cells.reserve(points.size() * 8);
  for (const auto& p : points) {
    std::array<double, 3> t{};
    int base[3];
    const int n[3] = {g.nx, g.ny, g.nz};
    for (int a = 0; a < 3; ++a) {
      if (!(p[a] >= 0.0 && p[a] <= n[a] - 1))
        throw ConfigError(fmt("sample point ({}, {}, {}) outside the lattice 0 … ({}, {}, {})", p[0], p[1],
                              p[2], g.nx - 1, g.ny - 1, g.nz - 1));
      base[a] = std::min(int(std::floor(p[a])), std::max(n[a] - 2, 0));
      t[a] = n[a] > 1 ? p[a] - base[a] : 0.0;
    }
    frac.push_back(t);
    for (int c = 0; c < 8; ++c) {
      const int i = std::min(base[0] + (c & 1), g.nx - 1), j = std::min(base[1] + ((c >> 1) & 1), g.ny - 1),
                k = std::min(base[2] + ((c >> 2) & 1), g.nz - 1);
      cells.push_back(g.linear(i, j, k));
    }
  }
  const auto m = macroscopic(cells);
  std::vector<Macro> out(points.size());
  for (std::size_t s = 0; s < points.size(); ++s) {
    // Solid corners carry no flow state (a moving wall's cells read u = 0, not the wall's speed), so
    // they drop out and the fluid corners' weights are renormalised: next to a wall the sample is
    // the nearby fluid's, not a blend with zero. A point with no fluid corner reads ρ = 1, u = 0.
    double acc[4] = {0, 0, 0, 0}, wsum = 0;
    for (int c = 0; c < 8; ++c) {
      if (flag_type(flags_host_[std::size_t(cells[8 * s + c])]) == kSolid) continue;
      const double w = ((c & 1) ? frac[s][0] : 1 - frac[s][0]) *
                       (((c >> 1) & 1) ? frac[s][1] : 1 - frac[s][1]) *
                       (((c >> 2) & 1) ? frac[s][2] : 1 - frac[s][2]);
      const Macro& v = m[8 * s + c];
      acc[0] += w * v.rho, acc[1] += w * v.ux, acc[2] += w * v.uy, acc[3] += w * v.uz;
      wsum += w;
    }
    if (wsum > 1e-12) {
      out[s] = {float(acc[0] / wsum), float(acc[1] / wsum), float(acc[2] / wsum), float(acc[3] / wsum)};
    } else {
      out[s] = {1.0f, 0.0f, 0.0f, 0.0f};
    }
  }
  return out;
}

template <class L, class B>
std::vector<Macro> Solver<L, B>::slice(int axis, int index) const {
  const Grid& g = grid_;
  const int n[3] = {g.nx, g.ny, g.nz};
  if (axis < 0 || axis > 2 || index < 0 || index >= n[axis])
    throw ConfigError(fmt("slice: axis {} index {}; allowed: axis 0…2, index 0…{}", axis, index,
                          axis >= 0 && axis <= 2 ? n[axis] - 1 : 0));
  const int a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;
  std::vector<Index> cells;
  cells.reserve(std::size_t(n[a1]) * n[a2]);
  for (int v = 0; v < n[a2]; ++v)
    for (int u = 0; u < n[a1]; ++u) {
      int x[3];
      x[axis] = index, x[a1] = u, x[a2] = v;
      cells.push_back(g.linear(x[0], x[1], x[2]));
    }
  return macroscopic(cells);
}

template <class L, class B>
BodyLoads Solver<L, B>::body_loads(int material, std::array<double, 3> reference) const {
  BodyLoads out;
  if (steps_ == 0 || near_solid_count_ == 0) return out;
  const core::Sum6 s = with_parity(last_step_odd(), [&]<bool LastOdd>() {
    MomentumExchange<L, LastOdd> k{f_.data(), flags_.data(), links(),
                                   grid_,     material,      {reference[0], reference[1], reference[2]}};
    return core::reduce_sum6(B{}, near_solid_count_, k);
  });
  for (int a = 0; a < 3; ++a) out.force[a] = s.v[a], out.moment[a] = s.v[3 + a];
  return out;
}

template <class L, class B>
typename Solver<L, B>::GroundLoads Solver<L, B>::ground_loads() const {
  const Grid& g = grid_;
  GroundLoads out;
  out.pressure.assign(std::size_t(g.nx) * std::size_t(g.ny), 0.0f);
  if (steps_ == 0 || near_solid_count_ == 0 || ground_layers_ == 0) return out;
  core::Buffer<float, B> dev(3 * near_solid_count_);
  with_parity(last_step_odd(), [&]<bool LastOdd>() {
    CellWallForce<L, LastOdd> k{f_.data(), flags_.data(), links(), grid_, ground_.material, dev.data()};
    core::for_each_index(B{}, near_solid_count_, k);
  });
  std::vector<float> cell_force(std::size_t(3 * near_solid_count_));
  dev.copy_to_host(cell_force.data(), 3 * near_solid_count_);
  const std::vector<Index>& near = near_host_;
  // the rest state at ρ = 1 is already out; the far field's own pressure (ρ∞ − 1)/3 is taken off too
  const double p_inf = (cfg_.rho_inf - 1.0) / 3.0;
  for (std::size_t m = 0; m < near.size(); ++m) {
    int i, j, k;
    g.coords(near[m], i, j, k);
    if (k != ground_layers_) continue;  // a body's cell that happens to touch ground material
    const double p = -double(cell_force[3 * m + 2]) - p_inf;
    out.pressure[std::size_t(i + g.nx * j)] = float(p);
    out.force[0] += cell_force[3 * m], out.force[1] += cell_force[3 * m + 1];
    out.force[2] -= p;
  }
  return out;
}

template <class L, class B>
double Solver<L, B>::total_mass() const {
  refresh_links();
  return with_parity((steps_ % 2) == 1, [&]<bool Odd>() {
    return core::reduce_sum(B{}, grid_.n_cells,
                            MassKernel<L, Odd>{f_.data(), flags_.data(), grid_, open_faces()});
  });
}

template <class L, class B>
void Solver<L, B>::check_health() const {
  refresh_links();
  const double worst = with_parity((steps_ % 2) == 1, [&]<bool Odd>() {
    return core::reduce_max(B{}, grid_.n_cells,
                            HealthKernel<L, Odd>{f_.data(), flags_.data(), grid_, open_faces()});
  });
  const double band = std::min(1.0 - cfg_.watchdog_rho_min, cfg_.watchdog_rho_max - 1.0);
  if (worst <= band) return;
  // Rare path: find the first offending cell on the host and say where it is.
  const auto field = macroscopic_field();
  for (Index n = 0; n < grid_.n_cells; ++n) {
    // an open cell reads as the cell one in (readout_cell), which the search reaches itself
    if (flag_type(flags_host_[std::size_t(n)]) != kFluid) continue;
    const Macro& m = field[std::size_t(n)];
    const bool bad = !std::isfinite(m.rho) || !std::isfinite(m.ux) || !std::isfinite(m.uy) ||
                     !std::isfinite(m.uz) || m.rho < cfg_.watchdog_rho_min || m.rho > cfg_.watchdog_rho_max;
    if (!bad) continue;
    int i, j, k;
    grid_.coords(n, i, j, k);
    throw core::SimulationError(
        fmt("watchdog: step {}: cell ({}, {}, {}) has rho = {:.6g}, u = ({:.4g}, {:.4g}, {:.4g}) (lattice "
            "units); allowed "
            "rho {} … {}, finite values. The flow went unstable: lower the lattice speed, refine the grid or "
            "raise the "
            "LES constant.",
            steps_, i, j, k, m.rho, m.ux, m.uy, m.uz, cfg_.watchdog_rho_min, cfg_.watchdog_rho_max));
  }
  throw core::SimulationError(
      fmt("watchdog: step {}: a population is not finite (max |drho| = {:.3g})", steps_, worst));
}

template <class L, class B>
std::vector<float> Solver<L, B>::populations_host() const {
  std::vector<float> host(std::size_t(f_.size()));
  f_.copy_to_host(host.data(), f_.size());
  return host;
}

template <class L, class B>
void Solver<L, B>::save_state(core::ArchiveOut& ar) const {
  const std::array<int, 4> shape{grid_.nx, grid_.ny, grid_.nz, L::Q};
  // (the open faces' state is not saved: the face pre-pass recomputes it from f before every step)
  ar(shape, steps_, flags_host_, ground_, ground_layers_, ground_mass_, walls_, cfg_.u_inf, cfg_.rho_inf,
     uniform_force_, forced_host_, forced_values_host_, populations_host());
}

template <class L, class B>
void Solver<L, B>::load_state(core::ArchiveIn& ar) {
  std::array<int, 4> shape{};
  ar(shape);
  if (shape != std::array<int, 4>{grid_.nx, grid_.ny, grid_.nz, L::Q})
    throw ConfigError(fmt("{}: a lattice of {}×{}×{} D3Q{}, this run's is {}×{}×{} D3Q{}", ar.what(),
                          shape[0], shape[1], shape[2], shape[3], grid_.nx, grid_.ny, grid_.nz, L::Q));
  std::vector<Flag> flags;
  std::vector<float> f;
  ar(steps_, flags, ground_, ground_layers_, ground_mass_, walls_, cfg_.u_inf, cfg_.rho_inf, uniform_force_,
     forced_host_, forced_values_host_, f);
  if (flags.size() != flags_host_.size() || Index(f.size()) != f_.size())
    throw ConfigError(ar.what() + ": the flags or populations do not fit this lattice");
  flags_host_ = std::move(flags);
  commit_geometry();  // the derived bits, lists and link fractions from the restored flags and ground
  f_.copy_from_host(f.data(), f_.size());
  forced_count_ = Index(forced_host_.size());
  forced_cells_ = core::Buffer<Index, B>(forced_count_);
  forced_values_ = core::Buffer<float, B>(3 * forced_count_);
  forced_cells_.copy_from_host(forced_host_.data(), forced_count_);
  forced_values_.copy_from_host(forced_values_host_.data(), 3 * forced_count_);
  links_stale_ = true;
}

}  // namespace gyro::lbm
