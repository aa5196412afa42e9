#include "fluid-solver/ns/CellAssembly.hpp"

#include "common/Error.hpp"
#include "fluid-solver/ns/StabilizedP1Kernel.hpp"
#include "fluid-solver/ns/TaylorHoodKernel.hpp"
#include "fluid-solver/ns/TaylorHoodTriangleKernel.hpp"

#include <algorithm>
#include <array>
#include <string>

namespace systole::fluid::ns {
namespace {

template <class Kernel, int Dim>
class KernelAssembly final : public CellAssembly {
  static constexpr int kNodes = Kernel::kVelocityNodes, kPressures = Kernel::kPressureNodes,
                       kSize = Kernel::kSize, kRepresentatives = kNodes + kPressures;

public:
  KernelAssembly(const VelocitySpace& space, const fem::SparsityPattern& pattern,
                 std::vector<int> cells, const BlockMatrix* blocks)
      : space_(space), cells_(std::move(cells)) {
    if (blocks) {
      // Equal order only: every field lives on the cell's kNodes nodes.
      if (kPressures != kNodes || blocks->fields() != Dim + 1)
        throw Error("fluid: blocked assembly needs the P1-P1 element (internal error)");
      // Cells in the order of their first block row: neighbouring cells then share blocks
      // while they are in cache (BlockMatrix.hpp).
      const auto first = [&](int c) {
        int row = blocks->nodes();
        for (int a = 0; a < kNodes; ++a) row = std::min(row, blocks->position(space_.cellNodes()[c][a]));
        return row;
      };
      std::vector<std::pair<int, int>> keyed;
      keyed.reserve(cells_.size());
      for (const int c : cells_) keyed.emplace_back(first(c), c);
      std::stable_sort(keyed.begin(), keyed.end());
      for (std::size_t k = 0; k < cells_.size(); ++k) cells_[k] = keyed[k].second;
      copyCellNodes();
      blockSlots_.resize(cells_.size() * kNodes * kNodes);
      for (std::size_t k = 0; k < cells_.size(); ++k) {
        const auto& cellNodes = space_.cellNodes()[cells_[k]];
        for (int a = 0; a < kNodes; ++a)
          for (int b = 0; b < kNodes; ++b)
            blockSlots_[(k * kNodes + a) * kNodes + b] = blocks->block(cellNodes[a], cellNodes[b]);
      }
    }
    if (blocks) return; // the CSR slots are for the other add()
    copyCellNodes();
    // Per cell and local row representative (velocity node a — all components share one column
    // layout — then each vertex), the offset of every local column within that CSR row.
    slots_.assign(cells_.size() * kRepresentatives * kSize, 0);
    std::array<int, kSize> global{};
    for (std::size_t k = 0; k < cells_.size(); ++k) {
      gatherIndices(cellNodes_[k], global);
      int* slots = slots_.data() + k * kRepresentatives * kSize;
      for (int rep = 0; rep < kRepresentatives; ++rep) {
        const int row = global[rep < kNodes ? rep : Dim * kNodes + rep - kNodes];
        const auto begin = pattern.columns.begin() + pattern.rowStart[row];
        const auto end = pattern.columns.begin() + pattern.rowStart[row + 1];
        for (int s = 0; s < kSize; ++s) {
          const auto found = std::lower_bound(begin, end, global[s]);
          if (found == end || *found != global[s])
            throw Error("fluid: sparsity pattern misses a cell coupling (internal error)");
          slots[rep * kSize + s] = static_cast<int>(found - begin);
        }
      }
    }
  }

  void add(const AssemblyInput& in, Eigen::VectorXd& residual,
           fem::SparseMatrix* jacobian) const override {
    if (jacobian && slots_.empty() && !cells_.empty())
      throw Error("fluid: CSR assembly of a blocked system (internal error)");
    const int* rowStart = jacobian ? jacobian->pattern().rowStart.data() : nullptr;
    double* matrix = jacobian ? jacobian->values().data() : nullptr;
    loop(in, residual, jacobian != nullptr,
         [&](std::size_t k, const std::array<int, kSize>& global,
             const typename Kernel::LocalMatrix& local) {
           const int* slots = slots_.data() + k * kRepresentatives * kSize;
           for (int r = 0; r < kSize; ++r) {
             const int rep = r < Dim * kNodes ? r % kNodes : kNodes + r - Dim * kNodes;
             double* row = matrix + rowStart[global[r]];
             const int* rowSlots = slots + rep * kSize;
             for (int s = 0; s < kSize; ++s) row[rowSlots[s]] += local(r, s);
           }
         });
  }

