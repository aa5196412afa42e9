#include "fluid-solver/ns/TaylorHoodKernel.hpp"

#include "common/fem/Quadrature.hpp"
#include "fluid-solver/ns/VelocitySpace.hpp"

namespace systole::fluid::ns {

void p2Shape(int dim, const Eigen::VectorXd& lambda, Eigen::VectorXd& values,
             Eigen::MatrixXd* byLambda) {
  const int vertices = dim + 1;
  static const std::vector<std::pair<int, int>> segment{{0, 1}};
  const auto& edges = dim == 1 ? segment : cellEdges(dim);
  const int n = vertices + static_cast<int>(edges.size());
  values.resize(n);
  if (byLambda) byLambda->setZero(n, vertices);
  for (int a = 0; a < vertices; ++a) {
    values[a] = lambda[a] * (2.0 * lambda[a] - 1.0);
    if (byLambda) (*byLambda)(a, a) = 4.0 * lambda[a] - 1.0;
  }
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [i, j] = edges[e];
    const int a = vertices + static_cast<int>(e);
    values[a] = 4.0 * lambda[i] * lambda[j];
    if (byLambda) {
      (*byLambda)(a, i) = 4.0 * lambda[j];
      (*byLambda)(a, j) = 4.0 * lambda[i];
    }
  }
}

template <int Dim>
TaylorHoodKernel<Dim>::TaylorHoodKernel() {
  // Degree 5 is exact for the convective term (P2 · P1-gradient · P2) on straight cells.
  const auto& rule = fem::quadratureRule(Dim == 2 ? fem::Shape::Triangle : fem::Shape::Tetrahedron, 5);
  for (int q = 0; q < rule.size(); ++q) {
    Eigen::VectorXd lambda(Dim + 1);
    lambda[0] = 1.0;
    for (int k = 0; k < Dim; ++k) {
      lambda[k + 1] = rule.points[q][k];
      lambda[0] -= rule.points[q][k];
    }
    Eigen::VectorXd values;
    Eigen::MatrixXd byLambda;
    p2Shape(Dim, lambda, values, &byLambda);
    points_.push_back({rule.weights[q], values, lambda, byLambda});
  }
}

template <int Dim>
double TaylorHoodKernel<Dim>::evaluate(const Values& cell, const KernelCoefficients& k,
                                       LocalVector& residual, LocalMatrix* jacobian) const {
  const auto& vertices = cell.corners;
  const auto& u = cell.u;
  const auto& w = cell.w;
  const auto& h = cell.h;
  const auto& p = cell.p;
  constexpr int d = Dim, n2 = kVelocityNodes, n1 = kPressureNodes;
  using Square = Eigen::Matrix<double, d, d>;
  using Gradients = Eigen::Matrix<double, n2, d>;
  using NodeSquare = Eigen::Matrix<double, n2, n2>;
  using Coupling = Eigen::Matrix<double, n2, n1>;
  Square J;
  for (int c = 0; c < d; ++c) J.col(c) = vertices.col(c + 1) - vertices.col(0);
  const double det = J.determinant();
  residual.setZero();
  if (jacobian) jacobian->setZero();
  if (det <= 0.0) return det;
  // ∇λ_k: rows of J⁻¹ for k ≥ 1; ∇λ_0 = −Σ.
  const Square inverse = J.inverse();
  Eigen::Matrix<double, n1, d> lambdaGradient;
  lambdaGradient.template bottomRows<d>() = inverse;
  lambdaGradient.row(0) = -inverse.colwise().sum();

  // Per cell, the Jacobian is accumulated by blocks: A (the same in every diagonal velocity
  // block), the velocity–pressure coupling, and the Newton blocks added per point.
  NodeSquare A = NodeSquare::Zero();
  Coupling couplingBlock[d];
  for (int i = 0; i < d; ++i) couplingBlock[i].setZero();
  Eigen::Matrix<double, n2, d> momentum = Eigen::Matrix<double, n2, d>::Zero();
  Eigen::Matrix<double, n1, 1> continuity = Eigen::Matrix<double, n1, 1>::Zero();
  for (const Point& point : points_) {
    const double dx = point.weight * det;
    const auto& N = point.shape;
    const auto& L = point.linear;
    const Gradients G = point.shapeByLambda * lambdaGradient;
    const Eigen::Matrix<double, d, 1> uq = u.transpose() * N;
    const Eigen::Matrix<double, d, 1> cq = (cell.advecting - w).transpose() * N;
    const Eigen::Matrix<double, d, 1> hq = h.transpose() * N;
    const Square gradU = u.transpose() * G; // gradU(i, j) = ∂u_i/∂x_j
    const double pq = p.dot(L);
    const double divergence = gradU.trace();
    Eigen::Matrix<double, d, 1> acceleration = k.alpha * uq + hq;
    if (k.convection) acceleration += gradU * cq;
    momentum.noalias() += dx * (k.density * N * acceleration.transpose() +
                                k.viscosity * G * gradU.transpose() - pq * G);
    continuity.noalias() -= (dx * divergence) * L;
    if (!jacobian) continue;
    const NodeSquare NN = N * N.transpose();
    A.noalias() += (dx * k.density * k.alpha) * NN;
    A.noalias() += (dx * k.viscosity) * (G * G.transpose());
    if (k.convection) {
      const Eigen::Matrix<double, n2, 1> cDotGrad = G * cq;
      A.noalias() += (dx * k.density) * (N * cDotGrad.transpose());
      if (k.newton)
        for (int i = 0; i < d; ++i)
          for (int j = 0; j < d; ++j)
            jacobian->template block<n2, n2>(i * n2, j * n2).noalias() +=
                (dx * k.density * gradU(i, j)) * NN;
    }
    for (int i = 0; i < d; ++i) couplingBlock[i].noalias() -= dx * G.col(i) * L.transpose();
  }
  for (int i = 0; i < d; ++i) residual.template segment<n2>(i * n2) = momentum.col(i);
  residual.template tail<n1>() = continuity;
  if (!jacobian) return det;
  LocalMatrix& K = *jacobian;
  for (int i = 0; i < d; ++i) {
    K.template block<n2, n2>(i * n2, i * n2) += A;
    K.template block<n2, n1>(i * n2, d * n2) = couplingBlock[i];
    K.template block<n1, n2>(d * n2, i * n2) = couplingBlock[i].transpose();
  }
  return det;
}

template class TaylorHoodKernel<2>;
template class TaylorHoodKernel<3>;

} // namespace systole::fluid::ns
