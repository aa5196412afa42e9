#pragma once
// Lagrange shape functions N_a(ξ) and their gradients dN_a/dξ on the reference cell of each
// CellType, in gmsh's reference coordinates and node order: lines and quadrilaterals/hexahedra on
// [-1,1]^d, triangles/tetrahedra on the unit simplex with vertex 0 at the origin. Quad8 and Hex20
// are serendipity elements; the others are full Lagrange (tensor products or P1/P2 simplices).
#include "common/fem/CellType.hpp"

#include <Eigen/Dense>

#include <vector>

namespace systole::fem {

class ReferenceElement {
public:
  /// The one instance for `type` (built on first use, thread-safe, never destroyed early).
  static const ReferenceElement& of(CellType type);

  CellType type() const { return type_; }
  int dimension() const { return dim_; }
  int nodeCount() const { return static_cast<int>(nodes_.size()); }
  /// Reference coordinates of node a (unused components are 0).
  const Eigen::Vector3d& node(int a) const { return nodes_[a]; }

  /// Values N (size nodeCount) and gradients dN (nodeCount × dimension, row a = ∇_ξ N_a) at ξ.
  /// `xi` holds at least dimension() numbers.
  void evaluate(const double* xi, Eigen::VectorXd& N, Eigen::MatrixXd& dN) const;

private:
  explicit ReferenceElement(CellType type);
  CellType type_;
  int dim_;
  std::vector<Eigen::Vector3d> nodes_;
};

} // namespace systole::fem
