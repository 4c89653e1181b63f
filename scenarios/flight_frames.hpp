#pragma once
/// scenarios/flight_frames.hpp — the flow pictures of a flight (issue: seed Figures 13–15): at the
/// times the scenario lists, planes of the lattice through the rotor hub are read, turned into SI
/// fields (velocity components and magnitude, vorticity magnitude, pressure coefficient) in picture
/// axes — x ahead of the c.g., y to the left of it, z the height above the runway — and drawn with the
/// fuselage's cut outline, the rotor and propeller discs and the runway line.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/frames.hpp"
#include "core/units.hpp"
#include "lbm/flags.hpp"
#include "lbm/solver.hpp"
#include "render/field2d.hpp"
#include "render/isosurface.hpp"

namespace gyro::scenarios {

using core::Vec3;

/// [outputs] frames = [t, …] and the frame_* keys.
struct FrameSpec {
  std::vector<double> times_s;               // simulated times of the frames, ascending
  std::vector<std::string> at_events;        // also at these events: liftoff, touchdown, max_height (the
                                             // apex of a climb), or the name of a scenario [[events]]
  std::vector<std::string> fields{"speed"};  // speed, ux, uy, uz, vorticity, q, cp
  std::vector<std::string> planes{"xz"};     // xz: plane of symmetry; xy: horizontal; yz: across
  std::vector<std::string> view_fields;      // fields drawn as shaded 3-D iso-surface views
  std::map<std::string, double> iso_levels;  // 3-D views: level per field; unset: ½ of the field's
                                             // 99.5th percentile over the fluid cells
  double view_azimuth_deg = 225, view_elevation_deg = 25, view_distance_r = 5;  // camera about the hub
  bool movie = false;      // an MP4 per field and plane after the run (ffmpeg)
  double movie_fps = 2.0;  // frames shown per second
  int width_px = 1280, height_px = 720;
  bool ground_velocity = true;  // velocities relative to the runway (still air reads 0)
  bool arrows = false;          // in-plane velocity arrows
  int contour_levels = 8;
  std::optional<double> speed_max_m_s;  // fixed top of the |u| colour range (comparable frames)
  std::map<std::string, std::pair<double, double>> ranges;  // fixed colour ranges by field; unset: the data's
};

/// One plane of the lattice in picture axes, every value SI; NaN where there is no fluid.
struct FlowPlane {
  std::string plane;             // "xz", "xy" or "yz"
  render::ScalarField2D shape;   // the points' geometry (values unused)
  std::vector<float> u, v, w;    // velocity along the picture's horizontal, vertical and normal axes, m/s
  std::vector<float> vorticity;  // |∇×u|, 1/s
  std::vector<float> q;          // Q-criterion, 1/s²
  std::vector<float> cp;         // (p − p∞) / (½ ρ V_tip²)
  std::vector<float> body;       // 1 on fuselage points, 0 elsewhere (for the cut outline)
};

/// A disc seen in the picture: centre and two in-plane radii vectors (picture axes, m).
struct DiscOutline {
  Vec3 centre, e1, e2;
};

/// What the frame needs besides the flow.
struct FrameScene {
  std::string scenario;
  double time_s = 0;
  std::vector<DiscOutline> discs;
  Vec3 hub_m = Vec3::Zero();  // picture axes: where the 3-D camera looks
  double rotor_radius_m = 1;  // the 3-D camera's distance unit
};

struct FlowVolume;

/// Lattice → picture axes: picture = (lattice index − c.g. index)·dx + (0, 0, c.g. height).
struct PictureAxes {
  Vec3 cg_lattice;  // the c.g. in lattice coordinates (cell centres at integers)
  double dx_m = 1, cg_height_m = 0;
  Vec3 from_lattice_m(const Vec3& p_m) const {  // a point in lattice metres (index·dx)
    return p_m - cg_lattice * dx_m + Vec3(0, 0, cg_height_m);
  }
};

/// Axis normal to the plane and the two in-plane axes (x, y, z = 0, 1, 2).
struct PlaneAxes {
  int normal, a, b;
};
PlaneAxes plane_axes(const std::string& plane);

/// Writes frames/<field>_<plane>_t<requested time>.png for every field and plane of the spec.
/// Returns the wall time it took (s).
double write_frames(const FrameSpec& spec, const std::vector<FlowPlane>& planes, const FrameScene& scene,
                    double requested_t, const std::filesystem::path& dir);

/// Writes frames/<field>_3d_t<requested time>.png: the iso-surface of each view field with the
/// fuselage, the discs' rims and the runway (a 5 m grid). Returns the iso-levels used, by field.
std::map<std::string, double> write_views(const FrameSpec& spec, const FlowVolume& volume,
                                          const FrameScene& scene, double requested_t,
                                          const std::filesystem::path& dir);

/// The flow in a box of lattice cells, in picture axes and SI; NaN where there is no fluid.
struct FlowVolume {
  render::ScalarField3D shape;              // the cells' geometry (values unused)
  std::array<std::vector<float>, 3> u;      // velocity along x, y, z, m/s
  std::vector<float> vorticity;             // |∇×u|, 1/s
  std::array<std::vector<float>, 3> omega;  // ∇×u along x, y, z, 1/s
  std::vector<float> q;     // Q = ½(‖Ω‖² − ‖S‖²), 1/s² (> 0 in vortex cores; Hunt et al. 1988)
  std::vector<float> cp;    // (p − p∞) / (½ ρ V_tip²)
  std::vector<float> body;  // 1 on fuselage cells, 0 elsewhere
};

/// Reads the cells lo ≤ (i, j, k) ≤ hi (inclusive) from the solver. `frame_velocity` is added to the
/// lattice velocity (SI): V_cg gives velocities relative to the runway. `tip_speed` scales C_p.
/// Velocity gradients by central differences over fluid neighbours inside the box, one-sided next to
/// a wall or the box's edge (a solid cell's lattice velocity is not the wall's).
template <class L>
FlowVolume read_box(const lbm::Solver<L>& s, std::array<int, 3> lo, std::array<int, 3> hi,
                    const PictureAxes& axes, const core::LatticeUnits& units, const Vec3& frame_velocity,
                    double tip_speed_m_s, int body_material) {
  const auto& g = s.grid();
  const int n[3] = {g.nx, g.ny, g.nz};
  for (int a = 0; a < 3; ++a)
    lo[a] = std::clamp(lo[a], 0, n[a] - 1), hi[a] = std::clamp(hi[a], lo[a], n[a] - 1);
  const int bx = hi[0] - lo[0] + 1, by = hi[1] - lo[1] + 1, bz = hi[2] - lo[2] + 1;
  const std::size_t count = std::size_t(bx) * by * bz;
  const bool whole = count == std::size_t(g.n_cells);
  std::vector<lbm::Macro> m;
  if (whole) {
    m = s.macroscopic_field();
  } else {
    std::vector<lbm::Index> cells;
    cells.reserve(count);
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) cells.push_back(g.linear(i, j, k));
    m = s.macroscopic(cells);
  }
  auto local = [&](int i, int j, int k) { return (std::size_t(k) * by + j) * bx + i; };

