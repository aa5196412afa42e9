#pragma once
// The fluid's linear solves through PETSc KSP (fem::petsc::Ksp, the set-up shared with the solid's
// fem::PetscSolver, and its CSR matrix), on one rank (PETSC_COMM_SELF); over several ranks the
// solver uses fem::DistributedPetscSolver with distributedSolverOptions() (NavierStokesSolver.hpp).
//   direct:      LU by MUMPS (robust).
//   lagged-lu:   GMRES (right-preconditioned: it stops on the true residual) preconditioned by
//                the MUMPS LU of an earlier matrix — an earlier Newton iteration, time step or
//                coupling iteration: consecutive Jacobians differ little, and a factorization
//                costs ~15 of its triangular solves. It is refactored when GMRES needs more than
//                `laggedIterations` (then at the next solve) or fails (then at once, and the solve
//                repeated). The same answer as direct to the linear tolerance; the 2D default.
//   fieldsplit:  FGMRES preconditioned by an upper block-triangular Schur factorization
//                [A B^T; B 0]: the velocity block by one hypre BoomerAMG V-cycle, the Schur complement
//                by BoomerAMG on its "selfp" approximation B diag(A)^-1 B^T (the pressure Laplacian
//                that dominates at the time steps of pulsatile flow). Iteration counts stay bounded
//                as the mesh is refined; measured in tests/fluid-solver/ns.
//   ilu:         GMRES preconditioned by ILU(0) of the whole matrix (reverse Cuthill–McKee
//                order): no setup beyond one factorization, fast for the stabilized P1 system at
//                small time steps, where the mass matrix dominates; needs a nonzero pressure
//                diagonal (PSPG), so it is not for Taylor–Hood. Given a BlockMatrix, the matrix goes
//                to PETSc node by node (BAIJ): the same iterations, half the PETSc time of the
//                point-wise matrix on the bench pipe (bench/fluid).
// Extra PETSc options (e.g. "-ksp_monitor") can be appended; they apply to this solver only.
#include "common/fem/SparseMatrix.hpp"

#include <Eigen/Dense>

#include <memory>
#include <string>

namespace systole::fluid::ns {

class BlockMatrix;

enum class LinearSolverKind { Direct, FieldSplit, Ilu, LaggedLu };

struct LinearSolverSettings {
  LinearSolverKind kind = LinearSolverKind::Direct;
  /// Of the preconditioned residual (fieldsplit, ilu) or of the true one (lagged-lu).
  double relativeTolerance = 1e-10;
  int maxIterations = 1000;
  int laggedIterations = 4;         ///< lagged-lu: more GMRES iterations refactor
  /// lagged-lu inside Newton, first iteration (later ones: a tenth of it): Newton corrects what
  /// the linear solve leaves, so a loose tolerance costs no Newton iteration (flap bench: states
  /// within 1e-12 of direct's) and keeps one factorization for ~10 solves instead of ~1; tighter
  /// later, so that the stop test can end the iteration (flap: 2.93 → 2.57 per step).
  double newtonTolerance = 1e-4;

  std::string extraOptions;         ///< PETSc options, without the solver's prefix
};

/// The PETSc options of `settings` for fem::DistributedPetscSolver (several ranks), where the
/// kinds map to what a distributed matrix supports: a lagged LU is a plain LU there, ilu is
/// block-Jacobi ILU, and the field split finds the pressure block by its zero diagonal.
std::string distributedSolverOptions(const LinearSolverSettings& settings);

class PetscLinearSolver {
public:
  /// `velocityUnknowns`: the first unknowns are velocities, the rest pressures (for fieldsplit).
  PetscLinearSolver(const LinearSolverSettings& settings, int velocityUnknowns);
  ~PetscLinearSolver();
  PetscLinearSolver(const PetscLinearSolver&) = delete;
  PetscLinearSolver& operator=(const PetscLinearSolver&) = delete;

  /// Solves A x = b; returns the Krylov iteration count (1 for direct). Throws DataError when the
  /// solve fails or does not converge, with PETSc's reason. `reusePreconditioner` (iterative kinds
  /// only; ignored for direct, where it would change the answer) keeps the preconditioner built
  /// for the previous matrix: the Krylov solve still uses the new matrix, to the same tolerance.
  /// `guess` (iterative kinds; ignored by direct): the Krylov solve starts there instead of at
  /// zero; convergence stays relative to the preconditioned right-hand side, so a good guess
  /// saves iterations without loosening the answer.
  int solve(const fem::SparseMatrix& matrix, const Eigen::VectorXd& rhs, Eigen::VectorXd& x,
            bool reusePreconditioner = false, const Eigen::VectorXd* guess = nullptr);
  /// The same for a node-blocked matrix (P1–P1; the ilu kind), handed to PETSc node by node
  /// (BAIJ, one dense block of fields × fields per coupled node pair: factorization and products
  /// work block by block) and kept there: the first call moves its values into PETSc's matrix
  /// (BlockMatrix::useStorage), so later assemblies write PETSc's array directly. `matrix` must
  /// outlive this solver, keep its pattern, and be the one given to every call.
  int solve(BlockMatrix& matrix, const Eigen::VectorXd& rhs, Eigen::VectorXd& x,
            bool reusePreconditioner = false, const Eigen::VectorXd* guess = nullptr);

  /// Wall time of the last solve [s]: matrix copy, preconditioner setup, Krylov iterations.
  struct Timing {
    double matrix = 0, preconditioner = 0, krylov = 0;
  };
  const Timing& lastTiming() const;
  /// Relative tolerance of the following iterative solves (overriding settings and -ksp_rtol);
  /// 0 returns to those.
  void setRelativeTolerance(double tolerance);
  /// The residual the last solve left relative to its right-hand side: true (direct: 0, its
  /// round-off; lagged-lu) or preconditioned (fieldsplit, ilu).
  double lastResidualRatio() const;
  /// LU factorizations so far (direct and lagged-lu; other kinds: preconditioner setups).
  int factorizations() const;

private:
  int solveAssembled(const Eigen::VectorXd& rhs, Eigen::VectorXd& x, bool reuse,
                     const Eigen::VectorXd* guess);
  int krylovSolve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x, bool reuse,
                  const Eigen::VectorXd* guess, int maxIterations);
  [[noreturn]] void throwFailure() const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace systole::fluid::ns
