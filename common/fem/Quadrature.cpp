#include "common/fem/Quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <utility>

namespace systole::fem {
namespace {

// Gauss–Legendre points and weights on [-1,1] by Newton iteration on P_n (exact to round-off).
void gaussLegendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.resize(n);
  w.resize(n);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1, p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1);
      const double step = p1 / dp;
      t -= step;
      if (std::abs(step) < 1e-15) break;
    }
    x[i] = t;
    w[i] = 2 / ((1 - t * t) * dp * dp);
  }
}

QuadratureRule tensorRule(int dim, int degree) {
  const int n = degree / 2 + 1;
  std::vector<double> x, w;
  gaussLegendre(n, x, w);
  QuadratureRule rule;
  const int count = dim == 0 ? 1 : (dim == 1 ? n : (dim == 2 ? n * n : n * n * n));
  for (int q = 0; q < count; ++q) {
    Eigen::Vector3d p(0, 0, 0);
    double weight = 1;
    int index = q;
    for (int k = 0; k < dim; ++k) {
      p[k] = x[index % n];
      weight *= w[index % n];
      index /= n;
    }
    rule.points.push_back(p);
    rule.weights.push_back(weight);
  }
  return rule;
}

// Collapsed product: the unit square/cube mapped onto the simplex; the Jacobian of the map adds
// (1-u) per collapsed direction, hence the extra points.
QuadratureRule duffyRule(int dim, int degree) {
  const int n = (degree + dim) / 2 + 1;
  std::vector<double> x, w;
  gaussLegendre(n, x, w);
  QuadratureRule rule;
  for (int i = 0; i < n; ++i) {
    const double u = 0.5 * (x[i] + 1);
    for (int j = 0; j < n; ++j) {
      const double v = 0.5 * (x[j] + 1);
      if (dim == 2) {
        rule.points.push_back({u, v * (1 - u), 0});
        rule.weights.push_back(0.25 * w[i] * w[j] * (1 - u));
        continue;
      }
      for (int k = 0; k < n; ++k) {
        const double s = 0.5 * (x[k] + 1);
        rule.points.push_back({u, v * (1 - u), s * (1 - u) * (1 - v)});
        rule.weights.push_back(0.125 * w[i] * w[j] * w[k] * (1 - u) * (1 - u) * (1 - v));
      }
    }
  }
  return rule;
}

// Appends every distinct permutation of the barycentric coordinates `lambda` (dim + 1 entries),
// as the point (λ1..λdim), with weight `weight` × the reference measure `measure`.
void addOrbit(QuadratureRule& rule, int dim, std::vector<double> lambda, double weight,
              double measure) {
  std::sort(lambda.begin(), lambda.end());
  do {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    for (int k = 0; k < dim; ++k) point[k] = lambda[k + 1];
    rule.points.push_back(point);
    rule.weights.push_back(weight * measure);
  } while (std::next_permutation(lambda.begin(), lambda.end()));
}

// Degree 5 on the triangle: Radon's 7 points (the centroid and two 3-point orbits).
QuadratureRule triangleDegree5() {
  QuadratureRule rule;
  const double r = std::sqrt(15.0);
  addOrbit(rule, 2, {1.0 / 3, 1.0 / 3, 1.0 / 3}, 9.0 / 40, 0.5);
  const double a1 = (6 - r) / 21, a2 = (6 + r) / 21;
  addOrbit(rule, 2, {a1, a1, 1 - 2 * a1}, (155 - r) / 1200, 0.5);
  addOrbit(rule, 2, {a2, a2, 1 - 2 * a2}, (155 + r) / 1200, 0.5);
  return rule;
}

// Degree 5 on the tetrahedron: Walkington's 14 points, two 4-point orbits (a, a, a, 1 − 3a) and
// one 6-point orbit (b, b, ½ − b, ½ − b), all weights positive.
QuadratureRule tetrahedronDegree5() {
  QuadratureRule rule;
  const double v = 1.0 / 6;
  const double a1 = 0.3108859192633006097973457337634578;
  const double a2 = 0.0927352503108912264023239137370306;
  const double b = 0.0455037041256496494918805262793394;
  addOrbit(rule, 3, {a1, a1, a1, 1 - 3 * a1}, 0.1126879257180158507991856523332863, v);
  addOrbit(rule, 3, {a2, a2, a2, 1 - 3 * a2}, 0.0734930431163619495437102054863275, v);
  addOrbit(rule, 3, {b, b, 0.5 - b, 0.5 - b}, 0.0425460207770814664380694281202574, v);
  return rule;
}

QuadratureRule simplexRule(int dim, int degree) {
  QuadratureRule rule;
  if (degree <= 1) {
    rule.points.push_back(dim == 2 ? Eigen::Vector3d(1.0 / 3, 1.0 / 3, 0)
                                   : Eigen::Vector3d(0.25, 0.25, 0.25));
    rule.weights.push_back(dim == 2 ? 0.5 : 1.0 / 6);
    return rule;
  }
  if (degree == 2 && dim == 2) {
    rule.points = {{1.0 / 6, 1.0 / 6, 0}, {2.0 / 3, 1.0 / 6, 0}, {1.0 / 6, 2.0 / 3, 0}};
    rule.weights = {1.0 / 6, 1.0 / 6, 1.0 / 6};
    return rule;
  }
  if (degree <= 4 && dim == 2) {
    // Strang & Fix / Dunavant (1985): 6 points, degree 4, positive weights (the collapsed
    // product needs 16 for degree 4). Barycentric (a, a, 1 - 2a) and its permutations.
    const double a[2] = {0.44594849091596488631832925388305, 0.091576213509770743459571463402202};
    const double w[2] = {0.22338158967801146569500700843312, 0.10995174365532186763832632490021};
    for (int k = 0; k < 2; ++k) {
      const double b = 1 - 2 * a[k];
      rule.points.insert(rule.points.end(), {{a[k], a[k], 0}, {b, a[k], 0}, {a[k], b, 0}});
      rule.weights.insert(rule.weights.end(), 3, 0.5 * w[k]);
    }
    return rule;
  }
  if (degree == 2 && dim == 3) {
    const double a = 0.5854101966249685, b = 0.1381966011250105;
    rule.points = {{b, b, b}, {a, b, b}, {b, a, b}, {b, b, a}};
    rule.weights = {1.0 / 24, 1.0 / 24, 1.0 / 24, 1.0 / 24};
    return rule;
  }
  if (degree == 5) return dim == 2 ? triangleDegree5() : tetrahedronDegree5();
  return duffyRule(dim, degree);
}

} // namespace

const QuadratureRule& quadratureRule(Shape shape, int degree) {
  static std::mutex mutex;
  static std::map<std::pair<Shape, int>, QuadratureRule> cache;
  const std::lock_guard lock(mutex);
  const auto key = std::make_pair(shape, degree);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  QuadratureRule rule;
  switch (shape) {
  case Shape::Point: rule = tensorRule(0, degree); break;
  case Shape::Line: rule = tensorRule(1, degree); break;
  case Shape::Quadrilateral: rule = tensorRule(2, degree); break;
  case Shape::Hexahedron: rule = tensorRule(3, degree); break;
  case Shape::Triangle: rule = simplexRule(2, degree); break;
  case Shape::Tetrahedron: rule = simplexRule(3, degree); break;
  }
  return cache.emplace(key, std::move(rule)).first->second;
}

int defaultQuadratureDegree(CellType type) { return 2 * degreeOf(type); }

} // namespace systole::fem
