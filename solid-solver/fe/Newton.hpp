#pragma once
// Newton–Raphson with backtracking line search for R(u) = 0 on the free dofs. The caller's
// `evaluate` fills R (constrained rows zero) and, when asked, the tangent ∂R/∂u with
// constrained rows/columns replaced by the identity. Converged when both
//   ‖R‖ ≤ residualTolerance · reference   and   ‖Δu‖ ≤ incrementTolerance · max(‖u‖, tiny),
// where `reference` is the norm of the load (given) or the first residual, whichever is larger.
// or when the increment reaches round-off (1e-13 ‖u‖: ‖R‖ has hit its floor). The line search
// works on the energy slope along Δu (secant steps) and halves steps that invert an element, up
// to `maxLineSearch` times. The full step's trial evaluation also assembles the tangent, so an
// accepted full step costs one assembly per iteration.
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
};

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  double residual = 0; ///< final ‖R‖
  std::vector<double> residuals; ///< ‖R‖ before the first and after each iteration
};

using ResidualFunction =
    std::function<void(const Eigen::VectorXd& u, Eigen::VectorXd& R, fem::SparseMatrix* K)>;

/// Iterates u in place. Throws DataError when it does not converge (naming iterations and the
/// residual), so a caller can cut the step.
NewtonResult solveNewton(const ResidualFunction& evaluate, Eigen::VectorXd& u,
                         fem::SparseMatrix& K, fem::LinearSolver& solver,
                         const NewtonSettings& settings, double loadNorm);

} // namespace systole::solid
