#pragma once
// A square sparse matrix in compressed rows, with its pattern built once from the mesh
// connectivity (every pair of dofs that share a cell), so assembly never allocates. Dofs are
// numbered node-major: dof = node × dofsPerNode + component.
#include "common/fem/Mesh.hpp"

#include <Eigen/Dense>

#include <memory>
#include <vector>

namespace systole::fem {

struct SparsityPattern {
  int rows = 0;
  std::vector<int> rowStart; ///< size rows+1
  std::vector<int> columns;  ///< sorted within each row
  int nonZeros() const { return static_cast<int>(columns.size()); }
  /// Position of (row, col) in columns/values; -1 when not in the pattern.
  int find(int row, int col) const;

  /// Per cell of `block` and node pair (a, b), a × count + b: where node b's first column sits
  /// within each row of node a, counted from the row's start (every row of a node lists the same
  /// columns in a pattern from fromCells). What addNodeBlocks needs to scatter without search.
  std::vector<int> nodeBlockOffsets(const CellBlock& block, int dofsPerNode) const;

  /// The pattern of every dof pair that shares a cell of `blocks`.
  static std::shared_ptr<const SparsityPattern> fromCells(int nodeCount,
                                                          const std::vector<CellBlock>& blocks,
                                                          int dofsPerNode);
};

class SparseMatrix {
public:
  explicit SparseMatrix(std::shared_ptr<const SparsityPattern> pattern);
  const SparsityPattern& pattern() const { return *pattern_; }
  const std::shared_ptr<const SparsityPattern>& sharedPattern() const { return pattern_; }
  int rows() const { return pattern_->rows; }
  std::vector<double>& values() { return values_; }
  const std::vector<double>& values() const { return values_; }

  void setZero();
  /// Adds `value` at (row, col); the entry must be in the pattern (asserted).
  void add(int row, int col, double value);
  /// Adds a dense element matrix: K(i,j) goes to (dofs[i], dofs[j]); negative dofs are skipped.
  void add(const std::vector<int>& dofs, const Eigen::MatrixXd& K);
  /// Adds the element matrix of `count` nodes with `dofsPerNode` dofs each, rows and columns
  /// node-major (a × dofsPerNode + i). Needs the pattern of fromCells with the same dofsPerNode.
  /// `offsets`: the cell's count² entries of SparsityPattern::nodeBlockOffsets, or nullptr to
  /// search them (one search per node pair).
  void addNodeBlocks(const int* nodes, int count, int dofsPerNode, const int* offsets,
                     const Eigen::Ref<const Eigen::MatrixXd>& K);
  /// y = A x.
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  /// A ← (A + Aᵀ)/2 (the pattern is symmetric: it comes from cells).
  void symmetrize();
  /// Rows and columns of the dofs with fixed[dof] != 0 become those of the identity, which keeps a
  /// symmetric matrix symmetric (use with zero increments on those dofs).
  void constrain(const std::vector<char>& fixed);

private:
  std::shared_ptr<const SparsityPattern> pattern_;
  std::vector<double> values_;
};

} // namespace systole::fem
