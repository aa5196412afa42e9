#include "coupler/mesh/VertexAreas.hpp"

#include <catch2/catch.hpp>

using namespace systole::mesh;

TEST_CASE("vertex areas: equal corner shares of each face, oriented area vectors", "[mesh]") {
  // A 2 x 1 rectangle in z = 0: a quad (0 1 4 3) and two triangles (1 2 5), (1 5 4), all
  // counter-clockwise seen from +z.
  Mesh m;
  m.name = "Plate";
  m.coordinates = {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0};
  m.quads = {0, 1, 4, 3};
  m.triangles = {1, 2, 5, 1, 5, 4};
  const std::vector<double> a = vertexAreas(m);
  const std::vector<double> expected = {0.25, 0.25 + 2.0 / 6, 1.0 / 6, 0.25, 0.25 + 1.0 / 6,
                                        2.0 / 6};
  REQUIRE(a.size() == 6);
  for (int i = 0; i < 6; ++i) CHECK(a[i] == Approx(expected[i]));
  const std::vector<double> n = vertexAreaVectors(m);
  for (int i = 0; i < 6; ++i) {
    CHECK(n[3 * i] == Approx(0).margin(1e-15));
    CHECK(n[3 * i + 1] == Approx(0).margin(1e-15));
    CHECK(n[3 * i + 2] == Approx(expected[i]));
  }
}

TEST_CASE("vertex areas of edges: half the length to each end, (b - a) x e_z per unit depth",
          "[mesh]") {
  // An L: (0,0) -> (3,0) -> (3,4), then a detached edge leaving the plane, (5,0,0) -> (5,0,2).
  Mesh m;
  m.name = "Fluid-Flag";
  m.coordinates = {0, 0, 0, 3, 0, 0, 3, 4, 0, 5, 0, 0, 5, 0, 2};
  m.edges = {0, 1, 1, 2, 3, 4};
  const std::vector<double> a = vertexAreas(m);
  REQUIRE(a.size() == 5);
  CHECK(a[0] == Approx(1.5));
  CHECK(a[1] == Approx(1.5 + 2.0));
  CHECK(a[2] == Approx(2.0));
  CHECK(a[3] == Approx(1.0)); // the length counts, also off the plane
  CHECK(a[4] == Approx(1.0));
  const std::vector<double> n = vertexAreaVectors(m);
  // (3, 0) x e_z = (0, -3): the right of a -> b seen from +z; (0, 4) x e_z = (4, 0).
  const std::vector<double> expected = {0, -1.5, 0, 2, -1.5, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0};
  for (int i = 0; i < 15; ++i) CHECK(n[i] == Approx(expected[i]).margin(1e-15));
}
