#pragma once
// Element residual and Jacobian of the incompressible Navier–Stokes equations in ALE form on one
// straight-sided P2–P1 (Taylor–Hood) triangle or tetrahedron:
//
//   R_u(v) = ∫ ρ (α u + h) · v + ρ ((u − w)·∇)u · v + μ ∇u : ∇v − p ∇·v
//   R_p(q) = −∫ q ∇·u
//
// α u + h is the BDF time derivative at fixed reference (ALE) position: α = α0/Δt, h = Σ α_k u^k/Δt
// from earlier levels, nodal; w is the mesh velocity. This non-conservative ALE form integrates on
// the mesh at the new time level; a constant velocity field has zero gradient, zero nodal time
// derivative and therefore zero residual on any mesh motion: the discrete geometric conservation
// law holds exactly for constant states (tested in tests/fluid-solver/ns). The viscous term is in
// Laplacian form, whose natural condition (μ ∂u/∂n − p n = 0) is the do-nothing outflow that
// Poiseuille flow satisfies; on no-slip walls it gives the same force as the symmetric form.
//
// Local unknown order: velocity component i of local node a at i·n2 + a, then pressures. The
// convecting velocity is `advecting` − w (CellKernel.hpp): the iterate u for Newton and Picard.
#include "fluid-solver/ns/CellKernel.hpp"

#include <Eigen/Dense>

#include <vector>

namespace systole::fluid::ns {

/// Templated on the dimension so that every local array has a compile-time size: assembly is the
/// hot loop of a step, and fixed sizes let Eigen unroll and keep the element on the stack.
template <int Dim>
class TaylorHoodKernel {
public:
  static constexpr int kVelocityNodes = Dim == 2 ? 6 : 10;
  static constexpr int kPressureNodes = Dim + 1;
  static constexpr int kSize = Dim * kVelocityNodes + kPressureNodes;
  using LocalMatrix = Eigen::Matrix<double, kSize, kSize, Eigen::RowMajor>; // scattered by rows
  using LocalVector = Eigen::Matrix<double, kSize, 1>;
  using Values = CellValues<Dim, kVelocityNodes>;

  TaylorHoodKernel();

  /// Fills the residual and, when `jacobian` is not null, its derivative (CellKernel.hpp).
  double evaluate(const Values& cell, const KernelCoefficients& k, LocalVector& residual,
                  LocalMatrix* jacobian) const;

private:
  // Reference-element tables, computed once: P2 values, P1 values and ∂N_a/∂λ_k per point.
  struct Point {
    double weight;
    Eigen::Matrix<double, kVelocityNodes, 1> shape;
    Eigen::Matrix<double, kPressureNodes, 1> linear;
    Eigen::Matrix<double, kVelocityNodes, kPressureNodes> shapeByLambda;
  };
  std::vector<Point> points_;
};

extern template class TaylorHoodKernel<2>;
extern template class TaylorHoodKernel<3>;

/// P2 values and ∂/∂λ on a simplex of dimension `dim` (1..3) at barycentric `lambda` (d+1 entries),
/// vertex functions first, then edges in cellEdges/facetEdges order (dim 1: the one edge).
void p2Shape(int dim, const Eigen::VectorXd& lambda, Eigen::VectorXd& values,
             Eigen::MatrixXd* byLambda);

} // namespace systole::fluid::ns
