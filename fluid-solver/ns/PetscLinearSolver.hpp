#pragma once
// The fluid's linear solves through PETSc KSP, on one rank (PETSC_COMM_SELF); over several ranks
// the solver uses fem::DistributedPetscSolver instead (NavierStokesSolver.hpp).
//   direct:      LU by MUMPS (robust; the 2D default).
//   fieldsplit:  FGMRES preconditioned by an upper block-triangular Schur factorization
//                [A B^T; B 0]: the velocity block by one hypre BoomerAMG V-cycle, the Schur complement
//                by BoomerAMG on its "selfp" approximation B diag(A)^-1 B^T (the pressure Laplacian
//                that dominates at the time steps of pulsatile flow). Iteration counts stay bounded
//                as the mesh is refined; measured in tests/fluid-ns.
//   ilu:         GMRES preconditioned by ILU(0) of the whole matrix (reverse Cuthill–McKee
//                order): no setup beyond one factorization, fast for the stabilized P1 system at
//                small time steps, where the mass matrix dominates; needs a nonzero pressure
//                diagonal (PSPG), so it is not for Taylor–Hood. Given `blockNodes`, the matrix goes
//                to PETSc node by node (BAIJ): the same iterations, half the PETSc time of the
//                point-wise matrix on the bench pipe (bench/fluid).
// Extra PETSc options (e.g. "-ksp_monitor") can be appended; they apply to this solver only.
#include "common/fem/SparseMatrix.hpp"

#include <Eigen/Dense>

#include <memory>
#include <string>

namespace systole::fluid::ns {

enum class LinearSolverKind { Direct, FieldSplit, Ilu };

struct LinearSolverSettings {
  LinearSolverKind kind = LinearSolverKind::Direct;
  double relativeTolerance = 1e-10; ///< of the preconditioned residual (fieldsplit)
  int maxIterations = 1000;
  std::string extraOptions;         ///< PETSc options, without the solver's prefix
};

/// Initializes PETSc (and MPI) once per process; finalized at exit.
void ensurePetscInitialized();

class PetscLinearSolver {
public:
  /// `velocityUnknowns`: the first unknowns are velocities, the rest pressures (for fieldsplit).
  /// `blockNodes` > 0: the unknowns are fields of `blockNodes` values each, field by field, all
  /// fields on the same nodes (P1–P1); the ilu kind then hands PETSc the matrix node by node
  /// (BAIJ, one dense block of fields × fields per coupled node pair), whose factorization and
  /// products work block by block (bench/fluid).
  PetscLinearSolver(const LinearSolverSettings& settings, int velocityUnknowns, int blockNodes = 0);
  ~PetscLinearSolver();
  PetscLinearSolver(const PetscLinearSolver&) = delete;
  PetscLinearSolver& operator=(const PetscLinearSolver&) = delete;

  /// Solves A x = b; returns the Krylov iteration count (1 for direct). Throws DataError when the
  /// solve fails or does not converge, with PETSc's reason. `reusePreconditioner` (iterative kinds
  /// only; ignored for direct, where it would change the answer) keeps the preconditioner built
  /// for the previous matrix: the Krylov solve still uses the new matrix, to the same tolerance.
  int solve(const fem::SparseMatrix& matrix, const Eigen::VectorXd& rhs, Eigen::VectorXd& x,
            bool reusePreconditioner = false);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace systole::fluid::ns
