#pragma once
// What PetscSolver (one rank) and DistributedPetscSolver (all ranks) share: a KSP with its own
// options database (so two solvers in one process never mix options), set up on an assembled
// matrix and solved with the convergence checks and messages of LinearSolver::solve.
#include <petscksp.h>

#include <string>

namespace systole::fem::petsc {

/// Throws Error naming the PETSc call when `code` is not 0.
void check(PetscErrorCode code, const char* what);

class Ksp {
public:
  /// Throws ConfigError when PETSc cannot parse `options`.
  Ksp(MPI_Comm comm, const std::string& options, double relativeTolerance);
  ~Ksp();
  Ksp(const Ksp&) = delete;
  Ksp& operator=(const Ksp&) = delete;

  /// KSPSetOperators(A, A), options, set-up; throws DataError when the set-up fails.
  void setOperator(Mat A);
  /// x = A⁻¹ b; throws DataError when the KSP fails or diverges.
  void solve(Vec b, Vec x);
  int iterations() const { return iterations_; }
  const std::string& options() const { return text_; }

private:
  PetscOptions options_ = nullptr;
  KSP ksp_ = nullptr;
  std::string text_;
  int iterations_ = 0;
};

} // namespace systole::fem::petsc
