#pragma once
// Element residual and Picard Jacobian of the incompressible ALE Navier–Stokes equations on one
// straight-sided equal-order P1–P1 triangle or tetrahedron, with residual-based SUPG/PSPG and
// grad-div stabilization (Tezduyar 1992; parameters after Bazilevs et al. 2007):
//
//   R_u(v) = ∫ ρ (α u + h + (c·∇)u) · v + μ ∇u : ∇v − p ∇·v            (Galerkin, as Taylor–Hood)
//          + ∫ τ_M (c·∇)v · r_M + ρ τ_C (∇·u)(∇·v)                       (SUPG, grad-div)
//   R_p(q) = −∫ q ∇·u − ∫ (τ_M/ρ) ∇q · r_M                               (PSPG)
//   r_M    = ρ (α u + h + (c·∇)u) + ∇p                                    (strong residual)
//
// c = advecting − w is the convecting velocity relative to the mesh; the viscous part of r_M,
// −μΔu, vanishes on P1 cells (the known inconsistency of P1 PSPG: the pressure converges at first
// order, measured in tests/fluid-solver/ns/StabilizedP1Test.cpp). Per cell, with the metric G = Σ_a ∇λ_a ∇λ_aᵀ of the barycentric
// gradients, ν = μ/ρ and c̄ the cell mean of c:
//   τ_M = (4/Δt² + c̄·G c̄ + 36 ν² G:G)^(−1/2),   τ_C = 1 / (τ_M tr G).
// Every stabilizing term is a multiple of the strong residual or of ∇·u, so constant states keep
// a zero residual on any mesh motion and the discrete GCL holds as for Taylor–Hood.
//
// The integrals are closed-form (products of P1 functions; no quadrature: assembly is half of a
// semi-implicit step). The Jacobian holds c and τ fixed (Picard): exact for the semi-implicit
// step, where c comes from the extrapolated velocity and the problem is linear. Newton is not
// offered for this element.
#include "fluid-solver/ns/CellKernel.hpp"

namespace systole::fluid::ns {

template <int Dim>
class StabilizedP1Kernel {
public:
  static constexpr int kVelocityNodes = Dim + 1;
  static constexpr int kPressureNodes = Dim + 1;
  static constexpr int kSize = (Dim + 1) * kVelocityNodes;
  using LocalMatrix = Eigen::Matrix<double, kSize, kSize, Eigen::RowMajor>;
  using LocalVector = Eigen::Matrix<double, kSize, 1>;
  using Values = CellValues<Dim, kVelocityNodes>;

  /// Fills the residual and, when `jacobian` is not null, its derivative (CellKernel.hpp).
  double evaluate(const Values& cell, const KernelCoefficients& k, LocalVector& residual,
                  LocalMatrix* jacobian) const;
};

extern template class StabilizedP1Kernel<2>;
extern template class StabilizedP1Kernel<3>;

} // namespace systole::fluid::ns
