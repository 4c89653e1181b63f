#pragma once
/// dynamics/linearisation.hpp — small-perturbation models about an equilibrium (issue 8): the
/// Jacobians A = ∂f/∂x and B = ∂f/∂u of ẋ = f(x, u) by central differences, and a Newton solver
/// for trim (f = 0 in chosen unknowns).
///
/// Central differences have a truncation error of h² f‴/6 per column and no error at all for a
/// function linear in the perturbed variable, so a linear system's A and B come back to rounding.
/// With a flow solver behind f (each evaluation a re-converged or frozen flow), the step h has to be
/// large enough that the change in f stands out of the flow's unsteadiness: it is the caller's choice,
/// one per variable.
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

namespace gyro::dynamics {

using Eigen::MatrixXd;
using Eigen::VectorXd;

using StateFunction = std::function<VectorXd(const VectorXd& x, const VectorXd& u)>;

struct Linearisation {
  MatrixXd a, b;  // ∂f/∂x, ∂f/∂u at (x0, u0)
  VectorXd f0;    // f(x0, u0): the trim residual (zero at an exact equilibrium)
  int evaluations = 0;
};

/// Column j of A is (f(x0 + h_j e_j, u0) − f(x0 − h_j e_j, u0)) / (2 h_j), and likewise for B with the
/// steps `du`. Steps must be positive; `u0` and `du` may be empty (no B).
Linearisation linearise(const StateFunction& f, const VectorXd& x0, const VectorXd& u0, const VectorXd& dx,
                        const VectorXd& du);

/// Jacobian of a vector function g(z) by central differences with steps h.
MatrixXd central_jacobian(const std::function<VectorXd(const VectorXd&)>& g, const VectorXd& z,
                          const VectorXd& h);

struct TrimResult {
  VectorXd unknowns, residual;  // the solution and g there
  int iterations = 0, evaluations = 0;
  bool converged = false;
  std::vector<double> residual_history;  // scaled max-norm of g before each Newton step
};

struct TrimOptions {
  VectorXd steps;           // difference steps for the Jacobian, one per unknown
  VectorXd residual_scale;  // g_i / scale_i is what the tolerance applies to
  double tolerance = 1e-6;  // max |g_i / scale_i| at convergence
  int max_iterations = 30;
  VectorXd max_change;  // largest change of each unknown in one step (empty: none)
  /// Jacobian once, then Broyden's rank-one updates (Broyden 1965): one evaluation per iteration
  /// instead of 2n + 1, for an expensive g (a flow behind it). Re-evaluated by differences when a
  /// step fails to lower the residual.
  bool broyden = false;
  /// Called after each iteration with (iteration, unknowns, scaled residual): progress lines.
  std::function<void(int, const VectorXd&, double)> on_iteration;
};

/// Newton's method on g(z) = 0 with a central-difference Jacobian (each iteration, or once with
/// Broyden updates) and a step halved (up to `halvings` times) while it does not lower the scaled
/// residual. Throws core::ConfigError on mismatched sizes.
TrimResult solve_trim(const std::function<VectorXd(const VectorXd&)>& g, VectorXd z0, const TrimOptions& opt);

}  // namespace gyro::dynamics
