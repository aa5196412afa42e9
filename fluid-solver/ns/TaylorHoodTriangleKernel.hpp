#pragma once
// The 2D Taylor–Hood element of TaylorHoodKernel<2> (same residual, Jacobian and local order),
// evaluated from reference-element integrals instead of a quadrature loop. On a straight triangle
// every term is a fixed reference integral times the cell's geometry (∇λ_k, det) and its nodal
// fields, so a cell costs a few small dense products. Measured (bench/fluid/coupled2d.cpp, a
// loaded 2-core machine): residual + Jacobian per Newton iteration on the Turek–Hron mesh 13.2 →
// 11.8 ms, flap 2.4 → 2.1 ms; what is left is mostly the scatter and zeroing the matrix (perf:
// this kernel 2.6 % of a lagged-lu step, the cell loop 4.9 %, memset 3.3 %). The tables are
// integrated once by the same degree-5 rule, which is exact for all of them, so both kernels
// agree to round-off (tests/fluid-solver/ns).
#include "fluid-solver/ns/CellKernel.hpp"

#include <Eigen/Dense>

namespace systole::fluid::ns {

class TaylorHoodTriangleKernel {
public:
  static constexpr int kVelocityNodes = 6;
  static constexpr int kPressureNodes = 3;
  static constexpr int kSize = 2 * kVelocityNodes + kPressureNodes;
  using LocalMatrix = Eigen::Matrix<double, kSize, kSize, Eigen::RowMajor>;
  using LocalVector = Eigen::Matrix<double, kSize, 1>;
  using Values = CellValues<2, kVelocityNodes>;

  TaylorHoodTriangleKernel();

  /// As TaylorHoodKernel<2>::evaluate (CellKernel.hpp).
  double evaluate(const Values& cell, const KernelCoefficients& k, LocalVector& residual,
                  LocalMatrix* jacobian) const;

private:
  // Reference integrals (weights sum to 1/2), 6 × 6 matrices stored as columns of 36 (a + 6 b).
  // N: P2 values, λ: P1 values, D_bk = ∂N_b/∂λ_k (linear in λ).
  Eigen::Matrix<double, 6, 6> mass_;           // ∫ N_a N_b
  Eigen::Matrix<double, 36, 9> stiffness_;     // column k + 3 l: ∫ D_ak D_bl
  Eigen::Matrix<double, 18, 3> coupling_;      // row a + 6 q, column k: ∫ D_ak λ_q
  Eigen::Matrix<double, 36, 18> convection_;   // column m + 6 k: ∫ N_a N_m D_bk
  Eigen::Matrix<double, 36, 3> weightedMass_;  // column v: ∫ N_a N_b λ_v
  Eigen::Matrix<double, 6, 3> vertexDerivative_[3]; // D at vertex v (∇u is P1: its vertex values)
};

} // namespace systole::fluid::ns
