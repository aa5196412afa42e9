#include "common/fem/PetscKsp.hpp"

#include "common/Error.hpp"
#include "common/fem/PetscSession.hpp"

#include <cctype>

namespace systole::fem::petsc {
namespace {

int nextPrefixNumber() {
  static int counter = 0;
  return counter++;
}

// "-ksp_type cg -pc_type hypre" → "-fem3_ksp_type cg -fem3_pc_type hypre": every option name (a
// '-' starting a word, before a letter: not a negative value) gets the prefix.
std::string prefixed(const std::string& options, const std::string& prefix) {
  std::string result;
  for (std::size_t i = 0; i < options.size(); ++i) {
    result += options[i];
    const bool startsWord = i == 0 || std::isspace(static_cast<unsigned char>(options[i - 1]));
    if (options[i] == '-' && startsWord && i + 1 < options.size() &&
        std::isalpha(static_cast<unsigned char>(options[i + 1])))
      result += prefix;
  }
  return result;
}

} // namespace

void check(PetscErrorCode code, const char* what) {
  if (code != 0)
    throw Error(std::string("PETSc failed in ") + what + " (error " + std::to_string(code) + ")");
}

Ksp::Ksp(MPI_Comm comm, const std::string& name, const std::string& defaults,
         const std::string& options, double relativeTolerance, int maxIterations)
    : options_(options) {
  ensurePetsc();
  const std::string prefix = name + std::to_string(nextPrefixNumber()) + "_";
  if (PetscOptionsInsertString(nullptr, prefixed(defaults + " " + options, prefix).c_str()) != 0)
    throw ConfigError("linear solver: PETSc cannot parse the options '" + options + "'");
  check(KSPCreate(comm, &ksp_), "KSPCreate");
  check(KSPSetOptionsPrefix(ksp_, prefix.c_str()), "KSPSetOptionsPrefix");
  check(KSPSetTolerances(ksp_, relativeTolerance, 1e-300, PETSC_DEFAULT, maxIterations), "KSPSetTolerances");
  check(KSPSetFromOptions(ksp_), "KSPSetFromOptions");
  PetscReal absolute, divergence;
  check(KSPGetTolerances(ksp_, &configuredTolerance_, &absolute, &divergence, &maxIterations_),
        "KSPGetTolerances");
}

Ksp::~Ksp() {
  if (ksp_) KSPDestroy(&ksp_);
}

void Ksp::setOperator(Mat A, bool reusePreconditioner) {
  check(KSPSetReusePreconditioner(ksp_, reusePreconditioner ? PETSC_TRUE : PETSC_FALSE),
        "KSPSetReusePreconditioner");
  check(KSPSetOperators(ksp_, A, A), "KSPSetOperators");
  if (KSPSetUp(ksp_) != 0) throw DataError("petsc: solver setup failed with options '" + options_ + "'");
}

bool Ksp::solve(Vec b, Vec x, bool nonzeroGuess, int maxIterations) {
  PetscReal relative, absolute, divergence;
  PetscInt limit;
  check(KSPGetTolerances(ksp_, &relative, &absolute, &divergence, &limit), "KSPGetTolerances");
  relative = requestedTolerance_ > 0 ? requestedTolerance_ : configuredTolerance_;
  limit = maxIterations > 0 ? maxIterations : maxIterations_;
  check(KSPSetTolerances(ksp_, relative, absolute, divergence, limit), "KSPSetTolerances");
  check(KSPSetInitialGuessNonzero(ksp_, nonzeroGuess ? PETSC_TRUE : PETSC_FALSE),
        "KSPSetInitialGuessNonzero");
  if (KSPSolve(ksp_, b, x) != 0) throw DataError("petsc: KSPSolve failed with options '" + options_ + "'");
  lastRhs_ = b;
  check(KSPGetConvergedReason(ksp_, &reason_), "KSPGetConvergedReason");
  PetscInt its = 0;
  check(KSPGetIterationNumber(ksp_, &its), "KSPGetIterationNumber");
  iterations_ = static_cast<int>(its);
  return reason_ >= 0;
}

const char* Ksp::reason() const { return KSPConvergedReasons[reason_]; }

double Ksp::residualRatio() const {
  PetscReal residual, norm;
  check(KSPGetResidualNorm(ksp_, &residual), "KSPGetResidualNorm");
  check(VecNorm(lastRhs_, NORM_2, &norm), "VecNorm");
  return norm > 0 ? residual / norm : 0.0;
}

} // namespace systole::fem::petsc
