#pragma once
/// scenarios/flight_frames.hpp — the flow pictures of a flight (issue: seed Figures 13–15): at the
/// times the scenario lists, planes of the lattice through the rotor hub are read, turned into SI
/// fields (velocity components and magnitude, vorticity magnitude, pressure coefficient) in picture
/// axes — x ahead of the c.g., y to the left of it, z the height above the runway — and drawn with the
/// fuselage's cut outline, the rotor and propeller discs and the runway line.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/frames.hpp"
#include "core/units.hpp"
#include "lbm/flags.hpp"
#include "lbm/solver.hpp"
#include "render/field2d.hpp"

namespace gyro::scenarios {

using core::Vec3;

/// [outputs] frames = [t, …] and the frame_* keys.
struct FrameSpec {
  std::vector<double> times_s;               // simulated times of the frames, ascending
  std::vector<std::string> fields{"speed"};  // speed, ux, uy, uz, vorticity, cp
  std::vector<std::string> planes{"xz"};     // xz: plane of symmetry; xy: horizontal; yz: across
  int width_px = 1280, height_px = 720;
  bool ground_velocity = true;  // velocities relative to the runway (still air reads 0)
  bool arrows = false;          // in-plane velocity arrows
  int contour_levels = 8;
  std::optional<double> speed_max_m_s;  // fixed top of the |u| colour range (comparable frames)
};

/// One plane of the lattice in picture axes, every value SI; NaN where there is no fluid.
struct FlowPlane {
  std::string plane;             // "xz", "xy" or "yz"
  render::ScalarField2D shape;   // the points' geometry (values unused)
  std::vector<float> u, v, w;    // velocity along the picture's horizontal, vertical and normal axes, m/s
  std::vector<float> vorticity;  // |∇×u|, 1/s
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
};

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

/// Reads a plane through `through` (lattice coordinates) from the solver. `frame_velocity` is added to
/// the lattice velocity (SI): V_cg gives velocities relative to the runway. `tip_speed` scales C_p.
template <class L>
FlowPlane read_plane(const lbm::Solver<L>& s, const std::string& plane, const Vec3& through,
                     const PictureAxes& axes, const core::LatticeUnits& units, const Vec3& frame_velocity,
                     double tip_speed_m_s, int body_material) {
  const PlaneAxes pa = plane_axes(plane);
  const auto& g = s.grid();
  const int n[3] = {g.nx, g.ny, g.nz};
  const int index = std::clamp(int(std::lround(through[pa.normal])), 0, n[pa.normal] - 1);
  // the solver's slice orders the two remaining axes ascending, the first fastest
  const bool swapped = pa.a > pa.b;
  const int na = n[pa.a], nb = n[pa.b];
  auto lattice_slice = [&](int k) { return s.slice(pa.normal, std::clamp(k, 0, n[pa.normal] - 1)); };
  const std::vector<lbm::Macro> mid = lattice_slice(index), lo = lattice_slice(index - 1),
                                hi = lattice_slice(index + 1);
  auto at = [&](const std::vector<lbm::Macro>& m, int ia, int ib) -> const lbm::Macro& {
    return swapped ? m[std::size_t(ia) * nb + ib] : m[std::size_t(ib) * na + ia];
  };
  auto vel = [&](const lbm::Macro& m) -> Vec3 {  // a Vec3, not an Eigen expression of a temporary
    return Vec3(units.to_si_velocity(m.ux), units.to_si_velocity(m.uy), units.to_si_velocity(m.uz)) +
           frame_velocity;
  };
  auto flag_at = [&](int ia, int ib) {
    int x[3];
    x[pa.normal] = index, x[pa.a] = ia, x[pa.b] = ib;
    return s.host_flags()[std::size_t(g.linear(x[0], x[1], x[2]))];
  };

  FlowPlane fp;
  fp.plane = plane;
  Vec3 origin = Vec3::Zero();
  origin[pa.normal] = index;
  const Vec3 o = axes.from_lattice_m(origin * axes.dx_m);
  fp.shape.nx = na, fp.shape.ny = nb, fp.shape.dx = axes.dx_m, fp.shape.x0 = o[pa.a], fp.shape.y0 = o[pa.b];
  const std::size_t count = std::size_t(na) * nb;
  fp.u.resize(count), fp.v.resize(count), fp.w.resize(count), fp.vorticity.resize(count), fp.cp.resize(count);
  fp.body.resize(count);
  const double q_tip = 0.5 * units.rho0_kg_m3 * tip_speed_m_s * tip_speed_m_s;
  for (int ib = 0; ib < nb; ++ib)
    for (int ia = 0; ia < na; ++ia) {
      const std::size_t p = std::size_t(ib) * na + ia;
      const lbm::Flag fl = flag_at(ia, ib);
      const bool solid = lbm::flag_type(fl) == lbm::kSolid;
      fp.body[p] = solid && lbm::flag_material(fl) == body_material ? 1.0f : 0.0f;
      if (solid) {
        fp.u[p] = fp.v[p] = fp.w[p] = fp.vorticity[p] = fp.cp[p] = NAN;
        continue;
      }
      const Vec3 u = vel(at(mid, ia, ib));
      fp.u[p] = float(u[pa.a]), fp.v[p] = float(u[pa.b]), fp.w[p] = float(u[pa.normal]);
      fp.cp[p] = q_tip > 0 ? float(units.to_si_pressure(at(mid, ia, ib).rho - 1.0) / q_tip) : NAN;
      // ∂u/∂x_d by central differences over fluid neighbours, one-sided next to a wall or the domain's
      // edge (a solid point's lattice velocity is not the wall's)
      auto fluid = [&](int pa_, int pb_, int pn) {
        int x[3];
        x[pa.normal] = index + pn, x[pa.a] = pa_, x[pa.b] = pb_;
        if (x[pa.normal] < 0 || x[pa.normal] >= n[pa.normal] || pa_ < 0 || pa_ >= na || pb_ < 0 || pb_ >= nb)
          return false;
        return lbm::flag_type(s.host_flags()[std::size_t(g.linear(x[0], x[1], x[2]))]) != lbm::kSolid;
      };
      auto derivative = [&](int da, int db, int dn) -> Vec3 {
        const bool plus = fluid(ia + da, ib + db, dn), minus = fluid(ia - da, ib - db, -dn);
        auto value = [&](int sgn) -> Vec3 {
          const std::vector<lbm::Macro>& m = dn == 0 ? mid : (sgn * dn > 0 ? hi : lo);
          return vel(at(m, ia + sgn * da, ib + sgn * db));
        };
        const Vec3 centre = vel(at(mid, ia, ib));
        if (plus && minus) return (value(1) - value(-1)) / (2 * axes.dx_m);
        if (plus) return (value(1) - centre) / axes.dx_m;
        if (minus) return (centre - value(-1)) / axes.dx_m;
        return Vec3::Zero();
      };
      Eigen::Matrix3d grad;
      grad.col(pa.a) = derivative(1, 0, 0);
      grad.col(pa.b) = derivative(0, 1, 0);
      grad.col(pa.normal) = derivative(0, 0, 1);
      const Vec3 curl(grad(2, 1) - grad(1, 2), grad(0, 2) - grad(2, 0), grad(1, 0) - grad(0, 1));
      fp.vorticity[p] = float(curl.norm());
    }
  return fp;
}

}  // namespace gyro::scenarios
