#include "fluid-solver/ns/CsrMatrix.hpp"

#include <algorithm>
#include <cassert>

namespace systole::fluid::ns {

CsrMatrix::CsrMatrix(const std::vector<std::vector<int>>& rowColumns) {
  rowStart_.reserve(rowColumns.size() + 1);
  rowStart_.push_back(0);
  for (const auto& row : rowColumns) {
    columns_.insert(columns_.end(), row.begin(), row.end());
    rowStart_.push_back(static_cast<int>(columns_.size()));
  }
  values_.assign(columns_.size(), 0.0);
}

int CsrMatrix::position(int row, int column) const {
  const auto begin = columns_.begin() + rowStart_[row];
  const auto end = columns_.begin() + rowStart_[row + 1];
  const auto found = std::lower_bound(begin, end, column);
  assert(found != end && *found == column);
  return static_cast<int>(found - columns_.begin());
}

void CsrMatrix::setIdentityRow(int row) {
  for (int k = rowStart_[row]; k < rowStart_[row + 1]; ++k)
    values_[k] = columns_[k] == row ? 1.0 : 0.0;
}

double CsrMatrix::at(int row, int column) const {
  const auto begin = columns_.begin() + rowStart_[row];
  const auto end = columns_.begin() + rowStart_[row + 1];
  const auto found = std::lower_bound(begin, end, column);
  return found != end && *found == column ? values_[found - columns_.begin()] : 0.0;
}

Eigen::VectorXd CsrMatrix::multiply(const Eigen::VectorXd& x) const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(rows());
  for (int r = 0; r < rows(); ++r)
    for (int k = rowStart_[r]; k < rowStart_[r + 1]; ++k) y[r] += values_[k] * x[columns_[k]];
  return y;
}

} // namespace systole::fluid::ns
