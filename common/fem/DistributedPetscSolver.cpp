#include "common/fem/DistributedPetscSolver.hpp"

#include "common/Error.hpp"
#include "common/fem/PetscSession.hpp"

#include <petscksp.h>

namespace systole::fem {
namespace {

void check(PetscErrorCode code, const char* what) {
  if (code != 0) throw Error(std::string("PETSc failed in ") + what + " (error " + std::to_string(code) + ")");
}

} // namespace

struct DistributedPetscSolver::State {
  PetscOptions options = nullptr;
  KSP ksp = nullptr;
  Mat A = nullptr;
  Vec b = nullptr, x = nullptr, all = nullptr;
  VecScatter toAll = nullptr;
  const SparsityPattern* pattern = nullptr;
  std::shared_ptr<const SparsityPattern> keepAlive;
  PetscInt first = 0, last = 0;
  int iterations = 0;
};

DistributedPetscSolver::DistributedPetscSolver(const std::string& options, double relativeTolerance)
    : state_(std::make_unique<State>()), options_(options) {
  ensurePetsc();
  State& s = *state_;
  check(PetscOptionsCreate(&s.options), "PetscOptionsCreate");
  if (PetscOptionsInsertString(s.options, options.c_str()) != 0) {
    PetscOptionsDestroy(&s.options);
    throw ConfigError("linear solver: PETSc cannot parse the options '" + options + "'");
  }
  check(KSPCreate(PETSC_COMM_WORLD, &s.ksp), "KSPCreate");
  check(PetscObjectSetOptions(reinterpret_cast<PetscObject>(s.ksp), s.options), "SetOptions");
  check(KSPSetTolerances(s.ksp, relativeTolerance, 1e-50, PETSC_DEFAULT, 10000), "KSPSetTolerances");
  PC pc;
  check(KSPGetPC(s.ksp, &pc), "KSPGetPC");
  check(PetscObjectSetOptions(reinterpret_cast<PetscObject>(pc), s.options), "SetOptions");
}

DistributedPetscSolver::~DistributedPetscSolver() {
  State& s = *state_;
  if (s.ksp) KSPDestroy(&s.ksp);
  if (s.A) MatDestroy(&s.A);
  if (s.b) VecDestroy(&s.b);
  if (s.x) VecDestroy(&s.x);
  if (s.all) VecDestroy(&s.all);
  if (s.toAll) VecScatterDestroy(&s.toAll);
  if (s.options) PetscOptionsDestroy(&s.options);
}

void DistributedPetscSolver::setOperator(const SparseMatrix& matrix) {
  State& s = *state_;
  const auto& pattern = matrix.pattern();
  const PetscInt n = pattern.rows;
  if (s.pattern != &pattern) {
    const int rank = worldRank(), size = worldSize();
    s.first = static_cast<PetscInt>(static_cast<long long>(n) * rank / size);
    s.last = static_cast<PetscInt>(static_cast<long long>(n) * (rank + 1) / size);
    std::vector<PetscInt> diagonal(s.last - s.first), offDiagonal(s.last - s.first);
    for (PetscInt r = s.first; r < s.last; ++r) {
      for (int k = pattern.rowStart[r]; k < pattern.rowStart[r + 1]; ++k) {
        const int c = pattern.columns[k];
        (c >= s.first && c < s.last ? diagonal : offDiagonal)[r - s.first]++;
      }
    }
    check(MatCreateAIJ(PETSC_COMM_WORLD, s.last - s.first, s.last - s.first, n, n, 0,
                       diagonal.data(), 0, offDiagonal.data(), &s.A),
          "MatCreateAIJ");
    // TODO: the preallocation above misses some entries under mpirun (not yet understood); let
    // PETSc allocate them rather than fail. Costs assembly time on the first operator only.
    check(MatSetOption(s.A, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_FALSE), "MatSetOption");
    check(MatCreateVecs(s.A, &s.x, &s.b), "MatCreateVecs");
    check(VecScatterCreateToAll(s.x, &s.toAll, &s.all), "VecScatterCreateToAll");
    s.pattern = &pattern;
    s.keepAlive = matrix.sharedPattern();
  }
  check(MatZeroEntries(s.A), "MatZeroEntries");
  std::vector<PetscInt> cols;
  std::vector<PetscScalar> values;
  for (PetscInt r = 0; r < n; ++r) {
    cols.clear();
    values.clear();
    for (int k = pattern.rowStart[r]; k < pattern.rowStart[r + 1]; ++k) {
      if (matrix.values()[k] == 0.0) continue; // rows this rank's cells do not touch
      cols.push_back(pattern.columns[k]);
      values.push_back(matrix.values()[k]);
    }
    if (!cols.empty())
      check(MatSetValues(s.A, 1, &r, static_cast<PetscInt>(cols.size()), cols.data(), values.data(),
                         ADD_VALUES),
            "MatSetValues");
  }
  check(MatAssemblyBegin(s.A, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(s.A, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  check(KSPSetOperators(s.ksp, s.A, s.A), "KSPSetOperators");
  check(KSPSetFromOptions(s.ksp), "KSPSetFromOptions");
  if (KSPSetUp(s.ksp) != 0)
    throw DataError("petsc: solver setup failed with options '" + options_ + "'");
}

void DistributedPetscSolver::solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& solution) {
  State& s = *state_;
  PetscScalar* data;
  check(VecGetArray(s.b, &data), "VecGetArray");
  for (PetscInt i = s.first; i < s.last; ++i) data[i - s.first] = rhs[i];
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
                    ") with options '" + options_ + "'");
  check(VecScatterBegin(s.toAll, s.x, s.all, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
  check(VecScatterEnd(s.toAll, s.x, s.all, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
  const PetscScalar* out;
  check(VecGetArrayRead(s.all, &out), "VecGetArrayRead");
  solution.resize(rhs.size());
  for (Eigen::Index i = 0; i < rhs.size(); ++i) solution[i] = out[i];
  check(VecRestoreArrayRead(s.all, &out), "VecRestoreArrayRead");
}

int DistributedPetscSolver::lastIterations() const { return state_->iterations; }

} // namespace systole::fem
