#pragma once
// The cell loop of the Navier–Stokes solver, for any element kernel (CellKernel.hpp): gathers each
// cell's corners and nodal fields, runs the kernel, and scatters the local residual and Jacobian
// into the global vector and the CSR matrix. The scatter goes through slots computed once from
// the sparsity pattern (per cell and local row, the offset of every local column within its CSR
// row), so that assembly does no search. P1–P1 can also assemble into a node-blocked matrix
// (BlockMatrix): per cell, the index of each of its node-pair blocks, computed once.
#include "common/fem/SparseMatrix.hpp"
#include "fluid-solver/ns/BlockMatrix.hpp"
#include "fluid-solver/ns/CellKernel.hpp"
#include "fluid-solver/ns/NavierStokesSettings.hpp"
#include "fluid-solver/ns/VelocitySpace.hpp"

#include <memory>
#include <vector>

namespace systole::fluid::ns {

/// The fields of one time level the cells are evaluated with (all 3 × velocity nodes).
struct AssemblyInput {
  const Eigen::Matrix3Xd* vertices = nullptr;     ///< mesh at the new level
  const Eigen::Matrix3Xd* meshVelocity = nullptr;
  const Eigen::Matrix3Xd* history = nullptr;      ///< Σ α_k u^k/Δt
  const Eigen::Matrix3Xd* advecting = nullptr;    ///< extrapolated velocity; null: the iterate
  const Eigen::VectorXd* x = nullptr;             ///< iterate: velocity components, then pressures
  KernelCoefficients coefficients;
  int step = 0;                                   ///< for the inverted-cell message
};

class CellAssembly {
public:
  virtual ~CellAssembly() = default;
  /// Adds the residual of `cells` to `residual` (sized) and, when given, the Jacobian to
  /// `jacobian` (which has the pattern the assembly was built for).
  virtual void add(const AssemblyInput& input, Eigen::VectorXd& residual,
                   fem::SparseMatrix* jacobian) const = 0;
  /// The same into the node-blocked matrix given to create() (P1–P1 only).
  virtual void add(const AssemblyInput& input, Eigen::VectorXd& residual,
                   BlockMatrix& jacobian) const = 0;

  /// The assembly for `element` on `space` (its degree matches the element), over `cells`;
  /// `blocks` (P1–P1 only, may be null): the blocked matrix the other add() will fill.
  static std::unique_ptr<CellAssembly> create(FlowElement element, const VelocitySpace& space,
                                              const fem::SparsityPattern& pattern,
                                              std::vector<int> cells,
                                              const BlockMatrix* blocks = nullptr);
};

} // namespace systole::fluid::ns