  FlowVolume v;
  const Vec3 o = axes.from_lattice_m(Vec3(lo[0], lo[1], lo[2]) * axes.dx_m);
  v.shape.nx = bx, v.shape.ny = by, v.shape.nz = bz, v.shape.dx = axes.dx_m;
  v.shape.x0 = o.x(), v.shape.y0 = o.y(), v.shape.z0 = o.z();
  for (auto& c : v.u) c.assign(count, NAN);
  for (auto& c : v.omega) c.assign(count, NAN);
  v.vorticity.assign(count, NAN), v.q.assign(count, NAN), v.cp.assign(count, NAN), v.body.assign(count, 0.0f);
  std::vector<Vec3> vel(count, Vec3::Zero());
  std::vector<char> fluid(count, 0);
  const double q_tip = 0.5 * units.rho0_kg_m3 * tip_speed_m_s * tip_speed_m_s;
  for (int k = 0; k < bz; ++k)
    for (int j = 0; j < by; ++j)
      for (int i = 0; i < bx; ++i) {
        const std::size_t p = local(i, j, k);
        const lbm::Flag fl = s.host_flags()[std::size_t(g.linear(lo[0] + i, lo[1] + j, lo[2] + k))];
        if (lbm::flag_type(fl) == lbm::kSolid) {
          v.body[p] = lbm::flag_material(fl) == body_material ? 1.0f : 0.0f;
          continue;
        }
        fluid[p] = 1;
        const lbm::Macro& c = m[whole ? std::size_t(g.linear(i, j, k)) : p];
        vel[p] = Vec3(units.to_si_velocity(c.ux), units.to_si_velocity(c.uy), units.to_si_velocity(c.uz)) +
                 frame_velocity;
        for (int a = 0; a < 3; ++a) v.u[a][p] = float(vel[p][a]);
        v.cp[p] = q_tip > 0 ? float(units.to_si_pressure(c.rho - 1.0) / q_tip) : NAN;
      }
  const int box[3] = {bx, by, bz};
  for (int k = 0; k < bz; ++k)
    for (int j = 0; j < by; ++j)
      for (int i = 0; i < bx; ++i) {
        const std::size_t p = local(i, j, k);
        if (!fluid[p]) continue;
        Eigen::Matrix3d grad;  // grad(c, d) = ∂u_c/∂x_d
        const int at[3] = {i, j, k};
        for (int d = 0; d < 3; ++d) {
          int up[3] = {i, j, k}, dn[3] = {i, j, k};
          ++up[d], --dn[d];
          const bool has_up = at[d] + 1 < box[d] && fluid[local(up[0], up[1], up[2])];
          const bool has_dn = at[d] > 0 && fluid[local(dn[0], dn[1], dn[2])];
          Vec3 col = Vec3::Zero();
          if (has_up && has_dn)
            col = (vel[local(up[0], up[1], up[2])] - vel[local(dn[0], dn[1], dn[2])]) / (2 * axes.dx_m);
          else if (has_up)
            col = (vel[local(up[0], up[1], up[2])] - vel[p]) / axes.dx_m;
          else if (has_dn)
            col = (vel[p] - vel[local(dn[0], dn[1], dn[2])]) / axes.dx_m;
          grad.col(d) = col;
        }
        const Vec3 curl(grad(2, 1) - grad(1, 2), grad(0, 2) - grad(2, 0), grad(1, 0) - grad(0, 1));
        v.vorticity[p] = float(curl.norm());
        for (int a = 0; a < 3; ++a) v.omega[a][p] = float(curl[a]);
        const Eigen::Matrix3d strain = 0.5 * (grad + grad.transpose()),
                              spin = 0.5 * (grad - grad.transpose());
        v.q[p] = float(0.5 * (spin.squaredNorm() - strain.squaredNorm()));
      }
  return v;
}

