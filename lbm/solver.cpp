/// lbm/solver.cpp — what of lbm::Solver is not a template: the configuration check. The members
/// are in solver_impl.hpp, instantiated per lattice in solver_d3q19.cpp and solver_d3q27.cpp.
#include "lbm/solver.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/format.hpp"

namespace gyro::lbm {

using core::ConfigError;
using core::fmt;

void validate(const SolverConfig& c) {
  const auto& e = c.extent;
  if (e.nx < 1 || e.ny < 1 || e.nz < 1 || e.cells() > (Index(1) << 34))
    throw ConfigError(
        fmt("solver: extent {}×{}×{}; allowed: each ≥ 1 and at most 2^34 cells", e.nx, e.ny, e.nz));
  if (!(c.tau > 0.5) || !std::isfinite(c.tau))
    throw ConfigError(
        fmt("solver: tau = {}; allowed: tau > 0.5 (stability bound of the BGK/TRT relaxation)", c.tau));
  if (!(c.trt_lambda > 0.0)) throw ConfigError(fmt("solver: trt_lambda = {}; allowed: > 0", c.trt_lambda));
  if (!(c.smagorinsky_c >= 0.0 && c.smagorinsky_c <= 0.5))
    throw ConfigError(fmt("solver: smagorinsky_c = {}; allowed: 0 … 0.5", c.smagorinsky_c));
  if (!(c.rho_inf > 0.5 && c.rho_inf < 1.5))
    throw ConfigError(fmt("solver: rho_inf = {}; allowed: 0.5 … 1.5", c.rho_inf));
  if (c.sponge_cells < 0) throw ConfigError(fmt("solver: sponge_cells = {}; allowed: ≥ 0", c.sponge_cells));
  if (!(c.sponge_strength >= 0.0 && c.sponge_strength <= 1.0))
    throw ConfigError(fmt("solver: sponge_strength = {}; allowed: 0 … 1", c.sponge_strength));
  if (c.watchdog_every < 0)
    throw ConfigError(fmt("solver: watchdog_every = {}; allowed: ≥ 0", c.watchdog_every));
  for (int f = 0; f < 6; ++f) {
    const int a = f / 2;
    const int n = a == 0 ? e.nx : (a == 1 ? e.ny : e.nz);
    if (c.faces[f] != FaceKind::Periodic && n < 3)
      throw ConfigError(
          fmt("solver: face {} is open but the domain is {} cells thick there; allowed: ≥ 3", f, n));
  }
}

}  // namespace gyro::lbm
