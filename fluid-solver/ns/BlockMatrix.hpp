#pragma once
// The Jacobian of an equal-order (P1–P1) system stored node by node: one dense block of
// fields × fields values per coupled node pair, in PETSc's SeqBAIJ layout (block rows by node,
// sorted block columns, each block column-major), so that the values can live in PETSc's own
// matrix (useStorage, by PetscLinearSolver::solve(BlockMatrix&, ...)): the cell loop adds each
// cell's 4 × 4 node blocks in place (CellAssembly) and PETSc factorizes them without a copy.
//
// Why not the point-wise CSR matrix plus a conversion: the CSR scatter puts a cell's 16 rows in 4
// distant field regions, and the copy into PETSc's blocks and the full copy kept for the wall
// forces each stream the whole matrix again. On the 35 000-tet bench pipe (bench/fluid) the
// assembly plus copy took 57 + 5 ms per step that way, 28–32 ms this way (with the ordering below).
//
// Unknown numbering is the solver's, field-major: unknown f·nodes + a is field f of node a. The
// block rows, though, are in reverse Cuthill–McKee order of the nodes (position(a)): gmsh's node
// numbers scatter a cell's blocks over the whole array, and on the 35 000-tet bench pipe (13 MB
// of blocks, beyond the caches) the cell loop and PETSc's products then wait on memory. The ILU
// factorization is done in this order (no second permutation in PETSc).
#include <Eigen/Dense>

#include <vector>

namespace systole::fluid::ns {

class BlockMatrix {
public:
  /// `neighbours[a]`: the nodes coupled to node a (sorted, a included); `fields` per node.
  BlockMatrix(const std::vector<std::vector<int>>& neighbours, int fields);

  int nodes() const { return static_cast<int>(rowStart_.size()) - 1; }
  /// The block row of node a (and, in columns(), its block column).
  int position(int a) const { return position_[a]; }
  const std::vector<int>& positions() const { return position_; }
  int fields() const { return fields_; }
  int rows() const { return nodes() * fields_; }
  const std::vector<int>& rowStart() const { return rowStart_; } ///< per block row, into columns()
  const std::vector<int>& columns() const { return columns_; }   ///< block columns (positions)
  double* values() { return values_; }
  const double* values() const { return values_; }
  std::size_t valueCount() const { return count_; }
  /// Moves the values to `storage` (valueCount() doubles, which must stay valid until detach())
  /// and works there from now on.
  void useStorage(double* storage);
  /// Moves the values back to this matrix's own storage.
  void detach();

  /// Index of the block coupling nodes a and b (mesh numbers); throws Error if the pattern lacks it.
  int block(int a, int b) const;
  void setZero();
  /// y = A x (both field-major).
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  /// Row `unknown` becomes `diagonal` on its own column and zero elsewhere (Dirichlet rows).
  void setIdentityRow(int unknown, double diagonal);
  /// Appends the values of row `unknown` (block by block, column field by column field) to `out`.
  void appendRow(int unknown, std::vector<double>& out) const;
  /// The product with x of row `unknown` as saved by appendRow at `row`; advances `row` past it.
  double savedRowProduct(int unknown, const double*& row, const Eigen::VectorXd& x) const;

private:
  int fields_;
  std::vector<int> rowStart_, columns_;
  std::vector<int> node_, position_; // block row → node, node → block row
  std::vector<double> own_;
  double* values_ = nullptr; // own_ or the storage given to useStorage
  std::size_t count_ = 0;
};

} // namespace systole::fluid::ns
