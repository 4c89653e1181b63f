#include "dynamics/linearisation.hpp"

#include <cmath>

#include "core/error.hpp"

namespace gyro::dynamics {

MatrixXd central_jacobian(const std::function<VectorXd(const VectorXd&)>& g, const VectorXd& z,
                          const VectorXd& h) {
  if (h.size() != z.size())
    throw core::ConfigError("central_jacobian: one step per variable is needed (" + std::to_string(z.size()) +
                            " variables, " + std::to_string(h.size()) + " steps)");
  MatrixXd j;
  for (Eigen::Index k = 0; k < z.size(); ++k) {
    if (!(h[k] > 0)) throw core::ConfigError("central_jacobian: difference steps must be positive");
    VectorXd zp = z, zm = z;
    zp[k] += h[k];
    zm[k] -= h[k];
    const VectorXd column = (g(zp) - g(zm)) / (2 * h[k]);
    if (k == 0) j.resize(column.size(), z.size());
    j.col(k) = column;
  }
  return j;
}

Linearisation linearise(const StateFunction& f, const VectorXd& x0, const VectorXd& u0, const VectorXd& dx,
                        const VectorXd& du) {
  Linearisation lin;
  int n = 0;
  const auto fx = [&](const VectorXd& x) {
    ++n;
    return f(x, u0);
  };
  const auto fu = [&](const VectorXd& u) {
    ++n;
    return f(x0, u);
  };
  lin.f0 = f(x0, u0);
  ++n;
  lin.a = central_jacobian(fx, x0, dx);
  lin.b = u0.size() > 0 ? central_jacobian(fu, u0, du) : MatrixXd(x0.size(), 0);
  lin.evaluations = n;
  return lin;
}

namespace {
double scaled_norm(const VectorXd& g, const VectorXd& scale) {
  return scale.size() == g.size() ? g.cwiseQuotient(scale).lpNorm<Eigen::Infinity>()
                                  : g.lpNorm<Eigen::Infinity>();
}
}  // namespace

TrimResult solve_trim(const std::function<VectorXd(const VectorXd&)>& g, VectorXd z, const TrimOptions& opt) {
  if (opt.steps.size() != z.size())
    throw core::ConfigError("solve_trim: one difference step per unknown is needed");
  TrimResult r;
  int n = 0;
  const auto eval = [&](const VectorXd& v) {
    ++n;
    return g(v);
  };
  VectorXd gz = eval(z);
  if (gz.size() != z.size()) throw core::ConfigError("solve_trim: as many equations as unknowns are needed");
  double norm = scaled_norm(gz, opt.residual_scale);
  MatrixXd j;
  for (; r.iterations < opt.max_iterations; ++r.iterations) {
    r.residual_history.push_back(norm);
    if (norm <= opt.tolerance) {
      r.converged = true;
      break;
    }
    if (!opt.broyden || j.size() == 0) j = central_jacobian(eval, z, opt.steps);
    VectorXd step = -j.fullPivLu().solve(gz);
    if (opt.max_change.size() == z.size())
      for (Eigen::Index k = 0; k < z.size(); ++k) {
        const double s = std::abs(step[k]) / opt.max_change[k];
        if (s > 1) step /= s;
      }
    VectorXd trial = z + step, gt = eval(trial);
    double nt = scaled_norm(gt, opt.residual_scale);
    if (opt.broyden && !(nt < norm)) {  // the secant model has gone stale: differences again
      j = central_jacobian(eval, z, opt.steps);
      step = -j.fullPivLu().solve(gz);
      trial = z + step;
      gt = eval(trial);
      nt = scaled_norm(gt, opt.residual_scale);
    }
    for (int halving = 0; halving < 8 && !(nt < norm); ++halving) {
      step *= 0.5;
      trial = z + step;
      gt = eval(trial);
      nt = scaled_norm(gt, opt.residual_scale);
    }
    if (opt.broyden) j += ((gt - gz) - j * step) * step.transpose() / step.squaredNorm();
    z = trial;
    gz = gt;
    norm = nt;
    if (opt.on_iteration) opt.on_iteration(r.iterations + 1, z, norm);
  }
  if (!r.converged && norm <= opt.tolerance) r.converged = true;
  r.unknowns = z;
  r.residual = gz;
  r.evaluations = n;
  return r;
}

}  // namespace gyro::dynamics
