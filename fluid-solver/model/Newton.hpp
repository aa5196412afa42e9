#pragma once
// Newton's method (the loop of common/Newton.hpp) for the sparse nonlinear systems of the tube
// models: full Newton, one sparse LU (partial pivoting, natural ordering) per iteration, the
// pattern analysed once per solve, stopped by the update test.
#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <functional>
#include <string>

namespace systole::fluid {

struct NewtonOptions {
  /// Converged when max|Δu| <= tolerance × (1 + max|u|): relative for large entries (pressures),
  /// absolute near zero. 1e-10: quadratic convergence makes the remaining error ~1e-20, while a
  /// tighter bound can stall on round-off of stiff walls (E = 1e6: updates stagnate near 2e-11).
  double tolerance = 1e-10;
  int maxIterations = 30;
};

/// Fills the residual R(u) and the Jacobian dR/du.
using NewtonSystem = std::function<void(const Eigen::VectorXd& u, Eigen::VectorXd& residual,
                                        Eigen::SparseMatrix<double>& jacobian)>;

/// Solves R(u) = 0 starting from `u` (overwritten with the solution). Returns the iterations used
/// (>= 1: the start is always updated once). Throws DataError naming `what` when the Jacobian is
/// singular, an iterate is not finite, or the tolerance is not met in maxIterations.
int solveNewton(const NewtonSystem& system, Eigen::VectorXd& u, const NewtonOptions& options,
                const std::string& what);

} // namespace systole::fluid
