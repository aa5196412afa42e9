// Every method refuses bad meshes with one clear line naming the mesh and the problem.
#include "common/Error.hpp"
#include "coupler/mapping/MappingFactory.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace systole;
using Catch::Matchers::Contains;
using config::MappingMethod;

namespace {
mesh::Mesh square(const char* name) {
  mesh::Mesh m;
  m.name = name;
  m.owner = "Solid";
  m.coordinates = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0.5, 0.1};
  m.triangles = {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
  return m;
}
} // namespace

TEST_CASE("bad meshes give a clear error for every method", "[mapping][errors]") {
  const mesh::Mesh good = square("Fluid-Wall");
  mesh::Mesh degenerate = square("Solid-Wall");
  degenerate.coordinates[3 * 4 + 0] = 0.5;
  degenerate.coordinates[3 * 4 + 1] = 0.0; // vertex 4 on edge 0-1: triangle 0 is flat
  degenerate.coordinates[3 * 4 + 2] = 0.0;
  mesh::Mesh notANumber = square("Solid-Wall");
  notANumber.coordinates[7] = std::numeric_limits<double>::quiet_NaN();
  mesh::Mesh empty;
  empty.name = "Solid-Wall";
  empty.owner = "Solid";
  mesh::Mesh duplicate = square("Solid-Wall");
  duplicate.coordinates.insert(duplicate.coordinates.end(), {1, 1, 0});
  const std::vector<std::pair<const mesh::Mesh*, std::string>> bad = {
      {&degenerate, "triangle 0 has zero area"},
      {&notANumber, "vertex 2 has a non-finite coordinate"},
      {&empty, "the mesh is empty"},
      {&duplicate, "vertices 2 and 5 coincide"},
  };
  for (auto method : {MappingMethod::NearestNeighbor, MappingMethod::NearestProjection,
                      MappingMethod::RbfGlobal, MappingMethod::RbfPum}) {
    for (const auto& [m, message] : bad) {
      auto mapping = mapping::makeMapping(method);
      INFO(mapping->name() << ": " << message);
      CHECK_THROWS_AS(mapping->compute(good, *m), DataError);
      CHECK_THROWS_WITH(mapping->compute(good, *m),
                        Contains("mesh Solid-Wall of participant Solid") && Contains(message));
      CHECK_THROWS_WITH(mapping->compute(*m, good), Contains(message));
    }
  }
}
