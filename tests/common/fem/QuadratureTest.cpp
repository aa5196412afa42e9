// The quadrature rules: every monomial x^i y^j z^k up to a rule's degree integrates exactly over
// the reference cell (on [-1,1]^d the product of 2/(p+1) for even p, 0 for odd; on the unit
// simplex i! j! k! / (i + j + k + d)!), for the tensor rules, the collapsed Gauss products and the
// tabulated symmetric rules; and one degree higher the degree-5 simplex rules (7 points on the
// triangle, 14 on the tetrahedron) are NOT exact (so the check can fail).
#include "common/fem/Quadrature.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace systole::fem;

namespace {

double factorial(int n) { return std::tgamma(n + 1.0); }

// Largest relative |quadrature − exact| over the monomials of total degree exactly `degree` on
// the reference simplex of dimension `dim`.
double worstSimplexError(const QuadratureRule& rule, int dim, int degree) {
  double worst = 0.0;
  for (int i = 0; i <= degree; ++i)
    for (int j = 0; j <= (dim > 1 ? degree - i : 0); ++j)
      for (int k = 0; k <= (dim > 2 ? degree - i - j : 0); ++k) {
        if (i + j + k != degree) continue;
        double sum = 0.0;
        for (int q = 0; q < rule.size(); ++q) {
          const auto& p = rule.points[q];
          sum += rule.weights[q] * std::pow(p[0], i) * std::pow(p[1], j) * std::pow(p[2], k);
        }
        const double exact = factorial(i) * factorial(j) * factorial(k) / factorial(i + j + k + dim);
        worst = std::max(worst, std::abs(sum - exact) / exact);
      }
  return worst;
}

} // namespace

TEST_CASE("quadrature integrates monomials up to its degree exactly") {
  // Exact integrals of x^i y^j z^k: on [-1,1]^d the product of 2/(p+1) for even p (0 for odd);
  // on the unit simplex i! j! k! / (i+j+k+d)!.
  for (Shape shape : {Shape::Line, Shape::Quadrilateral, Shape::Hexahedron, Shape::Triangle,
                      Shape::Tetrahedron}) {
    const int dim = shape == Shape::Line ? 1 : (shape == Shape::Quadrilateral || shape == Shape::Triangle ? 2 : 3);
    const bool simplex = shape == Shape::Triangle || shape == Shape::Tetrahedron;
    for (int degree = 1; degree <= 6; ++degree) {
      const auto& rule = quadratureRule(shape, degree);
      for (int i = 0; i <= degree; ++i)
        for (int j = 0; j <= (dim > 1 ? degree - i : 0); ++j)
          for (int k = 0; k <= (dim > 2 ? degree - i - j : 0); ++k) {
            double exact;
            if (simplex) {
              exact = factorial(i) * factorial(j) * factorial(k) / factorial(i + j + k + dim);
            } else {
              auto one = [](int p) { return p % 2 ? 0.0 : 2.0 / (p + 1); };
              exact = one(i) * (dim > 1 ? one(j) : 1.0) * (dim > 2 ? one(k) : 1.0);
            }
            double sum = 0;
            for (int q = 0; q < rule.size(); ++q) {
              const auto& p = rule.points[q];
              sum += rule.weights[q] * std::pow(p[0], i) * std::pow(p[1], j) * std::pow(p[2], k);
            }
            INFO("shape " << static_cast<int>(shape) << " degree " << degree << " monomial " << i
                          << j << k);
            CHECK(sum == Approx(exact).margin(1e-14));
          }
    }
  }
}

TEST_CASE("symmetric degree-5 simplex rules: 7 and 14 points, exact to degree 5") {
  const auto& triangle = quadratureRule(Shape::Triangle, 5);
  const auto& tetrahedron = quadratureRule(Shape::Tetrahedron, 5);
  CHECK(triangle.size() == 7);
  CHECK(tetrahedron.size() == 14);
  for (int degree = 0; degree <= 5; ++degree) {
    CHECK(worstSimplexError(triangle, 2, degree) < 1e-13);
    CHECK(worstSimplexError(tetrahedron, 3, degree) < 1e-13);
  }
  CHECK(worstSimplexError(triangle, 2, 6) > 1e-6);
  CHECK(worstSimplexError(tetrahedron, 3, 6) > 1e-6);
  for (int q = 0; q < tetrahedron.size(); ++q) {
    const auto& p = tetrahedron.points[q];
    CHECK(tetrahedron.weights[q] > 0);
    CHECK(p.minCoeff() > 0);
    CHECK(p.sum() < 1);
  }
}

TEST_CASE("simplex rules are exact to their degree, collapsed products up to degree 8") {
  for (Shape shape : {Shape::Triangle, Shape::Tetrahedron}) {
    const int dim = shape == Shape::Triangle ? 2 : 3;
    for (int degree = 1; degree <= 8; ++degree) {
      const auto& rule = quadratureRule(shape, degree);
      INFO("dimension " << dim << " degree " << degree);
      for (int d = 0; d <= degree; ++d) CHECK(worstSimplexError(rule, dim, d) < 1e-12);
    }
  }
}
