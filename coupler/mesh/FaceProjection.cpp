#include "coupler/mesh/FaceProjection.hpp"

#include <algorithm>
#include <cmath>

namespace systole::mesh {
namespace {

struct V {
  double x, y, z;
};
V at(const double* p) { return {p[0], p[1], p[2]}; }
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V operator*(double s, V a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double length(V a) { return std::sqrt(dot(a, a)); }

FaceProjection vertex(int corner, V p, V at) {
  FaceProjection r;
  r.kind = ProjectionKind::Vertex;
  r.count = 1;
  r.corners[0] = corner;
  r.weights[0] = 1.0;
  r.distance = length(p - at);
  return r;
}

// Point of segment (a, b) nearest to p, as corners ia, ib of the face.
FaceProjection segment(V p, V a, V b, int ia, int ib) {
  const V ab = b - a;
  const double t = dot(p - a, ab) / dot(ab, ab);
  if (t <= 0) return vertex(ia, p, a);
  if (t >= 1) return vertex(ib, p, b);
  FaceProjection r;
  r.kind = ProjectionKind::Edge;
  r.count = 2;
  r.corners = {ia, ib, 0, 0};
  r.weights = {1 - t, t, 0, 0};
  r.distance = length(p - (a + t * ab));
  return r;
}

// Parametric tolerance for "inside" a quad: Newton's own rounding at the edges of the square.
constexpr double kInside = 1e-12;

} // namespace

FaceProjection projectOntoSegment(const double* pp, const double* pa, const double* pb) {
  const V p = at(pp), a = at(pa), b = at(pb), ab = b - a;
  const double squared = dot(ab, ab);
  if (!(squared > 0)) return vertex(0, p, a);
  FaceProjection r = segment(p, a, b, 0, 1);
  if (r.kind == ProjectionKind::Edge) { // the segment is the face itself
    r.kind = ProjectionKind::Face;
    r.lambda = r.weights[1];
  }
  return r;
}

// Region tests of the closest-point-on-triangle algorithm (Ericson, Real-Time Collision
// Detection, 5.1.5): vertex regions, then edge regions, then the face, from dot products only.
FaceProjection projectOntoTriangle(const double* pp, const double* pa, const double* pb,
                                   const double* pc) {
  const V p = at(pp), a = at(pa), b = at(pb), c = at(pc);
  const V ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return vertex(0, p, a);
  const V bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return vertex(1, p, b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return segment(p, a, b, 0, 1);
  const V cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return vertex(2, p, c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return segment(p, a, c, 0, 2);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return segment(p, b, c, 1, 2);
  const double v = vb / (va + vb + vc), w = vc / (va + vb + vc);
  FaceProjection r;
  r.kind = ProjectionKind::Face;
  r.count = 3;
  r.corners = {0, 1, 2, 0};
  r.weights = {1 - v - w, v, w, 0};
  // Eq. 3 weights are (1 - lambda, lambda - mu, mu).
  r.lambda = v + w;
  r.mu = w;
  r.distance = length(p - (a + v * ab + w * ac));
  return r;
}

FaceProjection projectOntoQuad(const double* pp, const double* pa, const double* pb,
                               const double* pc, const double* pd) {
  const V p = at(pp), a = at(pa), b = at(pb), c = at(pc), d = at(pd);
  const V e1 = b - a, e2 = d - a, e12 = (a - b) + (c - d); // x = a + l e1 + m e2 + l m e12
  // Newton's method on the gradient of |x(l, m) - p|^2 / 2. The full Hessian has the term
  // r . x_lm; where that makes it indefinite (far from a warped quad), Gauss-Newton instead.
  double l = 0.5, m = 0.5;
  bool converged = false;
  for (int iteration = 0; iteration < 30 && !converged; ++iteration) {
    const V r = (a + l * e1 + m * e2 + (l * m) * e12) - p;
    const V xl = e1 + m * e12, xm = e2 + l * e12;
    const double g1 = dot(xl, r), g2 = dot(xm, r);
    const double h11 = dot(xl, xl), h22 = dot(xm, xm);
    double h12 = dot(xl, xm) + dot(r, e12);
    double det = h11 * h22 - h12 * h12;
    if (!(det > 0)) {
      h12 = dot(xl, xm);
      det = h11 * h22 - h12 * h12;
    }
    if (!(det > 0)) break; // degenerate at this point: leave it to the edges
    const double dl = -(h22 * g1 - h12 * g2) / det, dm = -(h11 * g2 - h12 * g1) / det;
    l += dl;
    m += dm;
    converged = std::abs(dl) + std::abs(dm) < 1e-14;
    if (std::abs(l) > 1e3 || std::abs(m) > 1e3) break; // far outside: the edges decide
  }
  if (converged && l >= -kInside && l <= 1 + kInside && m >= -kInside && m <= 1 + kInside) {
    l = std::clamp(l, 0.0, 1.0);
    m = std::clamp(m, 0.0, 1.0);
    FaceProjection r;
    r.kind = ProjectionKind::Face;
    r.count = 4;
    r.corners = {0, 1, 2, 3};
    r.weights = {(1 - l) * (1 - m), l * (1 - m), l * m, (1 - l) * m};
    r.lambda = l;
    r.mu = m;
    r.distance = length((a + l * e1 + m * e2 + (l * m) * e12) - p);
    return r;
  }
  // Outside the face: the nearest point of the bilinear patch is on its outline.
  FaceProjection best = segment(p, a, b, 0, 1);
  for (const FaceProjection& s : {segment(p, b, c, 1, 2), segment(p, c, d, 2, 3),
                                  segment(p, d, a, 3, 0)})
    if (s.distance < best.distance) best = s;
  return best;
}

} // namespace systole::mesh
