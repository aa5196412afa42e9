// The generated test meshes are what they claim: valid, on the surface, of the right area.
#include "coupler/mesh/VertexAreas.hpp"
#include "tests/coupler/support/GmshMeshes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <numeric>

using namespace systole;

namespace {
double totalArea(const mesh::Mesh& m) {
  const std::vector<double> a = mesh::vertexAreas(m);
  return std::accumulate(a.begin(), a.end(), 0.0);
}
} // namespace

TEST_CASE("gmsh meshes: cylinder walls in quads and triangles, a sphere", "[mesh][gmsh]") {
  const double pi = std::numbers::pi;
  const mesh::Mesh quads = test::cylinderQuads("Q", 1.0, 2.0, 32, 8);
  CHECK_NOTHROW(quads.validate());
  CHECK(quads.vertexCount() == 32 * 9);
  CHECK(quads.quads.size() == 4 * 32 * 8);
  CHECK(quads.triangles.empty());
  for (std::size_t i = 0; i < quads.vertexCount(); ++i) {
    const double* p = quads.vertex(i);
    CHECK(std::hypot(p[0], p[1]) == Approx(1.0));
  }
  // Inscribed polygon: perimeter 32 x 2 sin(pi / 32), times the length 2.
  CHECK(totalArea(quads) == Approx(2.0 * 32 * 2 * std::sin(pi / 32)));

  const mesh::Mesh triangles = test::cylinderTriangles("T", 1.0, 2.0, 0.2);
  CHECK_NOTHROW(triangles.validate());
  CHECK(triangles.quads.empty());
  CHECK(triangles.triangles.size() > 3 * 200);
  CHECK(totalArea(triangles) == Approx(4 * pi).epsilon(0.01));

  const mesh::Mesh sphere = test::sphereTriangles("S", 0.5, 0.1);
  CHECK_NOTHROW(sphere.validate());
  for (std::size_t i = 0; i < sphere.vertexCount(); ++i) {
    const double* p = sphere.vertex(i);
    CHECK(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) == Approx(0.5));
  }
  CHECK(totalArea(sphere) == Approx(pi).epsilon(0.02));
}
