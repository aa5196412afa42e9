#include "common/fem/PetscMatrix.hpp"

#include "common/Error.hpp"
#include "common/fem/PetscKsp.hpp"
#include "common/fem/PetscSession.hpp"

#include <petscvec.h>

#include <algorithm>

namespace systole::fem::petsc {

void copyIn(const Eigen::Ref<const Eigen::VectorXd>& from, Vec to, const std::vector<int>& index) {
  PetscScalar* values;
  check(VecGetArray(to, &values), "VecGetArray");
  for (Eigen::Index i = 0; i < from.size(); ++i) values[index.empty() ? i : index[i]] = from[i];
  check(VecRestoreArray(to, &values), "VecRestoreArray");
}

void copyOut(Vec from, Eigen::VectorXd& to, int size, const std::vector<int>& index) {
  const PetscScalar* values;
  check(VecGetArrayRead(from, &values), "VecGetArrayRead");
  to.resize(size);
  for (int i = 0; i < size; ++i) to[i] = values[index.empty() ? i : index[i]];
  check(VecRestoreArrayRead(from, &values), "VecRestoreArrayRead");
}

CsrMatrix::CsrMatrix() { ensurePetsc(); }

CsrMatrix::~CsrMatrix() { CsrMatrix::destroy(); }

void CsrMatrix::destroy() {
  if (matrix_) MatDestroy(&matrix_);
  if (rhs_) VecDestroy(&rhs_);
  if (solution_) VecDestroy(&solution_);
}

bool CsrMatrix::newPattern(const SparseMatrix& A) {
  if (matrix_ && pattern_ == &A.pattern()) return false;
  pattern_ = &A.pattern();
  keepAlive_ = A.sharedPattern();
  return true;
}

SequentialMatrix::~SequentialMatrix() { destroy(); }

// Preallocated from the CSR pattern itself (sorted columns, every entry stored), PETSc's value
// array has the pattern's layout: later values are copied in one piece, not inserted row by row.
Mat SequentialMatrix::assign(const SparseMatrix& A) {
  if (newPattern(A)) {
    destroy();
    const auto& pattern = A.pattern();
    const PetscInt n = pattern.rows;
    const std::vector<PetscInt> rows(pattern.rowStart.begin(), pattern.rowStart.end());
    const std::vector<PetscInt> columns(pattern.columns.begin(), pattern.columns.end());
    check(MatCreate(PETSC_COMM_SELF, &matrix_), "MatCreate");
    check(MatSetSizes(matrix_, n, n, n, n), "MatSetSizes");
    check(MatSetType(matrix_, MATSEQAIJ), "MatSetType");
    check(MatSeqAIJSetPreallocationCSR(matrix_, rows.data(), columns.data(), A.values().data()),
          "MatSeqAIJSetPreallocationCSR");
    check(MatCreateVecs(matrix_, &solution_, &rhs_), "MatCreateVecs");
    return matrix_;
  }
  MatInfo info;
  check(MatGetInfo(matrix_, MAT_LOCAL, &info), "MatGetInfo");
  if (static_cast<std::size_t>(info.nz_used) != A.values().size())
    throw Error("petsc: the matrix pattern changed in place (internal error)");
  PetscScalar* values;
  check(MatSeqAIJGetArray(matrix_, &values), "MatSeqAIJGetArray");
  std::copy(A.values().begin(), A.values().end(), values);
  check(MatSeqAIJRestoreArray(matrix_, &values), "MatSeqAIJRestoreArray"); // marks them changed
  return matrix_;
}

void SequentialMatrix::store(Eigen::VectorXd& x) {
  PetscInt size;
  check(VecGetSize(solution_, &size), "VecGetSize");
  copyOut(solution_, x, static_cast<int>(size));
}

DistributedMatrix::~DistributedMatrix() { destroy(); }

void DistributedMatrix::destroy() {
  if (all_) VecDestroy(&all_);
  if (toAll_) VecScatterDestroy(&toAll_);
  CsrMatrix::destroy();
}

// Rows split in contiguous ranges; preallocated per row for the diagonal and off-diagonal blocks.
void DistributedMatrix::create(const SparsityPattern& pattern) {
  const PetscInt n = pattern.rows;
  const int rank = worldRank(), size = worldSize();
  first_ = static_cast<PetscInt>(static_cast<long long>(n) * rank / size);
  last_ = static_cast<PetscInt>(static_cast<long long>(n) * (rank + 1) / size);
  std::vector<PetscInt> diagonal(last_ - first_), offDiagonal(last_ - first_);
  for (PetscInt r = first_; r < last_; ++r) {
    for (int k = pattern.rowStart[r]; k < pattern.rowStart[r + 1]; ++k) {
      const int c = pattern.columns[k];
      (c >= first_ && c < last_ ? diagonal : offDiagonal)[r - first_]++;
    }
  }
  check(MatCreateAIJ(PETSC_COMM_WORLD, last_ - first_, last_ - first_, n, n, 0, diagonal.data(), 0,
                     offDiagonal.data(), &matrix_),
        "MatCreateAIJ");
  check(MatSetOption(matrix_, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE), "MatSetOption");
  check(MatCreateVecs(matrix_, &solution_, &rhs_), "MatCreateVecs");
  check(VecScatterCreateToAll(solution_, &toAll_, &all_), "VecScatterCreateToAll");
}

Mat DistributedMatrix::assign(const SparseMatrix& A) {
  if (newPattern(A)) {
    destroy();
    create(A.pattern());
  }
  const auto& pattern = A.pattern();
  check(MatZeroEntries(matrix_), "MatZeroEntries");
  // Each rank sends the nonzeros of its part for rows others own (skipping the zeros of rows its
  // cells do not touch keeps the traffic to the partition boundary), but sets EVERY pattern
  // entry of its own rows, zeros included. Otherwise the first assembly, which compresses away
  // preallocated slots nobody set, loses entries that are zero in the first operator (e.g. the
  // cross-component blocks of a mass matrix) and a later operator would need new nonzeros.
  std::vector<PetscInt> cols;
  std::vector<PetscScalar> values;
  for (PetscInt r = 0; r < pattern.rows; ++r) {
    const bool own = r >= first_ && r < last_;
    cols.clear();
    values.clear();
    for (int k = pattern.rowStart[r]; k < pattern.rowStart[r + 1]; ++k) {
      if (!own && A.values()[k] == 0.0) continue;
      cols.push_back(pattern.columns[k]);
      values.push_back(A.values()[k]);
    }
    if (!cols.empty())
      check(MatSetValues(matrix_, 1, &r, static_cast<PetscInt>(cols.size()), cols.data(),
                         values.data(), ADD_VALUES),
            "MatSetValues");
  }
  check(MatAssemblyBegin(matrix_, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(matrix_, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  return matrix_;
}

void DistributedMatrix::store(Eigen::VectorXd& x) {
  check(VecScatterBegin(toAll_, solution_, all_, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
  check(VecScatterEnd(toAll_, solution_, all_, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
  PetscInt size;
  check(VecGetSize(all_, &size), "VecGetSize");
  copyOut(all_, x, static_cast<int>(size));
}

} // namespace systole::fem::petsc
