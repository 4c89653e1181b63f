#include "scenarios/flight_volume.hpp"

#include <chrono>
#include <cmath>
#include <system_error>

#include "core/error.hpp"
#include "core/format.hpp"

namespace gyro::scenarios {

namespace fs = std::filesystem;

render::VtkImage vtk_image(const FlowVolume& v) {
  render::VtkImage im;
  im.dims = {v.shape.nx, v.shape.ny, v.shape.nz};
  im.origin = {v.shape.x0, v.shape.y0, v.shape.z0};
  im.spacing = v.shape.dx;
  const std::size_t n = v.u[0].size();
  auto zero_nan = [](float x) { return std::isnan(x) ? 0.0f : x; };
  auto vector = [&](const std::string& name, const std::array<std::vector<float>, 3>& c) {
    render::VtkArray a{name, 3, {}};
    a.values.resize(3 * n);
    for (std::size_t p = 0; p < n; ++p)
      for (int k = 0; k < 3; ++k) a.values[3 * p + k] = zero_nan(c[k][p]);
    return a;
  };
  auto scalar = [&](const std::string& name, const std::vector<float>& c) {
    render::VtkArray a{name, 1, {}};
    a.values.resize(n);
    for (std::size_t p = 0; p < n; ++p) a.values[p] = zero_nan(c[p]);
    return a;
  };
  render::VtkArray fluid{"fluid", 1, std::vector<float>(n)};
  for (std::size_t p = 0; p < n; ++p) fluid.values[p] = std::isnan(v.u[0][p]) ? 0.0f : 1.0f;
  im.point_data = {vector("velocity_m_s", v.u),
                   vector("vorticity_1_s", v.omega),
                   scalar("pressure_coefficient", v.cp),
                   scalar("q_criterion_1_s2", v.q),
                   fluid,
                   scalar("fuselage", v.body)};
  return im;
}

render::VtkSurface aircraft_surface(const FlowVolume& v, const std::vector<DiscOutline>& discs) {
  render::ScalarField3D body = v.shape;
  body.values = v.body;
  render::VtkSurface s = render::surface_from_mesh(render::isosurface(body, 0.5), 0, v.shape.dx / 64);
  int part = 1;
  for (const DiscOutline& d : discs)
    render::append_surface(
        s, render::disc_surface({d.centre.x(), d.centre.y(), d.centre.z()}, {d.e1.x(), d.e1.y(), d.e1.z()},
                                {d.e2.x(), d.e2.y(), d.e2.z()}, 72, part++));
  return s;
}

double VolumeSeries::write(double time_s, const FlowVolume& v, const std::vector<DiscOutline>& discs) {
  const auto t0 = std::chrono::steady_clock::now();
  std::error_code ec;
  fs::create_directories(dir_ / "volume", ec);
  if (ec) throw core::ConfigError("cannot create " + (dir_ / "volume").string() + ": " + ec.message());
  const int index = int(entries_.size() / 2);
  const std::string flow = core::fmt("volume/flow_{:04d}.vti", index),
                    body = core::fmt("volume/aircraft_{:04d}.vtp", index);
  render::write_vti(dir_ / flow, vtk_image(v));
  render::write_vtp(dir_ / body, aircraft_surface(v, discs));
  entries_.push_back({time_s, 0, flow});
  entries_.push_back({time_s, 1, body});
  render::write_pvd(dir_ / "flow.pvd", entries_);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<std::string> VolumeSeries::files() const {
  std::vector<std::string> f{"flow.pvd"};
  for (const auto& e : entries_) f.push_back(e.file);
  return f;
}

}  // namespace gyro::scenarios
