#pragma once
// Quadrature on the reference simplex (interval [0,1], triangle, tetrahedron with vertices at the
// origin and the unit points), built as a collapsed (Duffy) product of Gauss–Legendre rules. Why
// not a tabulated minimal rule: this one is exact to any requested degree by construction, with
// all weights positive, and needs no transcribed tables that could hide a typo.
#include <Eigen/Dense>

#include <vector>

namespace systole::fluid::ns {

struct QuadraturePoint {
  Eigen::Vector3d barycentric; ///< coordinates λ1..λd of the point (λ0 = 1 − Σ); unused entries 0
  double weight;               ///< sums to the reference volume (1, 1/2, 1/6)
};

/// A rule on the reference simplex of dimension `dim` (1, 2 or 3), exact for polynomials of total
/// degree ≤ `degree`.
std::vector<QuadraturePoint> simplexQuadrature(int dim, int degree);

} // namespace systole::fluid::ns
