// Nearest points on single faces against hand-computed values of seed eq. 2 (quad) and eq. 3
// (triangle), and the fall-backs to the nearest edge and vertex.
#include "coupler/mesh/FaceProjection.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace systole::mesh;

namespace {
// Eq. 3 and eq. 2 as the seed writes them, for values phi at the corners.
double eq3(double l, double m, const double* phi) {
  return m * (phi[2] - phi[1]) + l * (phi[1] - phi[0]) + phi[0];
}
double eq2(double l, double m, const double* phi) {
  return m * l * (phi[0] - phi[1] + phi[2] - phi[3]) + m * (phi[3] - phi[0]) +
         l * (phi[1] - phi[0]) + phi[0];
}
double blend(const FaceProjection& f, const double* phi) {
  double v = 0;
  for (int k = 0; k < f.count; ++k) v += f.weights[k] * phi[f.corners[k]];
  return v;
}
} // namespace

TEST_CASE("triangle: inside, eq. 3", "[mesh][projection]") {
  const double a[] = {0, 0, 0}, b[] = {2, 0, 0}, c[] = {0, 1, 0};
  const double phi[] = {1, 3, -2};
  // x = a + 0.7 (b - a) + 0.2 (c - b) = (1, 0.2, 0), lifted 0.4 off the plane.
  const double p[] = {1.0, 0.2, 0.4};
  const FaceProjection f = projectOntoTriangle(p, a, b, c);
  CHECK(f.kind == ProjectionKind::Face);
  CHECK(f.lambda == Approx(0.7));
  CHECK(f.mu == Approx(0.2));
  CHECK(f.distance == Approx(0.4));
  // By hand: 0.2 (-2 - 3) + 0.7 (3 - 1) + 1 = 1.4.
  CHECK(eq3(0.7, 0.2, phi) == Approx(1.4));
  CHECK(blend(f, phi) == Approx(1.4));
  CHECK(f.weights[0] + f.weights[1] + f.weights[2] == Approx(1.0));
}

TEST_CASE("triangle: outside, the nearest edge, then the nearest vertex", "[mesh][projection]") {
  const double a[] = {0, 0, 0}, b[] = {2, 0, 0}, c[] = {0, 1, 0};
  const double phi[] = {1, 3, -2};
  // Beyond edge b-c (x + 2y = 2): nearest point b + 0.4 (c - b) = (1.2, 0.4, 0).
  const double beyondEdge[] = {1.5, 1.0, 0.3};
  const FaceProjection e = projectOntoTriangle(beyondEdge, a, b, c);
  CHECK(e.kind == ProjectionKind::Edge);
  CHECK(e.count == 2);
  CHECK(blend(e, phi) == Approx(0.6 * 3 + 0.4 * -2)); // 1.0
  CHECK(e.distance == Approx(std::sqrt(0.3 * 0.3 + 0.6 * 0.6 + 0.3 * 0.3)));
  // Beyond vertex a: a itself.
  const double beyondVertex[] = {-1, -0.5, 0.2};
  const FaceProjection v = projectOntoTriangle(beyondVertex, a, b, c);
  CHECK(v.kind == ProjectionKind::Vertex);
  CHECK(v.count == 1);
  CHECK(v.corners[0] == 0);
  CHECK(blend(v, phi) == 1.0);
  CHECK(v.distance == Approx(std::sqrt(1 + 0.25 + 0.04)));
  // Beyond vertex c, along the extension of edge a-c.
  const double beyondC[] = {0, 3, 0};
  CHECK(projectOntoTriangle(beyondC, a, b, c).corners[0] == 2);
}

TEST_CASE("quad: inside a planar trapezoid, eq. 2 by Newton", "[mesh][projection]") {
  const double a[] = {0, 0, 0}, b[] = {2, 0, 0}, c[] = {1.5, 1.5, 0}, d[] = {0, 1, 0};
  const double phi[] = {1, 3, -2, 5};
  // x(0.3, 0.6) = 0.12 b + 0.18 c + 0.42 d = (0.51, 0.69, 0); lifted 0.25 below.
  const double p[] = {0.51, 0.69, -0.25};
  const FaceProjection f = projectOntoQuad(p, a, b, c, d);
  CHECK(f.kind == ProjectionKind::Face);
  CHECK(f.lambda == Approx(0.3).margin(1e-12));
  CHECK(f.mu == Approx(0.6).margin(1e-12));
  CHECK(f.distance == Approx(0.25));
  // By hand: 0.18 (1 - 3 - 2 - 5) + 0.6 (5 - 1) + 0.3 (3 - 1) + 1 = 2.38.
  CHECK(eq2(0.3, 0.6, phi) == Approx(2.38));
  CHECK(blend(f, phi) == Approx(2.38));
}

