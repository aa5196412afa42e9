// Nearest projection through the Mapping interface: seed eq. 2-3 values on single faces, the
// fall-backs, a 3-d field, and the faces each constraint needs.
#include "common/Error.hpp"
#include "coupler/mapping/NearestProjectionMapping.hpp"

#include <catch2/catch.hpp>

using namespace systole;
using mapping::NearestProjectionMapping;

namespace {
mesh::Mesh points(const char* name, std::vector<double> coordinates) {
  mesh::Mesh m;
  m.name = name;
  m.owner = "Solid";
  m.coordinates = std::move(coordinates);
  return m;
}
} // namespace

TEST_CASE("NearestProjectionMapping: one triangle, inside and both fall-backs", "[mapping]") {
  mesh::Mesh face = points("Fluid-Wall", {0, 0, 0, 2, 0, 0, 0, 1, 0});
  face.owner = "Fluid";
  face.triangles = {0, 1, 2};
  // Inside (eq. 3: lambda 0.7, mu 0.2), beyond edge 1-2, beyond vertex 0.
  const mesh::Mesh target = points("Solid-Wall", {1.0, 0.2, 0.4, 1.5, 1.0, 0.3, -1, -0.5, 0.2});
  NearestProjectionMapping mapping;
  mapping.compute(face, target);
  std::vector<double> out(3);
  mapping.map(std::vector<double>{1, 3, -2}, out, 1);
  CHECK(out[0] == Approx(1.4));
  CHECK(out[1] == Approx(1.0));
  CHECK(out[2] == 1.0);
  CHECK(mapping.name() == "nearest-projection");
}

TEST_CASE("NearestProjectionMapping: one quad (eq. 2), 3-d data", "[mapping]") {
  mesh::Mesh face = points("Fluid-Wall", {0, 0, 0, 2, 0, 0, 1.5, 1.5, 0, 0, 1, 0});
  face.quads = {0, 1, 2, 3};
  const mesh::Mesh target = points("Solid-Wall", {0.51, 0.69, -0.25, 3, 2, 0});
  NearestProjectionMapping mapping;
  mapping.compute(face, target);
  // Components: phi, 10 phi, -phi with phi = (1, 3, -2, 5) at the corners.
  const std::vector<double> in = {1, 10, -1, 3, 30, -3, -2, -20, 2, 5, 50, -5};
  std::vector<double> out(6);
  mapping.map(in, out, 3);
  CHECK(out[0] == Approx(2.38));
  CHECK(out[1] == Approx(23.8));
  CHECK(out[2] == Approx(-2.38));
  // (3, 2, 0) is nearest to vertex 2 at (1.5, 1.5).
  CHECK(out[3] == -2.0);
  CHECK(out[4] == -20.0);
}

TEST_CASE("NearestProjectionMapping: needs faces where it projects", "[mapping]") {
  mesh::Mesh withFaces = points("Fluid-Wall", {0, 0, 0, 1, 0, 0, 0, 1, 0});
  withFaces.owner = "Fluid";
  withFaces.triangles = {0, 1, 2};
  const mesh::Mesh cloud = points("Solid-Nodes", {0.2, 0.2, 0, 0.5, 0.1, 0});
  NearestProjectionMapping consistent;
  CHECK_NOTHROW(consistent.compute(withFaces, cloud));
  CHECK_THROWS_AS(consistent.compute(cloud, withFaces), DataError);
  CHECK_THROWS_WITH(consistent.compute(cloud, withFaces),
                    Catch::Matchers::Contains("mesh Solid-Nodes of participant Solid has no faces") &&
                        Catch::Matchers::Contains("nearest-neighbor"));
  // Conservative projects the source vertices onto the target: faces on the target.
  NearestProjectionMapping conservative(config::MappingConstraint::Conservative);
  CHECK_NOTHROW(conservative.compute(cloud, withFaces));
  CHECK_THROWS_WITH(conservative.compute(withFaces, cloud),
                    Catch::Matchers::Contains("Solid-Nodes") &&
                        Catch::Matchers::Contains("target's faces (conservative)"));
}
