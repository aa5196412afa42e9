#include "fluid-solver/ns/SimplexQuadrature.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace systole::fluid::ns {
namespace {

// Gauss–Legendre points and weights on [0,1], by Newton on the Legendre polynomial.
void gaussLegendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.resize(n);
  w.resize(n);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (t * p1 - p0) / (t * t - 1.0);
      const double step = p1 / derivative;
      t -= step;
      if (std::abs(step) < 1e-16) break;
    }
    x[i] = 0.5 * (1.0 - t);
    w[i] = 1.0 / ((1.0 - t * t) * derivative * derivative);
  }
}

// Points needed on [0,1] to integrate a polynomial of degree `d` exactly.
int pointsFor(int d) { return d / 2 + 1; }

// All distinct permutations of barycentric `lambda` (d+1 entries) with weight `w` (per unit
// reference volume), appended as points λ1..λd.
void addOrbit(std::vector<QuadraturePoint>& rule, int dim, std::vector<double> lambda, double w,
              double volume) {
  std::sort(lambda.begin(), lambda.end());
  do {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    for (int k = 0; k < dim; ++k) point[k] = lambda[k + 1];
    rule.push_back({point, w * volume});
  } while (std::next_permutation(lambda.begin(), lambda.end()));
}

// Degree 5 on the triangle: Radon's 7 points (centroid and two 3-point orbits).
std::vector<QuadraturePoint> triangleDegree5() {
  std::vector<QuadraturePoint> rule;
  const double r = std::sqrt(15.0);
  addOrbit(rule, 2, {1.0 / 3, 1.0 / 3, 1.0 / 3}, 9.0 / 40, 0.5);
  const double a1 = (6 - r) / 21, a2 = (6 + r) / 21;
  addOrbit(rule, 2, {a1, a1, 1 - 2 * a1}, (155 - r) / 1200, 0.5);
  addOrbit(rule, 2, {a2, a2, 1 - 2 * a2}, (155 + r) / 1200, 0.5);
  return rule;
}

// Degree 5 on the tetrahedron: 14 points, two 4-point orbits (a, a, a, 1 − 3a) and one 6-point
// orbit (b, b, ½ − b, ½ − b), all weights positive.
std::vector<QuadraturePoint> tetrahedronDegree5() {
  std::vector<QuadraturePoint> rule;
  const double v = 1.0 / 6;
  const double a1 = 0.3108859192633006097973457337634578;
  const double a2 = 0.0927352503108912264023239137370306;
  const double b = 0.0455037041256496494918805262793394;
  addOrbit(rule, 3, {a1, a1, a1, 1 - 3 * a1}, 0.1126879257180158507991856523332863, v);
  addOrbit(rule, 3, {a2, a2, a2, 1 - 3 * a2}, 0.0734930431163619495437102054863275, v);
  addOrbit(rule, 3, {b, b, 0.5 - b, 0.5 - b}, 0.0425460207770814664380694281202574, v);
  return rule;
}

} // namespace

std::vector<QuadraturePoint> simplexQuadrature(int dim, int degree, bool collapsed) {
  assert(dim >= 1 && dim <= 3 && degree >= 0);
  if (!collapsed && degree >= 3 && degree <= 5) {
    if (dim == 2) return triangleDegree5();
    if (dim == 3) return tetrahedronDegree5();
  }
  std::vector<QuadraturePoint> rule;
  std::vector<double> xa, wa, xb, wb, xc, wc;
  if (dim == 1) {
    gaussLegendre(pointsFor(degree), xa, wa);
    for (std::size_t i = 0; i < xa.size(); ++i) rule.push_back({{xa[i], 0, 0}, wa[i]});
    return rule;
  }
  if (dim == 2) {
    // x = a, y = b (1 − a), Jacobian (1 − a): degree + 1 in a, degree in b.
    gaussLegendre(pointsFor(degree + 1), xa, wa);
    gaussLegendre(pointsFor(degree), xb, wb);
    for (std::size_t i = 0; i < xa.size(); ++i)
      for (std::size_t j = 0; j < xb.size(); ++j)
        rule.push_back({{xa[i], xb[j] * (1 - xa[i]), 0}, wa[i] * wb[j] * (1 - xa[i])});
    return rule;
  }
  // x = a, y = b (1 − a), z = c (1 − a)(1 − b), Jacobian (1 − a)² (1 − b).
  gaussLegendre(pointsFor(degree + 2), xa, wa);
  gaussLegendre(pointsFor(degree + 1), xb, wb);
  gaussLegendre(pointsFor(degree), xc, wc);
  for (std::size_t i = 0; i < xa.size(); ++i)
    for (std::size_t j = 0; j < xb.size(); ++j)
      for (std::size_t k = 0; k < xc.size(); ++k) {
        const double a = xa[i], b = xb[j], c = xc[k];
        rule.push_back({{a, b * (1 - a), c * (1 - a) * (1 - b)},
                        wa[i] * wb[j] * wc[k] * (1 - a) * (1 - a) * (1 - b)});
      }
  return rule;
}

} // namespace systole::fluid::ns
