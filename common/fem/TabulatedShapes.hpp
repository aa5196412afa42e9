#pragma once
// Shape values and reference gradients of one cell type at the points of one quadrature rule,
// evaluated once per process: quadrature loops read them instead of evaluating the polynomials
// at every point of every cell (the values depend on the reference point only).
#include "common/fem/CellType.hpp"
#include "common/fem/Quadrature.hpp"

#include <Eigen/Dense>

#include <vector>

namespace systole::fem {

struct TabulatedShapes {
  const QuadratureRule* rule = nullptr;   ///< quadratureRule(shapeOf(type), degree)
  std::vector<Eigen::VectorXd> values;    ///< per point: N (nodeCount)
  std::vector<Eigen::MatrixXd> gradients; ///< per point: dN (nodeCount × dimension, row a = ∇_ξ N_a)

  int size() const { return rule->size(); }
  /// The one table for (type, degree): built on first use, thread-safe, valid for the process.
  static const TabulatedShapes& of(CellType type, int degree);
};

} // namespace systole::fem
