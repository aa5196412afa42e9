#include "common/fem/PetscSolver.hpp"

#include "common/fem/PetscKsp.hpp"

namespace systole::fem {

using petsc::check;

struct PetscSolver::State {
  State(const std::string& options, double tolerance) : ksp(PETSC_COMM_SELF, options, tolerance) {}
  petsc::Ksp ksp;
  Mat A = nullptr;
  Vec b = nullptr, x = nullptr;
  const SparsityPattern* pattern = nullptr;
  std::shared_ptr<const SparsityPattern> keepAlive;
};

PetscSolver::PetscSolver(const std::string& options, double relativeTolerance)
    : state_(std::make_unique<State>(options, relativeTolerance)), options_(options) {}

PetscSolver::~PetscSolver() {
  State& s = *state_;
  if (s.A) MatDestroy(&s.A);
  if (s.b) VecDestroy(&s.b);
  if (s.x) VecDestroy(&s.x);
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
  s.ksp.setOperator(s.A);
}

void PetscSolver::solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& solution) {
  State& s = *state_;
  PetscScalar* data;
  check(VecGetArray(s.b, &data), "VecGetArray");
  for (Eigen::Index i = 0; i < rhs.size(); ++i) data[i] = rhs[i];
  check(VecRestoreArray(s.b, &data), "VecRestoreArray");
  s.ksp.solve(s.b, s.x);
  const PetscScalar* out;
  check(VecGetArrayRead(s.x, &out), "VecGetArrayRead");
  solution.resize(rhs.size());
  for (Eigen::Index i = 0; i < rhs.size(); ++i) solution[i] = out[i];
  check(VecRestoreArrayRead(s.x, &out), "VecRestoreArrayRead");
}

int PetscSolver::lastIterations() const { return state_->ksp.iterations(); }

} // namespace systole::fem
