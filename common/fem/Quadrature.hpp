#pragma once
// Gauss quadrature on the reference cells of ReferenceElement (same coordinates). Lines,
// quadrilaterals and hexahedra use tensor Gauss–Legendre rules; triangles and tetrahedra use
// symmetric rules for degree ≤ 2 (triangles ≤ 4) and for degree 5 — what the Taylor–Hood kernel
// needs (P2 test × P2 velocity × P1 gradient in the convective term): 7 points on the triangle
// (Radon), 14 on the tetrahedron (Walkington), instead of the collapsed product's 16 and 125, as
// assembly cost is proportional to the points — and collapsed (Duffy) Gauss–Legendre products
// otherwise. Every rule is checked against the exact monomial integrals in
// tests/common/fem/QuadratureTest.cpp.
#include "common/fem/CellType.hpp"

#include <Eigen/Dense>

#include <vector>

namespace systole::fem {

struct QuadratureRule {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights; ///< sum = reference measure (2^d for cubes, 1/d! for simplices)
  int size() const { return static_cast<int>(weights.size()); }
};

/// A rule exact for polynomials of total degree ≤ `degree` (per direction for tensor shapes).
/// The reference stays valid for the whole process.
const QuadratureRule& quadratureRule(Shape shape, int degree);

/// The degree a mass or stiffness integrand needs on an undistorted cell of this type: 2 × the
/// shape-function degree (exact mass matrix on affine cells).
int defaultQuadratureDegree(CellType type);

} // namespace systole::fem
