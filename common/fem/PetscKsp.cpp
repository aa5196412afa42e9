#include "common/fem/PetscKsp.hpp"

#include "common/Error.hpp"
#include "common/fem/PetscSession.hpp"

namespace systole::fem::petsc {

void check(PetscErrorCode code, const char* what) {
  if (code != 0) throw Error(std::string("PETSc failed in ") + what + " (error " + std::to_string(code) + ")");
}

Ksp::Ksp(MPI_Comm comm, const std::string& options, double relativeTolerance) : text_(options) {
  ensurePetsc();
  check(PetscOptionsCreate(&options_), "PetscOptionsCreate");
  if (PetscOptionsInsertString(options_, options.c_str()) != 0) {
    PetscOptionsDestroy(&options_);
    throw ConfigError("linear solver: PETSc cannot parse the options '" + options + "'");
  }
  check(KSPCreate(comm, &ksp_), "KSPCreate");
  check(PetscObjectSetOptions(reinterpret_cast<PetscObject>(ksp_), options_), "SetOptions");
  check(KSPSetTolerances(ksp_, relativeTolerance, 1e-50, PETSC_DEFAULT, 10000), "KSPSetTolerances");
  PC pc;
  check(KSPGetPC(ksp_, &pc), "KSPGetPC");
  check(PetscObjectSetOptions(reinterpret_cast<PetscObject>(pc), options_), "SetOptions");
}

Ksp::~Ksp() {
  if (ksp_) KSPDestroy(&ksp_);
  if (options_) PetscOptionsDestroy(&options_);
}

void Ksp::setOperator(Mat A) {
  check(KSPSetOperators(ksp_, A, A), "KSPSetOperators");
  check(KSPSetFromOptions(ksp_), "KSPSetFromOptions");
  if (KSPSetUp(ksp_) != 0) throw DataError("petsc: solver setup failed with options '" + text_ + "'");
}

void Ksp::solve(Vec b, Vec x) {
  if (KSPSolve(ksp_, b, x) != 0) throw DataError("petsc: KSPSolve failed with options '" + text_ + "'");
  KSPConvergedReason reason;
  check(KSPGetConvergedReason(ksp_, &reason), "KSPGetConvergedReason");
  PetscInt its = 0;
  KSPGetIterationNumber(ksp_, &its);
  iterations_ = static_cast<int>(its);
  if (reason < 0)
    throw DataError("petsc: the linear solve diverged (" + std::string(KSPConvergedReasons[reason]) +
                    ") with options '" + text_ + "'; try a direct solver or another preconditioner");
}

} // namespace systole::fem::petsc
