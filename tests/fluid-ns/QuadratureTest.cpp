// The simplex quadrature rules: every monomial x^i y^j z^k up to the rule's degree integrates
// exactly over the reference simplex (∫ = i! j! k! / (i + j + k + d)!), for the tabulated
// degree-5 rules (7 points on the triangle, 14 on the tetrahedron) and the collapsed Gauss
// products; and one degree higher the tabulated rules are NOT exact (so the check can fail).
#include "fluid-solver/ns/SimplexQuadrature.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace systole::fluid::ns;

namespace {

double factorial(int n) { return std::tgamma(n + 1.0); }

// Largest |quadrature − exact| over the monomials of total degree exactly `degree`.
double worstError(const std::vector<QuadraturePoint>& rule, int dim, int degree) {
  double worst = 0.0;
  for (int i = 0; i <= degree; ++i)
    for (int j = 0; j <= (dim > 1 ? degree - i : 0); ++j)
      for (int k = 0; k <= (dim > 2 ? degree - i - j : 0); ++k) {
        if (i + j + k != degree) continue;
        double sum = 0.0;
        for (const auto& q : rule)
          sum += q.weight * std::pow(q.barycentric[0], i) * std::pow(q.barycentric[1], j) *
                 std::pow(q.barycentric[2], k);
        const double exact = factorial(i) * factorial(j) * factorial(k) / factorial(i + j + k + dim);
        worst = std::max(worst, std::abs(sum - exact) / exact);
      }
  return worst;
}

} // namespace

TEST_CASE("Symmetric degree-5 simplex rules: 7 and 14 points, exact to degree 5") {
  const auto triangle = simplexQuadrature(2, 5);
  const auto tetrahedron = simplexQuadrature(3, 5);
  CHECK(triangle.size() == 7);
  CHECK(tetrahedron.size() == 14);
  for (int degree = 0; degree <= 5; ++degree) {
    CHECK(worstError(triangle, 2, degree) < 1e-13);
    CHECK(worstError(tetrahedron, 3, degree) < 1e-13);
  }
  CHECK(worstError(triangle, 2, 6) > 1e-6);
  CHECK(worstError(tetrahedron, 3, 6) > 1e-6);
  for (const auto& q : tetrahedron) {
    CHECK(q.weight > 0);
    CHECK(q.barycentric.minCoeff() > 0);
    CHECK(q.barycentric.sum() < 1);
  }
}

TEST_CASE("Collapsed Gauss simplex rules are exact to their degree") {
  for (int dim = 1; dim <= 3; ++dim)
    for (int degree = 1; degree <= 8; ++degree) {
      const auto rule = simplexQuadrature(dim, degree, true);
      for (int d = 0; d <= degree; ++d) CHECK(worstError(rule, dim, d) < 1e-12);
    }
}
