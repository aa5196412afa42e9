#include "fluid-solver/ns/SimplexQuadrature.hpp"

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

} // namespace

std::vector<QuadraturePoint> simplexQuadrature(int dim, int degree) {
  assert(dim >= 1 && dim <= 3 && degree >= 0);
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