  void add(const AssemblyInput& in, Eigen::VectorXd& residual,
           BlockMatrix& jacobian) const override {
    if (blockSlots_.empty() && !cells_.empty())
      throw Error("fluid: blocked assembly without its block slots (internal error)");
    constexpr int F = Dim + 1; // fields per node; local unknown f·kNodes + a
    double* values = jacobian.values();
    loop(in, residual, true,
         [&](std::size_t k, const std::array<int, kSize>&, const typename Kernel::LocalMatrix& local) {
           const int* slots = blockSlots_.data() + k * kNodes * kNodes;
           for (int a = 0; a < kNodes; ++a)
             for (int b = 0; b < kNodes; ++b) {
               // PETSc's blocks are column-major: (row field f, column field g) at g·F + f.
               double* block = values + static_cast<std::size_t>(slots[a * kNodes + b]) * F * F;
               for (int g = 0; g < F; ++g)
                 for (int f = 0; f < F; ++f) block[g * F + f] += local(f * kNodes + a, g * kNodes + b);
             }
         });
  }

private:
  // Evaluates every cell, adds its residual and hands its local Jacobian (when `withJacobian`)
  // to `scatter(k, global indices, local matrix)`.
  template <class Scatter>
  void loop(const AssemblyInput& in, Eigen::VectorXd& residual, bool withJacobian,
            const Scatter& scatter) const {
    const int nodes = space_.nodeCount();
    const Eigen::VectorXd& x = *in.x;
    typename Kernel::LocalVector localResidual;
    typename Kernel::LocalMatrix localJacobian;
    typename Kernel::Values values;
    std::array<int, kSize> global{};
    for (std::size_t k = 0; k < cells_.size(); ++k) {
      const int c = cells_[k];
      const auto& cellNodes = cellNodes_[k];
      gatherIndices(cellNodes, global);
      for (int a = 0; a < kNodes; ++a) {
        const int node = cellNodes[a];
        for (int i = 0; i < Dim; ++i) {
          values.u(a, i) = x[i * nodes + node];
          values.w(a, i) = (*in.meshVelocity)(i, node);
          values.h(a, i) = (*in.history)(i, node);
          values.advecting(a, i) = in.advecting ? (*in.advecting)(i, node) : values.u(a, i);
        }
      }
      for (int b = 0; b < kPressures; ++b) {
        values.corners.col(b) = in.vertices->col(cellNodes[b]).template head<Dim>();
        values.p[b] = x[Dim * nodes + cellNodes[b]];
      }
      const double volume = kernel_.evaluate(values, in.coefficients, localResidual,
                                             withJacobian ? &localJacobian : nullptr);
      if (!(volume > 0))
        throw DataError("fluid mesh: cell " + std::to_string(c) + " is inverted at step " +
                        std::to_string(in.step));
      for (int r = 0; r < kSize; ++r) residual[global[r]] += localResidual[r];
      if (withJacobian) scatter(k, global, localJacobian);
    }
  }

  // The nodes of the cells in assembly order, side by side (the loop reads them in sequence).
  void copyCellNodes() {
    cellNodes_.resize(cells_.size());
    for (std::size_t k = 0; k < cells_.size(); ++k)
      for (int a = 0; a < kNodes; ++a) cellNodes_[k][a] = space_.cellNodes()[cells_[k]][a];
  }

  void gatherIndices(const std::array<int, kNodes>& cellNodes, std::array<int, kSize>& global) const {
    const int nodes = space_.nodeCount();
    for (int i = 0; i < Dim; ++i)
      for (int a = 0; a < kNodes; ++a) global[i * kNodes + a] = i * nodes + cellNodes[a];
    for (int b = 0; b < kPressures; ++b) global[Dim * kNodes + b] = Dim * nodes + cellNodes[b];
  }

  Kernel kernel_;
  const VelocitySpace& space_; // owned by the solver, which owns this assembly
  std::vector<int> cells_;
  std::vector<int> slots_;
  std::vector<std::array<int, kNodes>> cellNodes_; // per cell k: its velocity nodes
  std::vector<int> blockSlots_; // per cell, per node pair (a, b): the block's index (P1–P1)
};

} // namespace

std::unique_ptr<CellAssembly> CellAssembly::create(FlowElement element, const VelocitySpace& space,
                                                   const fem::SparsityPattern& pattern,
                                                   std::vector<int> cells, const BlockMatrix* blocks) {
  const bool p1 = element == FlowElement::StabilizedP1;
  if (blocks && !p1) throw Error("fluid: blocked assembly needs element p1p1 (internal error)");
  if (space.dim() == 2) {
    if (p1) return std::make_unique<KernelAssembly<StabilizedP1Kernel<2>, 2>>(space, pattern, std::move(cells), blocks);
    return std::make_unique<KernelAssembly<TaylorHoodTriangleKernel, 2>>(space, pattern, std::move(cells), nullptr);
  }
  if (p1) return std::make_unique<KernelAssembly<StabilizedP1Kernel<3>, 3>>(space, pattern, std::move(cells), blocks);
  return std::make_unique<KernelAssembly<TaylorHoodKernel<3>, 3>>(space, pattern, std::move(cells), nullptr);
}

} // namespace systole::fluid::ns