/// The whole lattice.
template <class L>
FlowVolume read_volume(const lbm::Solver<L>& s, const PictureAxes& axes, const core::LatticeUnits& units,
                       const Vec3& frame_velocity, double tip_speed_m_s, int body_material) {
  const auto& g = s.grid();
  return read_box(s, {0, 0, 0}, {g.nx - 1, g.ny - 1, g.nz - 1}, axes, units, frame_velocity, tip_speed_m_s,
                  body_material);
}

/// The plane through `through` (lattice coordinates): a three-cell slab read with read_box, its middle
/// layer kept (so the derivatives across the plane are central ones).
template <class L>
FlowPlane read_plane(const lbm::Solver<L>& s, const std::string& plane, const Vec3& through,
                     const PictureAxes& axes, const core::LatticeUnits& units, const Vec3& frame_velocity,
                     double tip_speed_m_s, int body_material) {
  const PlaneAxes pa = plane_axes(plane);
  const auto& g = s.grid();
  const int n[3] = {g.nx, g.ny, g.nz};
  const int index = std::clamp(int(std::lround(through[pa.normal])), 0, n[pa.normal] - 1);
  std::array<int, 3> lo{0, 0, 0}, hi{g.nx - 1, g.ny - 1, g.nz - 1};
  lo[pa.normal] = std::max(index - 1, 0), hi[pa.normal] = std::min(index + 1, n[pa.normal] - 1);
  const FlowVolume v = read_box(s, lo, hi, axes, units, frame_velocity, tip_speed_m_s, body_material);
  const int layer = index - lo[pa.normal];
  const int nv[3] = {v.shape.nx, v.shape.ny, v.shape.nz};
  const double origin[3] = {v.shape.x0, v.shape.y0, v.shape.z0};
  FlowPlane fp;
  fp.plane = plane;
  fp.shape.nx = nv[pa.a], fp.shape.ny = nv[pa.b], fp.shape.dx = v.shape.dx;
  fp.shape.x0 = origin[pa.a], fp.shape.y0 = origin[pa.b];
  for (int ib = 0; ib < nv[pa.b]; ++ib)
    for (int ia = 0; ia < nv[pa.a]; ++ia) {
      int x[3];
      x[pa.normal] = layer, x[pa.a] = ia, x[pa.b] = ib;
      const std::size_t p = (std::size_t(x[2]) * nv[1] + x[1]) * nv[0] + x[0];
      fp.u.push_back(v.u[pa.a][p]), fp.v.push_back(v.u[pa.b][p]), fp.w.push_back(v.u[pa.normal][p]);
      fp.vorticity.push_back(v.vorticity[p]), fp.q.push_back(v.q[p]), fp.cp.push_back(v.cp[p]);
      fp.body.push_back(v.body[p]);
    }
  return fp;
}

}  // namespace gyro::scenarios
