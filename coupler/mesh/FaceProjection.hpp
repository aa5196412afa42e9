#pragma once
// The point of one face (triangle, quad, or the segment that is a face of a 2D interface) nearest
// to a query point, with the weights that interpolate vertex values there: seed eq. 3 on a
// triangle, eq. 2 (bilinear) on a quad, linear on a segment. When the orthogonal projection falls
// outside the face, the nearest point lies on an edge (linear weights of its two vertices) or is a
// vertex (weight 1): the fall-backs of nearest projection.
//
// Corners are numbered in face order: a b (segment), a b c (triangle), a b c d (quad, a-b-c-d-a
// its outline). Seed notation: nodes 1, 2, 3 (, 4) are a, b, c (, d).
//   segment:           x = a + lambda (b - a),   0 < lambda < 1,
//                      phi = (1 - lambda) phi_a + lambda phi_b
//   triangle (eq. 3):  x = a + lambda (b - a) + mu (c - b),   0 <= mu <= lambda <= 1,
//                      phi = mu (phi_c - phi_b) + lambda (phi_b - phi_a) + phi_a
//   quad (eq. 2):      x = (1-lambda)(1-mu) a + lambda (1-mu) b + lambda mu c + (1-lambda) mu d,
//                      (lambda, mu) in [0, 1]^2 found by Newton's method, phi the same blend.
#include <array>

namespace systole::mesh {

enum class ProjectionKind {
  Face,  ///< the orthogonal projection lies on the face (its boundary included)
  Edge,  ///< outside: the nearest point is inside one edge
  Vertex ///< outside: the nearest point is a vertex
};

struct FaceProjection {
  ProjectionKind kind = ProjectionKind::Vertex;
  int count = 0;                   ///< corners used: 2, 3 or 4 (Face), 2 (Edge), 1 (Vertex)
  std::array<int, 4> corners{};    ///< local corner numbers (0-based, face order); first `count`
  std::array<double, 4> weights{}; ///< of those corners; they sum to 1 (to rounding)
  double lambda = 0, mu = 0;       ///< Face only: the seed's parametric position (see above)
  double distance = 0;             ///< |nearest point - query| [m]
};

/// The nearest point of segment a-b: Face (weights 1 - lambda, lambda) where the orthogonal
/// projection is strictly inside, else the nearer end (Vertex, corner 0 or 1); a segment has no
/// Edge kind. A zero-length segment (which Mesh::validate() rejects) gives its corner 0.
/// Precondition: the points are finite.
FaceProjection projectOntoSegment(const double* p, const double* a, const double* b);

/// Preconditions: the corners are finite and the triangle has non-zero area (Mesh::validate()).
FaceProjection projectOntoTriangle(const double* p, const double* a, const double* b,
                                   const double* c);

/// The same for a quad, planar or warped. Preconditions as above (non-zero vector area). For a
/// warped quad the bilinear surface is meant; Newton starts at the centre and converges to the
/// nearest point of the surface unless the query is far off a strongly warped quad.
FaceProjection projectOntoQuad(const double* p, const double* a, const double* b, const double* c,
                               const double* d);

} // namespace systole::mesh
