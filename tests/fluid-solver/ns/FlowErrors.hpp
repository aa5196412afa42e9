#pragma once
// Errors of a computed flow against an exact one, shared by the convergence tests.
#include "common/fem/Quadrature.hpp"
#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <cmath>

namespace systole::fluid::ns::test {

/// L² norm of u_h − exact(x) over the solver's mesh (2D or 3D, any element), with the simplex
/// rule of `degree`; u_h is evaluated through the velocity space's shape functions.
template <class Exact>
double velocityL2Error(const NavierStokesSolver& solver, int degree, const Exact& exact) {
  const auto& mesh = solver.mesh();
  const auto& space = solver.space();
  const int dim = space.dim();
  const auto& rule = fem::quadratureRule(dim == 2 ? fem::Shape::Triangle : fem::Shape::Tetrahedron, degree);
  Eigen::VectorXd lambda(dim + 1), values;
  double sum = 0.0;
  for (int c = 0; c < mesh.cellCount(); ++c) {
    const auto& cell = mesh.cells[c];
    Eigen::Matrix3d edges = Eigen::Matrix3d::Identity(); // the unit third column makes 2D det the area's
    for (int k = 0; k < dim; ++k) edges.col(k) = mesh.points.col(cell[k + 1]) - mesh.points.col(cell[0]);
    const double det = edges.determinant();
    for (int q = 0; q < rule.size(); ++q) {
      const Eigen::Vector3d& xi = rule.points[q];
      lambda[0] = 1 - xi.head(dim).sum();
      for (int k = 0; k < dim; ++k) lambda[k + 1] = xi[k];
      space.shapeValues(lambda, values);
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      for (int a = 0; a < space.cellNodeCount(); ++a)
        u += values[a] * solver.state().velocity.col(space.cellNodes()[c][a]);
      const Eigen::Vector3d x = mesh.points.col(cell[0]) + edges * xi;
      sum += rule.weights[q] * det * (u - exact(x)).squaredNorm();
    }
  }
  return std::sqrt(sum);
}

} // namespace systole::fluid::ns::test
