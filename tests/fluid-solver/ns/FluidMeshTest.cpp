// The fluid's view of a fem::Mesh: the corner vertices of second-order cells, numbered as the
// cells first use them; back to a fem::Mesh of linear cells on the same vertices; and a clear
// error for cells the fluid has no element for.
#include "common/Error.hpp"
#include "common/fem/GmshSession.hpp"
#include "fluid-solver/ns/FluidMesh.hpp"

#include <catch2/catch.hpp>
#include <gmsh.h>

using namespace systole;
using namespace systole::fluid::ns;

namespace {

void requireSame(const FluidMesh& a, const FluidMesh& b) {
  CHECK(a.dim == b.dim);
  CHECK(a.points == b.points);
  CHECK(a.cells == b.cells);
}

} // namespace

TEST_CASE("FluidMesh: second-order cells give the same corner view as first-order ones") {
  fem::restartGmsh();
  gmsh::model::add("square");
  const int s = gmsh::model::occ::addRectangle(0, 0, 0, 1, 1);
  gmsh::model::occ::synchronize();
  gmsh::vectorpair boundary;
  gmsh::model::getBoundary({{2, s}}, boundary, false, false, false);
  std::vector<int> curves;
  for (const auto& [dim, tag] : boundary) curves.push_back(tag);
  gmsh::model::setPhysicalName(1, gmsh::model::addPhysicalGroup(1, curves), "wall");
  gmsh::option::setNumber("Mesh.MeshSizeMax", 0.3);
  gmsh::model::mesh::generate(2);
  const FluidMesh linear = fromGmshModel("square");
  gmsh::model::mesh::setOrder(2);
  const FluidMesh quadratic = fromGmshModel("square P2");
  requireSame(quadratic, linear);
  CHECK(quadratic.boundaries == linear.boundaries);
  CHECK(linear.boundary("wall").size() == linear.boundaryVertices("wall").size()); // a closed loop
}

TEST_CASE("FluidMesh: linearMesh is the same cells on the same vertices") {
  fem::restartGmsh();
  gmsh::model::add("box");
  gmsh::model::occ::addBox(0, 0, 0, 1, 1, 1);
  gmsh::model::occ::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMax", 0.5);
  gmsh::model::mesh::generate(3);
  const FluidMesh mesh = fromGmshModel("box");
  const fem::Mesh linear = mesh.linearMesh();
  REQUIRE(linear.cells.size() == 1);
  CHECK(linear.cells[0].type == fem::CellType::Tet4);
  CHECK(linear.nodeCount() == mesh.vertexCount());
  CHECK(linear.cellCount() == mesh.cellCount());
  requireSame(fluidMeshOf(linear), mesh);
}

TEST_CASE("FluidMesh: quadrilaterals are a configuration error naming the cell type") {
  fem::Mesh quads;
  quads.source = "quads.msh";
  quads.dimension = 2;
  quads.coordinates = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  quads.nodeTags = {1, 2, 3, 4};
  quads.cells.push_back(fem::CellBlock{fem::CellType::Quad4, {0, 1, 2, 3}, {1}});
  CHECK_THROWS_AS(fluidMeshOf(quads), ConfigError);
  CHECK_THROWS_WITH(fluidMeshOf(quads), Catch::Contains("quads.msh") && Catch::Contains("Quad4") &&
                                            Catch::Contains("triangles (2D) or tetrahedra (3D)"));
}
