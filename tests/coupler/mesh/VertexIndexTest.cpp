#include "common/Error.hpp"
#include "coupler/mesh/Mesh.hpp"
#include "coupler/mesh/VertexIndex.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

using systole::mesh::Mesh;
using systole::mesh::VertexIndex;

namespace {
double squaredDistance(const double* a, const double* b) {
  double s = 0;
  for (int d = 0; d < 3; ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
  return s;
}

// All vertex ids ordered by distance to p, then id: the reference for the index.
std::vector<std::size_t> bruteForce(const Mesh& mesh, const double* p) {
  std::vector<std::size_t> ids(mesh.vertexCount());
  std::iota(ids.begin(), ids.end(), 0);
  std::sort(ids.begin(), ids.end(), [&](std::size_t a, std::size_t b) {
    return std::pair(squaredDistance(mesh.vertex(a), p), a) <
           std::pair(squaredDistance(mesh.vertex(b), p), b);
  });
  return ids;
}

Mesh randomMesh(std::size_t n, std::mt19937& random) {
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  Mesh mesh;
  mesh.name = "Random";
  for (std::size_t i = 0; i < 3 * n; ++i) mesh.coordinates.push_back(coordinate(random));
  return mesh;
}
} // namespace

TEST_CASE("VertexIndex: nearest on a hand-made set", "[mesh][index]") {
  Mesh mesh;
  mesh.coordinates = {0, 0, 0, 10, 0, 0, 0, 10, 0, 0, 0, 10};
  const VertexIndex index(mesh);
  CHECK(index.size() == 4);
  const double nearOrigin[] = {1, 1, 1}, nearY[] = {0, 7, 1}, exact[] = {0, 0, 10};
  CHECK(index.nearest(nearOrigin) == 0);
  CHECK(index.nearest(nearY) == 2);
  CHECK(index.nearest(exact) == 3);
  CHECK(index.nearest(nearY, 2) == std::vector<std::size_t>{2, 0});
  CHECK(index.nearest(nearY, 0).empty());
  CHECK(index.nearest(nearY, 10).size() == 4); // k > size: all vertices
}

TEST_CASE("VertexIndex: nearest and k-nearest match brute force on 1000 random points",
          "[mesh][index]") {
  std::mt19937 random(20240501);
  const Mesh mesh = randomMesh(1000, random);
  const VertexIndex index(mesh);
  REQUIRE(index.size() == 1000);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5); // also queries outside the cloud
  for (int q = 0; q < 200; ++q) {
    const double p[] = {coordinate(random), coordinate(random), coordinate(random)};
    const std::vector<std::size_t> expected = bruteForce(mesh, p);
    CHECK(index.nearest(p) == expected[0]);
    for (std::size_t k : {1u, 2u, 7u, 32u}) {
      const std::vector<std::size_t> got = index.nearest(p, k);
      CHECK(got == std::vector<std::size_t>(expected.begin(), expected.begin() + k));
    }
  }
  // Query at a vertex: the vertex itself.
  for (std::size_t i = 0; i < mesh.vertexCount(); i += 97)
    CHECK(index.nearest(mesh.vertex(i)) == i);
}

TEST_CASE("VertexIndex: outlives its mesh and moves", "[mesh][index]") {
  auto mesh = std::make_unique<Mesh>();
  mesh->coordinates = {0, 0, 0, 1, 0, 0};
  VertexIndex index(*mesh);
  mesh.reset(); // the index copied the positions
  VertexIndex moved = std::move(index);
  const double p[] = {0.9, 0, 0};
  CHECK(moved.nearest(p) == 1);
}

TEST_CASE("VertexIndex: empty mesh is rejected", "[mesh][index]") {
  Mesh mesh;
  mesh.name = "Nothing";
  CHECK_THROWS_MATCHES(VertexIndex(mesh), systole::DataError,
                       Catch::Matchers::Message(
                           "mesh Nothing: cannot search an empty mesh; send at least one vertex"));
}

TEST_CASE("VertexIndex: within a radius matches brute force, ids ascending", "[mesh]") {
  std::mt19937 random(11);
  const Mesh mesh = randomMesh(2000, random);
  const VertexIndex index(mesh);
  std::uniform_real_distribution<double> coordinate(-1.2, 1.2), radius(0.0, 0.4);
  std::vector<std::size_t> found;
  for (int k = 0; k < 100; ++k) {
    const double p[] = {coordinate(random), coordinate(random), coordinate(random)};
    const double r = radius(random);
    index.within(p, r, found);
    std::vector<std::size_t> expected;
    for (std::size_t i = 0; i < mesh.vertexCount(); ++i)
      if (squaredDistance(mesh.vertex(i), p) <= r * r) expected.push_back(i);
    CHECK(found == expected);
  }
  // A vertex exactly on the sphere counts.
  index.within(mesh.vertex(5), 0.0, found);
  CHECK(found == std::vector<std::size_t>{5});
}
