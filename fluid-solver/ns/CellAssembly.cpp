#include "fluid-solver/ns/CellAssembly.hpp"

#include "common/Error.hpp"
#include "fluid-solver/ns/StabilizedP1Kernel.hpp"
#include "fluid-solver/ns/TaylorHoodKernel.hpp"

#include <algorithm>
#include <string>

namespace systole::fluid::ns {
namespace {

template <class Kernel, int Dim>
class KernelAssembly final : public CellAssembly {
  static constexpr int kNodes = Kernel::kVelocityNodes, kPressures = Kernel::kPressureNodes,
                       kSize = Kernel::kSize, kRepresentatives = kNodes + kPressures;

public:
  KernelAssembly(const VelocitySpace& space, const fem::SparsityPattern& pattern,
                 std::vector<int> cells)
      : space_(space), cells_(std::move(cells)) {
    // Per cell and local row representative (velocity node a — all components share one column
    // layout — then each vertex), the offset of every local column within that CSR row.
    slots_.assign(cells_.size() * kRepresentatives * kSize, 0);
    std::array<int, kSize> global{};
    for (std::size_t k = 0; k < cells_.size(); ++k) {
      gatherIndices(cells_[k], global);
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
    const int nodes = space_.nodeCount();
    const Eigen::VectorXd& x = *in.x;
    typename Kernel::LocalVector localResidual;
    typename Kernel::LocalMatrix localJacobian;
    typename Kernel::Values values;
    std::array<int, kSize> global{};
    const int* rowStart = jacobian ? jacobian->pattern().rowStart.data() : nullptr;
    double* matrix = jacobian ? jacobian->values().data() : nullptr;
    for (std::size_t k = 0; k < cells_.size(); ++k) {
      const int c = cells_[k];
      const auto& cellNodes = space_.cellNodes()[c];
      gatherIndices(c, global);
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
                                             jacobian ? &localJacobian : nullptr);
      if (!(volume > 0))
        throw DataError("fluid mesh: cell " + std::to_string(c) + " is inverted at step " +
                        std::to_string(in.step));
      for (int r = 0; r < kSize; ++r) residual[global[r]] += localResidual[r];
      if (!jacobian) continue;
      const int* slots = slots_.data() + k * kRepresentatives * kSize;
      for (int r = 0; r < kSize; ++r) {
        const int rep = r < Dim * kNodes ? r % kNodes : kNodes + r - Dim * kNodes;
        double* row = matrix + rowStart[global[r]];
        const int* rowSlots = slots + rep * kSize;
        for (int s = 0; s < kSize; ++s) row[rowSlots[s]] += localJacobian(r, s);
      }
    }
  }

private:
  void gatherIndices(int c, std::array<int, kSize>& global) const {
    const int nodes = space_.nodeCount();
    const auto& cellNodes = space_.cellNodes()[c];
    for (int i = 0; i < Dim; ++i)
      for (int a = 0; a < kNodes; ++a) global[i * kNodes + a] = i * nodes + cellNodes[a];
    for (int b = 0; b < kPressures; ++b) global[Dim * kNodes + b] = Dim * nodes + cellNodes[b];
  }

  Kernel kernel_;
  const VelocitySpace& space_; // owned by the solver, which owns this assembly
  std::vector<int> cells_;
  std::vector<int> slots_;
};

} // namespace

std::unique_ptr<CellAssembly> CellAssembly::create(FlowElement element, const VelocitySpace& space,
                                                   const fem::SparsityPattern& pattern,
                                                   std::vector<int> cells) {
  const bool p1 = element == FlowElement::StabilizedP1;
  if (space.dim() == 2) {
    if (p1) return std::make_unique<KernelAssembly<StabilizedP1Kernel<2>, 2>>(space, pattern, std::move(cells));
    return std::make_unique<KernelAssembly<TaylorHoodKernel<2>, 2>>(space, pattern, std::move(cells));
  }
  if (p1) return std::make_unique<KernelAssembly<StabilizedP1Kernel<3>, 3>>(space, pattern, std::move(cells));
  return std::make_unique<KernelAssembly<TaylorHoodKernel<3>, 3>>(space, pattern, std::move(cells));
}

} // namespace systole::fluid::ns
