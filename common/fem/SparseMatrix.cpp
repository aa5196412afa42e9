#include "common/fem/SparseMatrix.hpp"

#include <algorithm>
#include <cassert>

namespace systole::fem {

int SparsityPattern::find(int row, int col) const {
  const auto begin = columns.begin() + rowStart[row], end = columns.begin() + rowStart[row + 1];
  const auto it = std::lower_bound(begin, end, col);
  return (it != end && *it == col) ? static_cast<int>(it - columns.begin()) : -1;
}

std::vector<int> SparsityPattern::nodeBlockOffsets(const CellBlock& block, int dofsPerNode) const {
  const int n = block.nodesPerCell();
  std::vector<int> offsets(static_cast<std::size_t>(block.size()) * n * n);
  for (int c = 0; c < block.size(); ++c) {
    const int* nodes = block.cell(c);
    for (int a = 0; a < n; ++a) {
      const int row = nodes[a] * dofsPerNode;
      for (int b = 0; b < n; ++b) {
        const int k = find(row, nodes[b] * dofsPerNode);
        assert(k >= 0 && "node pair outside the sparsity pattern");
        offsets[(static_cast<std::size_t>(c) * n + a) * n + b] = k - rowStart[row];
      }
    }
  }
  return offsets;
}

std::shared_ptr<const SparsityPattern> SparsityPattern::fromCells(
    int nodeCount, const std::vector<CellBlock>& blocks, int dofsPerNode) {
  // Node graph first (small), then expanded to dofs.
  std::vector<std::vector<int>> neighbours(nodeCount);
  for (const auto& block : blocks) {
    const int n = block.nodesPerCell();
    for (int c = 0; c < block.size(); ++c) {
      const int* nodes = block.cell(c);
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) neighbours[nodes[a]].push_back(nodes[b]);
    }
  }
  auto pattern = std::make_shared<SparsityPattern>();
  pattern->rows = nodeCount * dofsPerNode;
  pattern->rowStart.assign(pattern->rows + 1, 0);
  for (auto& list : neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  std::size_t total = 0;
  for (const auto& list : neighbours) total += list.size();
  pattern->columns.reserve(total * dofsPerNode * dofsPerNode);
  for (int node = 0; node < nodeCount; ++node) {
    for (int i = 0; i < dofsPerNode; ++i) {
      const int row = node * dofsPerNode + i;
      for (int other : neighbours[node])
        for (int j = 0; j < dofsPerNode; ++j) pattern->columns.push_back(other * dofsPerNode + j);
      pattern->rowStart[row + 1] = static_cast<int>(pattern->columns.size());
    }
  }
  return pattern;
}

SparseMatrix::SparseMatrix(std::shared_ptr<const SparsityPattern> pattern)
    : pattern_(std::move(pattern)), values_(pattern_->nonZeros(), 0.0) {}

void SparseMatrix::setZero() { std::fill(values_.begin(), values_.end(), 0.0); }

void SparseMatrix::add(int row, int col, double value) {
  const int k = pattern_->find(row, col);
  assert(k >= 0 && "entry outside the sparsity pattern");
  values_[k] += value;
}

void SparseMatrix::add(const std::vector<int>& dofs, const Eigen::MatrixXd& K) {
  const int n = static_cast<int>(dofs.size());
  for (int i = 0; i < n; ++i) {
    if (dofs[i] < 0) continue;
    const int begin = pattern_->rowStart[dofs[i]], end = pattern_->rowStart[dofs[i] + 1];
    const int* cols = pattern_->columns.data();
    for (int j = 0; j < n; ++j) {
      if (dofs[j] < 0) continue;
      const int* it = std::lower_bound(cols + begin, cols + end, dofs[j]);
      assert(it != cols + end && *it == dofs[j]);
      values_[it - cols] += K(i, j);
    }
  }
}

void SparseMatrix::addNodeBlocks(const int* nodes, int count, int dofsPerNode, const int* offsets,
                                 const Eigen::Ref<const Eigen::MatrixXd>& K) {
  const int d = dofsPerNode;
  const int* cols = pattern_->columns.data();
  for (int a = 0; a < count; ++a) {
    const int row = nodes[a] * d;
    const int begin = pattern_->rowStart[row], end = pattern_->rowStart[row + 1];
    assert(pattern_->rowStart[row + d] - begin == d * (end - begin));
    for (int b = 0; b < count; ++b) {
      int offset;
      if (offsets) {
        offset = offsets[a * count + b];
      } else {
        const int* it = std::lower_bound(cols + begin, cols + end, nodes[b] * d);
        assert(it != cols + end && *it == nodes[b] * d);
        offset = static_cast<int>(it - cols) - begin;
      }
      for (int i = 0; i < d; ++i) {
        double* target = values_.data() + pattern_->rowStart[row + i] + offset;
        for (int k = 0; k < d; ++k) target[k] += K(a * d + i, b * d + k);
      }
    }
  }
}

void SparseMatrix::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  y.setZero(rows());
  for (int r = 0; r < rows(); ++r) {
    double sum = 0;
    for (int k = pattern_->rowStart[r]; k < pattern_->rowStart[r + 1]; ++k)
      sum += values_[k] * x[pattern_->columns[k]];
    y[r] = sum;
  }
}

void SparseMatrix::symmetrize() {
  for (int r = 0; r < rows(); ++r) {
    for (int k = pattern_->rowStart[r]; k < pattern_->rowStart[r + 1]; ++k) {
      const int c = pattern_->columns[k];
      if (c <= r) continue;
      const int t = pattern_->find(c, r);
      assert(t >= 0 && "pattern not symmetric");
      const double mean = 0.5 * (values_[k] + values_[t]);
      values_[k] = values_[t] = mean;
    }
  }
}

void SparseMatrix::constrain(const std::vector<char>& fixed) {
  for (int r = 0; r < rows(); ++r) {
    for (int k = pattern_->rowStart[r]; k < pattern_->rowStart[r + 1]; ++k) {
      const int c = pattern_->columns[k];
      if (fixed[r] || fixed[c]) values_[k] = (r == c) ? 1.0 : 0.0;
    }
  }
}

} // namespace systole::fem
