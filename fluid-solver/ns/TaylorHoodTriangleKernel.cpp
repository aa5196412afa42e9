#include "fluid-solver/ns/TaylorHoodTriangleKernel.hpp"

#include "common/fem/Quadrature.hpp"
#include "fluid-solver/ns/TaylorHoodKernel.hpp"

namespace systole::fluid::ns {
namespace {
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector36 = Eigen::Matrix<double, 36, 1>;
} // namespace

TaylorHoodTriangleKernel::TaylorHoodTriangleKernel() {
  mass_.setZero();
  stiffness_.setZero();
  coupling_.setZero();
  convection_.setZero();
  weightedMass_.setZero();
  Eigen::VectorXd N;
  Eigen::MatrixXd D;
  const auto& rule = fem::quadratureRule(fem::Shape::Triangle, 5);
  for (int q = 0; q < rule.size(); ++q) {
    const Eigen::Vector3d& xi = rule.points[q];
    Eigen::VectorXd lambda(3);
    lambda << 1.0 - xi[0] - xi[1], xi[0], xi[1];
    p2Shape(2, lambda, N, &D);
    const double w = rule.weights[q];
    for (int a = 0; a < 6; ++a) {
      for (int b = 0; b < 6; ++b) {
        const int ab = a + 6 * b;
        mass_(a, b) += w * N[a] * N[b];
        for (int k = 0; k < 3; ++k) {
          for (int l = 0; l < 3; ++l) stiffness_(ab, k + 3 * l) += w * D(a, k) * D(b, l);
          weightedMass_(ab, k) += w * N[a] * N[b] * lambda[k];
          for (int m = 0; m < 6; ++m) convection_(ab, m + 6 * k) += w * N[a] * N[m] * D(b, k);
        }
      }
      for (int q = 0; q < 3; ++q)
        for (int k = 0; k < 3; ++k) coupling_(a + 6 * q, k) += w * D(a, k) * lambda[q];
    }
  }
  for (int v = 0; v < 3; ++v) {
    p2Shape(2, Eigen::Vector3d::Unit(v), N, &D);
    vertexDerivative_[v] = D;
  }
}

double TaylorHoodTriangleKernel::evaluate(const Values& cell, const KernelCoefficients& k,
                                          LocalVector& residual, LocalMatrix* jacobian) const {
  const auto& corners = cell.corners;
  Eigen::Matrix2d J;
  J.col(0) = corners.col(1) - corners.col(0);
  J.col(1) = corners.col(2) - corners.col(0);
  const double det = J.determinant();
  residual.setZero();
  if (jacobian) jacobian->setZero();
  if (det <= 0.0) return det;
  const Eigen::Matrix2d inverse = J.inverse();
  Eigen::Matrix<double, 3, 2> grad; // row k: ∇λ_k
  grad.bottomRows<2>() = inverse;
  grad.row(0) = -inverse.colwise().sum();

  // A: the operator of every velocity component (mass, viscosity, convection by u − w).
  const Eigen::Matrix3d metric = grad * grad.transpose();
  Vector36 a = (k.viscosity * det) * (stiffness_ * Eigen::Map<const Eigen::Matrix<double, 9, 1>>(metric.data()));
  Eigen::Map<Matrix6> A(a.data());
  A += (k.density * k.alpha * det) * mass_;
  if (k.convection) {
    const Eigen::Matrix<double, 6, 3> beta = (cell.advecting - cell.w) * grad.transpose();
    const Vector36 c =
        (k.density * det) * (convection_ * Eigen::Map<const Eigen::Matrix<double, 18, 1>>(beta.data()));
    A += Eigen::Map<const Matrix6>(c.data());
  }
  Eigen::Matrix<double, 6, 3> C[2]; // −∫ ∂N_a/∂x_i λ_q
  for (int i = 0; i < 2; ++i) {
    const Eigen::Matrix<double, 18, 1> ci = -det * (coupling_ * grad.col(i));
    C[i] = Eigen::Map<const Eigen::Matrix<double, 6, 3>>(ci.data());
  }
  const Eigen::Matrix<double, 6, 2> history = (k.density * det) * (mass_ * cell.h);
  for (int i = 0; i < 2; ++i) {
    residual.segment<6>(6 * i) = A * cell.u.col(i) + history.col(i) + C[i] * cell.p;
    residual.tail<3>() += C[i].transpose() * cell.u.col(i);
  }
  if (!jacobian) return det;
  LocalMatrix& K = *jacobian;
  for (int i = 0; i < 2; ++i) {
    K.block<6, 6>(6 * i, 6 * i) = A;
    K.block<6, 3>(6 * i, 12) = C[i];
    K.block<3, 6>(12, 6 * i) = C[i].transpose();
  }
  if (k.convection && k.newton) {
    // ∂u_i/∂x_j is linear: Σ_v λ_v times its vertex value, against ∫ N_a N_b λ_v.
    Eigen::Matrix<double, 3, 4> gradient; // (v, i + 2 j)
    for (int v = 0; v < 3; ++v) {
      const Eigen::Matrix2d g = cell.u.transpose() * (vertexDerivative_[v] * grad);
      gradient.row(v) << g(0, 0), g(1, 0), g(0, 1), g(1, 1);
    }
    const Eigen::Matrix<double, 36, 4> blocks = (k.density * det) * (weightedMass_ * gradient);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        K.block<6, 6>(6 * i, 6 * j) += Eigen::Map<const Matrix6>(blocks.col(i + 2 * j).data());
  }
  return det;
}

} // namespace systole::fluid::ns
