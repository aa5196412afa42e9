#include "common/fem/DistributedPetscSolver.hpp"

#include "common/fem/PetscKsp.hpp"
#include "common/fem/PetscSession.hpp"

namespace systole::fem {

using petsc::check;

struct DistributedPetscSolver::State {
  State(const std::string& options, double tolerance) : ksp(PETSC_COMM_WORLD, options, tolerance) {}
  petsc::Ksp ksp;
  Mat A = nullptr;
  Vec b = nullptr, x = nullptr, all = nullptr;
  VecScatter toAll = nullptr;
  const SparsityPattern* pattern = nullptr;
  std::shared_ptr<const SparsityPattern> keepAlive;
  PetscInt first = 0, last = 0;
};

DistributedPetscSolver::DistributedPetscSolver(const std::string& options, double relativeTolerance)
    : state_(std::make_unique<State>(options, relativeTolerance)), options_(options) {}

DistributedPetscSolver::~DistributedPetscSolver() {
  State& s = *state_;
  if (s.A) MatDestroy(&s.A);
  if (s.b) VecDestroy(&s.b);
  if (s.x) VecDestroy(&s.x);
  if (s.all) VecDestroy(&s.all);
  if (s.toAll) VecScatterDestroy(&s.toAll);
}

void DistributedPetscSolver::setOperator(const SparseMatrix& matrix) {
  State& s = *state_;
  const auto& pattern = matrix.pattern();
  const PetscInt n = pattern.rows;
  if (s.pattern != &pattern) {
    if (s.A) MatDestroy(&s.A);
    if (s.b) VecDestroy(&s.b);
    if (s.x) VecDestroy(&s.x);
    if (s.all) VecDestroy(&s.all);
    if (s.toAll) VecScatterDestroy(&s.toAll);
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
    check(MatSetOption(s.A, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE), "MatSetOption");
    check(MatCreateVecs(s.A, &s.x, &s.b), "MatCreateVecs");
    check(VecScatterCreateToAll(s.x, &s.toAll, &s.all), "VecScatterCreateToAll");
    s.pattern = &pattern;
    s.keepAlive = matrix.sharedPattern();
  }
  check(MatZeroEntries(s.A), "MatZeroEntries");
  // Each rank sends the nonzeros of its part for rows others own (skipping the zeros of rows its
  // cells do not touch keeps the traffic to the partition boundary), but sets EVERY pattern
  // entry of its own rows, zeros included. Otherwise the first assembly, which compresses away
  // preallocated slots nobody set, loses entries that are zero in the first operator (e.g. the
  // cross-component blocks of a mass matrix) and a later operator would need new nonzeros.
  std::vector<PetscInt> cols;
  std::vector<PetscScalar> values;
  for (PetscInt r = 0; r < n; ++r) {
    const bool own = r >= s.first && r < s.last;
    cols.clear();
    values.clear();
    for (int k = pattern.rowStart[r]; k < pattern.rowStart[r + 1]; ++k) {
      if (!own && matrix.values()[k] == 0.0) continue;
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
  s.ksp.setOperator(s.A);
}

void DistributedPetscSolver::solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& solution) {
  State& s = *state_;
  PetscScalar* data;
  check(VecGetArray(s.b, &data), "VecGetArray");
  for (PetscInt i = s.first; i < s.last; ++i) data[i - s.first] = rhs[i];
  check(VecRestoreArray(s.b, &data), "VecRestoreArray");
  s.ksp.solve(s.b, s.x);
  check(VecScatterBegin(s.toAll, s.x, s.all, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
  check(VecScatterEnd(s.toAll, s.x, s.all, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
  const PetscScalar* out;
  check(VecGetArrayRead(s.all, &out), "VecGetArrayRead");
  solution.resize(rhs.size());
  for (Eigen::Index i = 0; i < rhs.size(); ++i) solution[i] = out[i];
  check(VecRestoreArrayRead(s.all, &out), "VecRestoreArrayRead");
}

int DistributedPetscSolver::lastIterations() const { return state_->ksp.iterations(); }

} // namespace systole::fem
