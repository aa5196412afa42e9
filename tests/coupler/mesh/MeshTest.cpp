#include "common/Error.hpp"
#include "coupler/mesh/Mesh.hpp"

#include <catch2/catch.hpp>

#include <limits>
#include <string>

using Catch::Matchers::Contains;
using systole::DataError;
using systole::mesh::Mesh;

namespace {
// Unit square in the z = 0 plane as 4 vertices; faces added per test.
Mesh square() {
  Mesh mesh;
  mesh.name = "Solid-Nodes";
  mesh.owner = "Solid";
  mesh.coordinates = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  return mesh;
}

// The validation message of `mesh`, or "" if it is valid.
std::string problem(const Mesh& mesh) {
  try {
    mesh.validate();
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}
} // namespace

TEST_CASE("Mesh: accessors", "[mesh]") {
  const Mesh mesh = square();
  CHECK(mesh.vertexCount() == 4);
  CHECK(mesh.vertex(2)[0] == 1.0);
  CHECK(mesh.vertex(2)[1] == 1.0);
  CHECK(mesh.vertex(3)[1] == 1.0);
}

TEST_CASE("Mesh: valid meshes pass", "[mesh]") {
  Mesh points = square();
  CHECK_NOTHROW(points.validate());

  Mesh triangles = square();
  triangles.triangles = {0, 1, 2, 0, 2, 3};
  CHECK_NOTHROW(triangles.validate());

  Mesh quad = square();
  quad.quads = {0, 1, 2, 3};
  CHECK_NOTHROW(quad.validate());

  Mesh single;
  single.name = "Probe";
  single.coordinates = {1, 2, 3};
  CHECK_NOTHROW(single.validate());

  // Small faces far from the origin are still faces: the tolerance is relative to the mesh size.
  Mesh tiny = square();
  for (double& c : tiny.coordinates) c = 1e3 + 1e-6 * c;
  tiny.triangles = {0, 1, 2};
  CHECK_NOTHROW(tiny.validate());
}

TEST_CASE("Mesh: every message names the mesh and its owner", "[mesh]") {
  Mesh mesh = square();
  mesh.coordinates.clear();
  const std::string message = problem(mesh);
  CHECK_THAT(message, Contains("mesh Solid-Nodes of participant Solid"));
  CHECK_THAT(message, Contains("empty"));
  CHECK(message.find('\n') == std::string::npos);

  mesh.owner.clear(); // no owner known: no dangling "of participant"
  CHECK_THAT(problem(mesh), Contains("mesh Solid-Nodes: "));
}

TEST_CASE("Mesh: coordinate count not a multiple of 3", "[mesh]") {
  Mesh mesh = square();
  mesh.coordinates.push_back(5.0);
  CHECK_THAT(problem(mesh),
             Contains("Solid-Nodes") && Contains("13 coordinates") && Contains("multiple of 3"));
}

TEST_CASE("Mesh: non-finite coordinate names the vertex", "[mesh]") {
  Mesh mesh = square();
  mesh.coordinates[2 * 3 + 1] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(problem(mesh),
             Contains("Solid-Nodes") && Contains("vertex 2") && Contains("non-finite"));
  mesh = square();
  mesh.coordinates[3 * 3 + 2] = std::numeric_limits<double>::infinity();
  CHECK_THAT(problem(mesh), Contains("vertex 3") && Contains("inf"));
}

TEST_CASE("Mesh: face id out of range", "[mesh]") {
  Mesh mesh = square();
  mesh.triangles = {0, 1, 2, 0, 2, 4};
  CHECK_THAT(problem(mesh), Contains("Solid-Nodes") && Contains("triangle 1") &&
                                Contains("vertex 4") && Contains("ids 0..3"));
  mesh = square();
  mesh.quads = {0, 1, -1, 3};
  CHECK_THAT(problem(mesh), Contains("quad 0") && Contains("vertex -1"));
}

TEST_CASE("Mesh: face list length not a multiple of the corner count", "[mesh]") {
  Mesh mesh = square();
  mesh.triangles = {0, 1, 2, 3};
  CHECK_THAT(problem(mesh), Contains("Solid-Nodes") && Contains("triangle list has 4"));
  mesh = square();
  mesh.quads = {0, 1, 2};
  CHECK_THAT(problem(mesh), Contains("quad list has 3"));
}

TEST_CASE("Mesh: face with a repeated vertex id", "[mesh]") {
  Mesh mesh = square();
  mesh.triangles = {0, 1, 2, 3, 2, 3};
  CHECK_THAT(problem(mesh), Contains("Solid-Nodes") && Contains("triangle 1") &&
                                Contains("repeats vertex 3") && Contains("ids 3, 2, 3"));
  mesh = square();
  mesh.quads = {0, 1, 2, 0};
  CHECK_THAT(problem(mesh), Contains("quad 0") && Contains("repeats vertex 0"));
}

TEST_CASE("Mesh: zero-area faces", "[mesh]") {
  Mesh mesh = square();
  mesh.coordinates.insert(mesh.coordinates.end(), {0.5, 0, 0}); // vertex 4, on edge 0-1
  mesh.triangles = {0, 1, 2, 0, 4, 1};
  CHECK_THAT(problem(mesh), Contains("Solid-Nodes") && Contains("triangle 1") &&
                                Contains("zero area") && Contains("ids 0, 4, 1"));

  // Bow tie: the two halves cancel, so the quad has no vector area.
  mesh = square();
  mesh.quads = {0, 1, 3, 2};
  CHECK_THAT(problem(mesh), Contains("quad 0") && Contains("zero area"));

  // Collinear quad.
  mesh = square();
  mesh.coordinates.insert(mesh.coordinates.end(), {2, 0, 0, 3, 0, 0}); // vertices 4, 5
  mesh.quads = {0, 1, 2, 3, 0, 1, 4, 5};
  CHECK_THAT(problem(mesh), Contains("quad 1") && Contains("zero area"));
}

TEST_CASE("Mesh: duplicate vertices name both ids", "[mesh]") {
  Mesh mesh = square();
  mesh.coordinates.insert(mesh.coordinates.end(), {0.5, 0.5, 0, 1, 1, 0}); // 5 duplicates 2
  CHECK_THAT(problem(mesh),
             Contains("Solid-Nodes") && Contains("vertices 2 and 5") && Contains("coincide"));

  // Three coincident vertices: still found, whatever the index returns first.
  mesh = square();
  mesh.coordinates.insert(mesh.coordinates.end(), {0, 1, 0, 0, 1, 0}); // 4, 5 duplicate 3
  CHECK_THAT(problem(mesh), Contains("vertices 3 and"));

  // Near but not equal is allowed.
  mesh = square();
  mesh.coordinates.insert(mesh.coordinates.end(), {1, 1, 1e-12});
  CHECK(problem(mesh).empty());
}

TEST_CASE("Mesh: duplicate check scales to large meshes", "[mesh]") {
  Mesh mesh;
  mesh.name = "Grid";
  const int n = 200; // 40000 vertices: O(n^2) would take seconds
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      mesh.coordinates.insert(mesh.coordinates.end(), {1.0 * i, 1.0 * j, 0.0});
  CHECK_NOTHROW(mesh.validate());
  mesh.coordinates.insert(mesh.coordinates.end(), {17.0, 42.0, 0.0});
  CHECK_THAT(problem(mesh),
             Contains("vertices " + std::to_string(17 * n + 42) + " and " + std::to_string(n * n)));
}

TEST_CASE("Mesh: edges are checked like faces, with the exact message", "[mesh]") {
  Mesh mesh = square();
  mesh.edges = {0, 1, 1, 2, 2, 3, 3, 0};
  CHECK(mesh.hasFaces());
  CHECK_NOTHROW(mesh.validate());

  mesh.edges = {0, 1, 1};
  CHECK(problem(mesh) == "mesh Solid-Nodes of participant Solid: the edge list has 3 vertex ids, "
                         "not a multiple of 2 (2 ids per edge)");
  mesh.edges = {0, 1, 1, 4};
  CHECK(problem(mesh) == "mesh Solid-Nodes of participant Solid: edge 1 refers to vertex 4, but "
                         "the mesh has 4 vertices (ids 0..3)");
  mesh.edges = {0, 1, 2, 2};
  CHECK(problem(mesh) == "mesh Solid-Nodes of participant Solid: edge 1 repeats vertex 2 (ids 2, "
                         "2); an edge needs two distinct vertices");
  // Two vertices 1e-13 apart on a unit mesh: distinct, but no edge can join them.
  mesh = square();
  mesh.coordinates.insert(mesh.coordinates.end(), {1, 1e-13, 0}); // vertex 4, next to vertex 1
  mesh.edges = {0, 1, 1, 4};
  CHECK(problem(mesh) == "mesh Solid-Nodes of participant Solid: edge 1 has zero length (ids 1, "
                         "4); its vertices are collapsed");
  // Short edges of a fine polyline are real edges: 10^5 segments of a unit line.
  Mesh fine;
  fine.name = "Fluid-Wall";
  for (int i = 0; i <= 100000; ++i) fine.coordinates.insert(fine.coordinates.end(), {i * 1e-5, 0, 0});
  for (int i = 0; i < 100000; ++i) fine.edges.insert(fine.edges.end(), {i, i + 1});
  CHECK_NOTHROW(fine.validate());
  CHECK_FALSE(square().hasFaces());
}
