#pragma once
// Quadrature on the reference simplex (interval [0,1], triangle, tetrahedron with vertices at the
// origin and the unit points). Any degree by a collapsed (Duffy) product of Gauss–Legendre rules,
// exact by construction with positive weights; and, for degree 5 — what the Taylor–Hood kernel
// needs (P2 test × P2 velocity × P1 gradient in the convective term) — the symmetric rules with
// 7 points (triangle, Radon) and 14 points (tetrahedron, Walkington) instead of the Duffy 12 and
// 48: assembly cost is proportional to the points. The tables are checked against the exact
// monomial integrals in tests/fluid-ns/QuadratureTest.cpp.
#include <Eigen/Dense>

#include <vector>

namespace systole::fluid::ns {

struct QuadraturePoint {
  Eigen::Vector3d barycentric; ///< coordinates λ1..λd of the point (λ0 = 1 − Σ); unused entries 0
  double weight;               ///< sums to the reference volume (1, 1/2, 1/6)
};

/// A rule on the reference simplex of dimension `dim` (1, 2 or 3), exact for polynomials of total
/// degree ≤ `degree`.
/// `collapsed` forces the Duffy product rule (for comparisons); otherwise the symmetric rule is
/// used where there is one (dim 2 and 3, degree ≤ 5 → the degree-5 rule).
std::vector<QuadraturePoint> simplexQuadrature(int dim, int degree, bool collapsed = false);

} // namespace systole::fluid::ns
