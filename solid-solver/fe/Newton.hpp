#pragma once
// Newton–Raphson with backtracking line search for R(u) = 0 on the free dofs: the loop of
// common/Newton.hpp with the convergence test, line search and tangent reuse below. The caller's
// `evaluate` fills R (constrained rows zero) and, when asked, the tangent ∂R/∂u with
// constrained rows/columns replaced by the identity, and returns the force scale of that
// evaluation: the largest norm among the terms R sums (load, internal force with reactions,
// inertia).
//
// Converged when both
//   ‖R‖ ≤ residualTolerance · reference   and   ‖δu‖ ≤ incrementTolerance · max(‖u‖, tiny),
// where `reference` is the largest of the given load norm, the first residual and the force
// scales of the evaluations (R sums terms of that size: its round-off floor is relative to them,
// not to a small load on a swinging body), and δu is the error estimate of the current iterate:
// the correction the factored tangent gives for its residual (one back-substitution, then
// applied). The increment just taken would measure the previous iterate's error, one iteration
// late under quadratic convergence. Also converged at the round-off floor: the increment at
// 1e-13 ‖u‖ or ‖R‖ at 1e-14 · reference. A start that passes both tests returns after that one
// back-substitution, with 0 iterations (a coupling window repeated with an unchanged load).
//
// The tangent: assembled and factored at the start (unless `factored` says the solver already
// holds one, e.g. from the last time step) and again after any iteration that reduced ‖R‖ by
// less than the factor `tangentReuse` (0: every iteration, full Newton with its quadratic
// convergence). A kept tangent costs a residual and a back-substitution per iteration instead of
// an assembly and a factorization (measured on the Turek-Hron flag, 1633 nodes, Δt = 1 ms: an
// iteration with a kept tangent is about an eighth of one with a fresh tangent; contracting
// 10-fold, it needs 4-5 of them where full Newton needs 2).
//
// The line search works on the energy slope along Δu (secant steps) and halves steps that invert
// an element, up to `maxLineSearch` times. Trial points are evaluated without the tangent.
#include "common/fem/LinearSolver.hpp"

#include <Eigen/Dense>

#include <functional>
#include <vector>

namespace systole::solid {

struct NewtonSettings {
  int maxIterations = 30;
  double residualTolerance = 1e-8;
  double incrementTolerance = 1e-8;
  int maxLineSearch = 6;
  /// Keep the factored tangent while each iteration reduces ‖R‖ at least this much; 0: a fresh
  /// tangent every iteration. Dynamic steps only (TimeIntegrator::step).
  double tangentReuse = 0.1;
};

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  int factorizations = 0; ///< tangents assembled and factored
  double residual = 0; ///< final ‖R‖
  double reference = 0; ///< the force scale ‖R‖ was tested against (residual / reference: relative)
  std::vector<double> residuals; ///< ‖R‖ before the first and after each iteration
};

/// Fills R(u) (and K when given) and returns the force scale of the evaluation [N].
using ResidualFunction =
    std::function<double(const Eigen::VectorXd& u, Eigen::VectorXd& R, fem::SparseMatrix* K)>;

/// Iterates u in place. `factored`: on entry, whether `solver` already holds a tangent of this
/// system to start with; on exit, whether it holds one (false after a failed factorization).
/// Throws DataError when it does not converge (naming iterations and the residual), so a
/// caller can cut the step.
NewtonResult solveNewton(const ResidualFunction& evaluate, Eigen::VectorXd& u,
                         fem::SparseMatrix& K, fem::LinearSolver& solver,
                         const NewtonSettings& settings, double loadNorm, bool& factored);

} // namespace systole::solid