TEST_CASE("quad: warped, the parametric position is recovered", "[mesh][projection]") {
  const double a[] = {0, 0, 0}, b[] = {1, 0, 0.1}, c[] = {1.1, 1, 0.4}, d[] = {0, 0.9, -0.2};
  const double l = 0.35, m = 0.8;
  double x[3], xl[3], xm[3];
  for (int k = 0; k < 3; ++k) {
    x[k] = (1 - l) * (1 - m) * a[k] + l * (1 - m) * b[k] + l * m * c[k] + (1 - l) * m * d[k];
    xl[k] = (1 - m) * (b[k] - a[k]) + m * (c[k] - d[k]);
    xm[k] = (1 - l) * (d[k] - a[k]) + l * (c[k] - b[k]);
  }
  // Step off the surface along its normal x_l x x_m: the nearest point stays x(l, m).
  const double n[] = {xl[1] * xm[2] - xl[2] * xm[1], xl[2] * xm[0] - xl[0] * xm[2],
                      xl[0] * xm[1] - xl[1] * xm[0]};
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  const double p[] = {x[0] + 0.05 * n[0] / length, x[1] + 0.05 * n[1] / length,
                      x[2] + 0.05 * n[2] / length};
  const FaceProjection f = projectOntoQuad(p, a, b, c, d);
  CHECK(f.kind == ProjectionKind::Face);
  CHECK(f.lambda == Approx(l).margin(1e-10));
  CHECK(f.mu == Approx(m).margin(1e-10));
  CHECK(f.distance == Approx(0.05));
  const double phi[] = {1, 3, -2, 5};
  CHECK(blend(f, phi) == Approx(eq2(l, m, phi)));
}

TEST_CASE("quad: outside, the nearest edge, then the nearest vertex", "[mesh][projection]") {
  const double a[] = {0, 0, 0}, b[] = {1, 0, 0}, c[] = {1, 1, 0}, d[] = {0, 1, 0};
  const double phi[] = {1, 3, -2, 5};
  const double beyondEdge[] = {1.5, 0.25, 0.1}; // nearest (1, 0.25, 0) on edge b-c
  const FaceProjection e = projectOntoQuad(beyondEdge, a, b, c, d);
  CHECK(e.kind == ProjectionKind::Edge);
  CHECK(blend(e, phi) == Approx(0.75 * 3 + 0.25 * -2));
  CHECK(e.distance == Approx(std::sqrt(0.25 + 0.01)));
  const double beyondCorner[] = {-0.5, 1.5, 0};
  const FaceProjection v = projectOntoQuad(beyondCorner, a, b, c, d);
  CHECK(v.kind == ProjectionKind::Vertex);
  CHECK(v.corners[0] == 3);
  CHECK(blend(v, phi) == 5.0);
  // On the outline itself: still the face (weights of an edge blend).
  const double onEdge[] = {0.5, 0, 0};
  const FaceProjection o = projectOntoQuad(onEdge, a, b, c, d);
  CHECK(o.kind == ProjectionKind::Face);
  CHECK(blend(o, phi) == Approx(2.0));
}

TEST_CASE("segment: inside, beyond each end, on it, degenerate", "[mesh][projection]") {
  const double a[] = {1, 1, 0}, b[] = {5, 4, 0}; // length 5, direction (0.8, 0.6, 0)
  const double phi[] = {2, -3};
  // a + 0.25 (b - a) = (2, 1.75, 0), stepped 0.5 along the normal (0.6, -0.8, 0) and 0.2 in z.
  const double p[] = {2 + 0.3, 1.75 - 0.4, 0.2};
  const FaceProjection f = projectOntoSegment(p, a, b);
  CHECK(f.kind == ProjectionKind::Face);
  CHECK(f.count == 2);
  CHECK(f.corners[0] == 0);
  CHECK(f.corners[1] == 1);
  CHECK(f.lambda == Approx(0.25));
  CHECK(f.weights[0] == Approx(0.75));
  CHECK(f.weights[1] == Approx(0.25));
  CHECK(f.distance == Approx(std::sqrt(0.25 + 0.04)));
  CHECK(blend(f, phi) == Approx(0.75 * 2 + 0.25 * -3));

  // Beyond a (t = -0.1 along the line, 1 off it): a itself, weight 1.
  const double beforeA[] = {1 - 0.4 + 0.6, 1 - 0.3 - 0.8, 0};
  const FaceProjection va = projectOntoSegment(beforeA, a, b);
  CHECK(va.kind == ProjectionKind::Vertex);
  CHECK(va.count == 1);
  CHECK(va.corners[0] == 0);
  CHECK(va.weights[0] == 1.0);
  CHECK(va.distance == Approx(std::sqrt(0.25 + 1.0)));
  // Beyond b, on the line's extension.
  const double afterB[] = {5 + 0.8 * 2, 4 + 0.6 * 2, 0};
  const FaceProjection vb = projectOntoSegment(afterB, a, b);
  CHECK(vb.kind == ProjectionKind::Vertex);
  CHECK(vb.corners[0] == 1);
  CHECK(vb.distance == Approx(2.0));
  CHECK(blend(vb, phi) == -3.0);
  // Exactly at an end: the vertex (the neighbouring edge may be as near).
  CHECK(projectOntoSegment(b, a, b).kind == ProjectionKind::Vertex);
  CHECK(projectOntoSegment(b, a, b).distance == 0.0);
  // On the segment: distance 0, weights of the position.
  const double mid[] = {3, 2.5, 0};
  const FaceProjection m = projectOntoSegment(mid, a, b);
  CHECK(m.kind == ProjectionKind::Face);
  CHECK(m.distance == Approx(0).margin(1e-15));
  CHECK(m.weights[0] == Approx(0.5));
  // Degenerate: a zero-length segment gives its first corner, never NaN weights.
  const FaceProjection z = projectOntoSegment(p, a, a);
  CHECK(z.kind == ProjectionKind::Vertex);
  CHECK(z.corners[0] == 0);
  CHECK(z.distance == Approx(std::sqrt(1.3 * 1.3 + 0.35 * 0.35 + 0.04)));
}
