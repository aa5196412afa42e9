#include "fluid-solver/ns/StabilizedP1Kernel.hpp"

#include <cmath>

namespace systole::fluid::ns {

template <int Dim>
double StabilizedP1Kernel<Dim>::evaluate(const Values& cell, const KernelCoefficients& k,
                                         LocalVector& residual, LocalMatrix* jacobian) const {
  constexpr int d = Dim, n = kVelocityNodes;
  using Square = Eigen::Matrix<double, d, d>;
  using Vector = Eigen::Matrix<double, d, 1>;
  using NodeVector = Eigen::Matrix<double, n, 1>;
  using NodeSquare = Eigen::Matrix<double, n, n>;
  using NodeValues = Eigen::Matrix<double, n, d>;
  Square J;
  for (int c = 0; c < d; ++c) J.col(c) = cell.corners.col(c + 1) - cell.corners.col(0);
  const double det = J.determinant();
  if (det <= 0.0) {
    residual.setZero();
    if (jacobian) jacobian->setZero();
    return det;
  }
  const double volume = det / (d == 2 ? 2.0 : 6.0);
  // Row a of G: ∇λ_a, constant on the cell.
  const Square inverse = J.inverse();
  Eigen::Matrix<double, n, d> G;
  G.template bottomRows<d>() = inverse;
  G.row(0) = -inverse.colwise().sum();

  const double rho = k.density, mu = k.viscosity, nu = mu / rho;
  const NodeValues c = k.convection ? NodeValues(cell.advecting - cell.w) : NodeValues::Zero();
  const Vector meanC = c.colwise().mean().transpose();
  const Square metric = G.transpose() * G;
  const double transient = k.timeStep > 0 ? 4.0 / (k.timeStep * k.timeStep) : 0.0;
  const double tauM =
      1.0 / std::sqrt(transient + meanC.dot(metric * meanC) + 36.0 * nu * nu * metric.squaredNorm());
  const double tauC = 1.0 / (tauM * metric.trace());

  // Every integrand is a product of two P1 functions or of constants, so the integrals are
  // closed-form (no quadrature): M_ab = ∫ N_a N_b = |T| (1 + δ_ab)/((d+1)(d+2)), ∫ N_a = |T|/(d+1),
  // and with Kc_eb = c_e·∇N_b the convection (c·∇)N_b = Σ_e N_e Kc_eb is itself P1.
  const NodeSquare M = (volume / ((d + 1) * (d + 2))) * (NodeSquare::Identity() + NodeSquare::Ones());
  const double m = volume / (d + 1);
  const NodeSquare Kc = c * G.transpose();
  const NodeSquare MK = M * Kc;                 // ∫ N_a (c·∇)N_b
  const NodeSquare KtM = MK.transpose();        // ∫ (c·∇)N_a N_b
  const NodeSquare stiffness = volume * G * G.transpose();
  const NodeVector streamline = m * Kc.colwise().sum().transpose(); // ∫ (c·∇)N_a
  const NodeVector rate = streamline + NodeVector::Constant(k.alpha * m); // ∫ α N_b + (c·∇)N_b
  // Diagonal velocity block, the same for every component: mass, convection, viscosity, SUPG.
  const NodeSquare A = mu * stiffness + rho * (k.alpha * (M + tauM * KtM) + MK + tauM * (KtM * Kc));

  LocalMatrix local;
  LocalMatrix& K = jacobian ? *jacobian : local;
  K.setZero();
  for (int i = 0; i < d; ++i) {
    K.template block<n, n>(i * n, i * n) = A;
    for (int j = 0; j < d; ++j)
      K.template block<n, n>(i * n, j * n).noalias() +=
          (volume * rho * tauC) * G.col(i) * G.col(j).transpose();
    // −∫ p ∂_i N_a with SUPG's ∫ τ (c·∇)N_a ∂_i p; −∫ q ∂_i u_i with PSPG's −∫ τ ∂_i q (α u_i + (c·∇)u_i).
    K.template block<n, n>(i * n, d * n) =
        tauM * streamline * G.col(i).transpose() - m * G.col(i) * NodeVector::Ones().transpose();
    K.template block<n, n>(d * n, i * n) =
        -tauM * G.col(i) * rate.transpose() - m * NodeVector::Ones() * G.col(i).transpose();
  }
  K.template block<n, n>(d * n, d * n) = -(tauM / rho) * stiffness; // PSPG −∫ τ/ρ ∇q·∇p

  // The residual is K x plus the history terms (ρ h in the Galerkin, SUPG and PSPG parts).
  LocalVector x;
  for (int i = 0; i < d; ++i) x.template segment<n>(i * n) = cell.u.col(i);
  x.template tail<n>() = cell.p;
  residual.noalias() = K * x;
  const NodeSquare historyWeight = rho * (M + tauM * KtM);
  for (int i = 0; i < d; ++i) {
    residual.template segment<n>(i * n).noalias() += historyWeight * cell.h.col(i);
    residual.template tail<n>() -= (tauM * m * cell.h.col(i).sum()) * G.col(i);
  }
  return det;
}

template class StabilizedP1Kernel<2>;
template class StabilizedP1Kernel<3>;

} // namespace systole::fluid::ns
