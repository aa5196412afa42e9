#pragma once
// The one PETSc KSP set-up of every solver (fem::PetscSolver, fem::DistributedPetscSolver, the
// fluid's ns::PetscLinearSolver): options from strings, tolerances, operator, solve, and the
// convergence facts a caller words its own message from.
//
// Options go to PETSc's global database under a prefix of this KSP's own ("-fem3_ksp_type cg"),
// so two solvers in one process never mix options, and the objects PETSc creates inside the
// KSP (field-split blocks, the MUMPS factor), which look options up by their inherited prefix,
// see them too.
#include <petscksp.h>

#include <string>

namespace systole::fem::petsc {

/// Throws Error naming the PETSc call when `code` is not 0.
void check(PetscErrorCode code, const char* what);

class Ksp {
public:
  /// `defaults`, then `options` (the user's, so they win; e.g. "-ksp_type cg -pc_type hypre"),
  /// both without prefix; `name` starts the prefix ("fem" → "fem3_"). The relative tolerance
  /// and iteration limit are set before the options are read (-ksp_rtol in them wins). Throws
  /// ConfigError when PETSc cannot parse the options.
  Ksp(MPI_Comm comm, const std::string& name, const std::string& defaults,
      const std::string& options, double relativeTolerance, int maxIterations = 10000);
  ~Ksp();
  Ksp(const Ksp&) = delete;
  Ksp& operator=(const Ksp&) = delete;

  KSP get() const { return ksp_; }
  /// The operator of the following solves, set up (factorized, or the preconditioner built)
  /// unless `reusePreconditioner` keeps the last one's. Throws DataError when the set-up fails.
  void setOperator(Mat A, bool reusePreconditioner = false);
  /// x = A⁻¹ b, from x when `nonzeroGuess` (else from 0), in at most `maxIterations` (0: the
  /// configured limit). False when the KSP diverged or ran out of iterations (reason()); throws
  /// DataError when PETSc fails.
  bool solve(Vec b, Vec x, bool nonzeroGuess = false, int maxIterations = 0);

  /// Relative tolerance of the following solves; 0 returns to the configured one.
  void setRelativeTolerance(double tolerance) { requestedTolerance_ = tolerance; }
  int maxIterations() const { return static_cast<int>(maxIterations_); } ///< options included
  int iterations() const { return iterations_; } ///< of the last solve
  const char* reason() const;                    ///< of the last solve
  /// ‖r‖ / ‖b‖ of the last solve, with r the residual the KSP monitors (true or preconditioned).
  double residualRatio() const;
  const std::string& options() const { return options_; }

private:
  KSP ksp_ = nullptr;
  Vec lastRhs_ = nullptr; // borrowed, for residualRatio()
  std::string options_;
  PetscReal configuredTolerance_ = 0;
  PetscInt maxIterations_ = 0;
  double requestedTolerance_ = 0;
  int iterations_ = 0;
  KSPConvergedReason reason_ = KSP_CONVERGED_ITERATING;
};

} // namespace systole::fem::petsc
