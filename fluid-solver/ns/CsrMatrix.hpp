#pragma once
// A square sparse matrix in compressed rows with a fixed pattern: the pattern is built once from
// the mesh connectivity, then every Newton iteration only overwrites values (no triplet lists, no
// re-sorting), which keeps assembly cheap and lets PETSc reuse its symbolic factorization.
#include <Eigen/Dense>

#include <vector>

namespace systole::fluid::ns {

class CsrMatrix {
public:
  /// From the sorted, unique column lists of every row.
  explicit CsrMatrix(const std::vector<std::vector<int>>& rowColumns);

  int rows() const { return static_cast<int>(rowStart_.size()) - 1; }
  const std::vector<int>& rowStart() const { return rowStart_; }
  const std::vector<int>& columns() const { return columns_; }
  const std::vector<double>& values() const { return values_; }
  std::vector<double>& values() { return values_; }

  void setZero() { std::fill(values_.begin(), values_.end(), 0.0); }
  /// Adds to an entry of the pattern (asserts that it is one).
  void add(int row, int column, double value) { values_[position(row, column)] += value; }
  /// Replaces a row by the identity row (a Dirichlet condition).
  void setIdentityRow(int row);
  double at(int row, int column) const;
  Eigen::VectorXd multiply(const Eigen::VectorXd& x) const;

private:
  int position(int row, int column) const;
  std::vector<int> rowStart_, columns_;
  std::vector<double> values_;
};

} // namespace systole::fluid::ns
