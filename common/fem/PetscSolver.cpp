#include "common/fem/PetscSolver.hpp"

#include "common/Error.hpp"
#include "common/fem/PetscSession.hpp"

#include <petscksp.h>

namespace systole::fem {
namespace {

void check(PetscErrorCode code, const char* what) {
  if (code != 0) throw Error(std::string("PETSc failed in ") + what + " (error " + std::to_string(code) + ")");
}

} // namespace

struct PetscSolver::State {
  PetscOptions options = nullptr;
  KSP ksp = nullptr;
  Mat A = nullptr;
  Vec b = nullptr, x = nullptr;
  const SparsityPattern* pattern = nullptr;
  std::shared_ptr<const SparsityPattern> keepAlive;
  int iterations = 0;
};

PetscSolver::PetscSolver(const std::string& options, double relativeTolerance)
    : state_(std::make_unique<State>()), options_(options) {
  ensurePetsc();
  State& s = *state_;
  check(PetscOptionsCreate(&s.options), "PetscOptionsCreate");
  if (PetscOptionsInsertString(s.options, options.c_str()) != 0) {
    PetscOptionsDestroy(&s.options);
    throw ConfigError("linear solver: PETSc cannot parse the options '" + options + "'");
  }
  check(KSPCreate(PETSC_COMM_SELF, &s.ksp), "KSPCreate");
  check(PetscObjectSetOptions(reinterpret_cast<PetscObject>(s.ksp), s.options), "SetOptions");
  check(KSPSetTolerances(s.ksp, relativeTolerance, 1e-50, PETSC_DEFAULT, 10000), "KSPSetTolerances");
  PC pc;
  check(KSPGetPC(s.ksp, &pc), "KSPGetPC");
  check(PetscObjectSetOptions(reinterpret_cast<PetscObject>(pc), s.options), "SetOptions");
}

PetscSolver::~PetscSolver() {
  State& s = *state_;
  if (s.ksp) KSPDestroy(&s.ksp);
  if (s.A) MatDestroy(&s.A);
  if (s.b) VecDestroy(&s.b);
  if (s.x) VecDestroy(&s.x);
  if (s.options) PetscOptionsDestroy(&s.options);
}

void PetscSolver::setOperator(const SparseMatrix& matrix) {
  State& s = *state_;
  const auto& pattern = matrix.pattern();
  const PetscInt n = pattern.rows;
  if (s.pattern != &pattern) {
    if (s.A) MatDestroy(&s.A);
    if (s.b) VecDestroy(&s.b);
    if (s.x) VecDestroy(&s.x);
    std::vector<PetscInt> perRow(n);
    for (PetscInt r = 0; r < n; ++r) perRow[r] = pattern.rowStart[r + 1] - pattern.rowStart[r];
    check(MatCreateSeqAIJ(PETSC_COMM_SELF, n, n, 0, perRow.data(), &s.A), "MatCreateSeqAIJ");
    check(MatSetOption(s.A, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE), "MatSetOption");
    check(MatCreateVecs(s.A, &s.x, &s.b), "MatCreateVecs");
    s.pattern = &pattern;
    s.keepAlive = matrix.sharedPattern();
  }
  std::vector<PetscInt> cols;
  for (PetscInt r = 0; r < n; ++r) {
    const int begin = pattern.rowStart[r], count = pattern.rowStart[r + 1] - begin;
    cols.assign(pattern.columns.begin() + begin, pattern.columns.begin() + begin + count);
    check(MatSetValues(s.A, 1, &r, count, cols.data(), matrix.values().data() + begin,
                       INSERT_VALUES),
          "MatSetValues");
  }
  check(MatAssemblyBegin(s.A, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(s.A, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  check(KSPSetOperators(s.ksp, s.A, s.A), "KSPSetOperators");
  check(KSPSetFromOptions(s.ksp), "KSPSetFromOptions");
  if (KSPSetUp(s.ksp) != 0)
    throw DataError("petsc: solver setup failed with options '" + options_ + "'");
}

void PetscSolver::solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& solution) {
  State& s = *state_;
  PetscScalar* data;
  check(VecGetArray(s.b, &data), "VecGetArray");
  for (Eigen::Index i = 0; i < rhs.size(); ++i) data[i] = rhs[i];
  check(VecRestoreArray(s.b, &data), "VecRestoreArray");
  if (KSPSolve(s.ksp, s.b, s.x) != 0)
    throw DataError("petsc: KSPSolve failed with options '" + options_ + "'");
  KSPConvergedReason reason;
  check(KSPGetConvergedReason(s.ksp, &reason), "KSPGetConvergedReason");
  PetscInt its = 0;
  KSPGetIterationNumber(s.ksp, &its);
  s.iterations = static_cast<int>(its);
  if (reason < 0)
    throw DataError("petsc: the linear solve diverged (" + std::string(KSPConvergedReasons[reason]) +
                    ") with options '" + options_ + "'; try a direct solver or another preconditioner");
  const PetscScalar* out;
  check(VecGetArrayRead(s.x, &out), "VecGetArrayRead");
  solution.resize(rhs.size());
  for (Eigen::Index i = 0; i < rhs.size(); ++i) solution[i] = out[i];
  check(VecRestoreArrayRead(s.x, &out), "VecRestoreArrayRead");
}

int PetscSolver::lastIterations() const { return state_->iterations; }


} // namespace systole::fem
