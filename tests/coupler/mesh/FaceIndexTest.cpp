// The face index finds the nearest face exactly: same answer as projecting onto every face.
#include "coupler/mesh/FaceIndex.hpp"
#include "coupler/mesh/Mesh.hpp"
#include "tests/coupler/support/GmshMeshes.hpp"
#include "tests/coupler/support/Polylines.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace systole;

namespace {
double bruteForce(const mesh::Mesh& m, const double* p) {
  double best = 1e300;
  for (std::size_t f = 0; f < m.triangles.size() / 3; ++f) {
    const std::int32_t* t = &m.triangles[3 * f];
    best = std::min(best, mesh::projectOntoTriangle(p, m.vertex(t[0]), m.vertex(t[1]),
                                                    m.vertex(t[2])).distance);
  }
  for (std::size_t f = 0; f < m.quads.size() / 4; ++f) {
    const std::int32_t* q = &m.quads[4 * f];
    best = std::min(best, mesh::projectOntoQuad(p, m.vertex(q[0]), m.vertex(q[1]), m.vertex(q[2]),
                                                m.vertex(q[3])).distance);
  }
  for (std::size_t e = 0; e < m.edges.size() / 2; ++e) {
    const std::int32_t* s = &m.edges[2 * e];
    best = std::min(best, mesh::projectOntoSegment(p, m.vertex(s[0]), m.vertex(s[1])).distance);
  }
  return best;
}
} // namespace

TEST_CASE("FaceIndex: nearest face equals brute force, with and without hints", "[mesh][index]") {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1.3, 1.3), z(-0.5, 2.5);
  for (const mesh::Mesh& m : {test::cylinderQuads("Q", 1.0, 2.0, 16, 6),
                              test::sphereTriangles("S", 1.0, 0.3)}) {
    const mesh::FaceIndex index(m);
    CHECK(index.faceCount() == m.triangles.size() / 3 + m.quads.size() / 4);
    std::size_t hint = mesh::FaceIndex::kNoHint;
    for (int k = 0; k < 300; ++k) {
      const double p[] = {u(random), u(random), z(random)};
      const mesh::FaceIndex::Closest c = index.closest(p);
      CHECK(c.distance == Approx(bruteForce(m, p)).margin(1e-13));
      // Any hint, near or far, gives the same face.
      const mesh::FaceIndex::Closest h = index.closest(p, hint);
      CHECK(h.face == c.face);
      CHECK(h.distance == c.distance);
      hint = (k % 3 == 0) ? static_cast<std::size_t>(k) % index.faceCount() : c.face;
      double sum = 0;
      for (int i = 0; i < c.count; ++i) sum += c.weights[i];
      CHECK(sum == Approx(1.0));
    }
  }
}

TEST_CASE("FaceIndex: a mesh without faces is refused", "[mesh][index]") {
  mesh::Mesh cloud;
  cloud.name = "Cloud";
  cloud.coordinates = {0, 0, 0, 1, 0, 0};
  CHECK_THROWS_WITH(mesh::FaceIndex(cloud),
                    "mesh Cloud: has no faces (edges, triangles or quads) to project onto");
}

TEST_CASE("FaceIndex: edges are faces, numbered after triangles and quads", "[mesh][index]") {
  // A mesh with only edges: a wavy closed polygon, queried in and around its plane.
  mesh::Mesh wavy = test::circleEdges("Fluid-Flag", 1.0, 57, 0.1);
  for (std::size_t i = 0; i < wavy.vertexCount(); ++i) {
    double* p = &wavy.coordinates[3 * i];
    const double r = 1 + 0.2 * std::sin(5 * std::atan2(p[1], p[0]));
    p[0] *= r;
    p[1] *= r;
  }
  wavy.validate();
  const mesh::FaceIndex index(wavy);
  CHECK(index.faceCount() == 57);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(-1.6, 1.6), z(-0.3, 0.3);
  std::size_t hint = mesh::FaceIndex::kNoHint;
  for (int k = 0; k < 400; ++k) {
    const double p[] = {u(random), u(random), k % 2 ? z(random) : 0.0};
    const mesh::FaceIndex::Closest c = index.closest(p);
    CHECK(c.distance == Approx(bruteForce(wavy, p)).margin(1e-13));
    const mesh::FaceIndex::Closest h = index.closest(p, hint);
    CHECK(h.distance == c.distance);
    CHECK(h.face == c.face);
    hint = c.face;
    CHECK(c.count <= 2);
    CHECK(c.weights[0] + (c.count == 2 ? c.weights[1] : 0.0) == Approx(1.0));
  }

  // Mixed: triangle 0, quad 1, edges 2 and 3 (a tail along the x axis beyond the quad).
  mesh::Mesh mixed;
  mixed.name = "Mixed";
  mixed.coordinates = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0, 3, 0, 0, 4, 0, 0};
  mixed.triangles = {0, 1, 2};
  mixed.quads = {1, 3, 4, 5};
  mixed.edges = {3, 6, 6, 7};
  mixed.validate();
  const mesh::FaceIndex m(mixed);
  REQUIRE(m.faceCount() == 4);
  CHECK(std::vector<std::int32_t>(m.corners(0).begin(), m.corners(0).end()) == std::vector<std::int32_t>{0, 1, 2});
  CHECK(m.corners(1).size() == 4);
  CHECK(std::vector<std::int32_t>(m.corners(3).begin(), m.corners(3).end()) == std::vector<std::int32_t>{6, 7});
  const double nearEdge[] = {3.5, 0.25, 0};
  const mesh::FaceIndex::Closest e = m.closest(nearEdge);
  CHECK(e.face == 3);
  CHECK(e.kind == mesh::ProjectionKind::Face);
  CHECK(e.vertices[0] == 6);
  CHECK(e.vertices[1] == 7);
  CHECK(e.weights[1] == Approx(0.5));
  CHECK(e.distance == Approx(0.25));
  const double nearQuad[] = {1.5, 0.5, 0.1};
  CHECK(m.closest(nearQuad).face == 1);
}
