#pragma once
// Solvers for the assembled global system A x = b, behind one interface:
//  - "cholmod": SuiteSparse CHOLMOD supernodal Cholesky, the fast direct choice on one rank for
//    symmetric positive definite matrices (elasticity tangents away from buckling);
//  - "umfpack": SuiteSparse UMFPACK LU, one rank, any square matrix (non-symmetric tangents);
//  - "petsc": a PETSc KSP configured by a PETSc option string, e.g.
//      "-ksp_type cg -pc_type hypre -pc_hypre_type boomeramg"
//      "-ksp_type gmres -pc_type hypre"
//      "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps"
//    Each solver has its own option prefix (petsc::Ksp), so two solvers in one process never mix
//    options.
//  - "petsc-mpi": the same KSP over all ranks of PETSC_COMM_WORLD; each rank passes its partial
//    (own cells) matrix and the full right-hand side (see DistributedPetscSolver.hpp).
#include "common/fem/SparseMatrix.hpp"

#include <Eigen/Dense>

#include <memory>
#include <string>

namespace systole::fem {

struct LinearSolverOptions {
  std::string kind = "cholmod"; ///< "cholmod", "umfpack", "petsc" or "petsc-mpi"
  std::string petscOptions = "-ksp_type cg -pc_type hypre -pc_hypre_type boomeramg";
  double relativeTolerance = 1e-10; ///< for iterative KSPs (-ksp_rtol in the string wins)
};

class LinearSolver {
public:
  virtual ~LinearSolver() = default;
  /// Takes the matrix to solve with (factors it, or sets up the preconditioner). The matrix is
  /// copied; later changes to A need another call. The pattern may stay the same between calls
  /// (the symbolic analysis is then reused).
  virtual void setOperator(const SparseMatrix& A) = 0;
  /// x = A^{-1} b with the last operator. Throws DataError when the solve fails (not positive
  /// definite, KSP diverged), naming the solver and how to change it.
  virtual void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
  /// Iterations of the last solve (1 for direct solvers).
  virtual int lastIterations() const { return 1; }
  virtual std::string describe() const = 0;
};

/// Throws ConfigError for an unknown kind.
std::unique_ptr<LinearSolver> makeLinearSolver(const LinearSolverOptions& options);

} // namespace systole::fem
