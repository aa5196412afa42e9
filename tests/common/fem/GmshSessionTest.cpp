// The process's one gmsh session: a failed gmsh call becomes a ConfigError naming the step and
// leaves gmsh usable; a restart puts every option back at its default.
#include "common/Error.hpp"
#include "common/fem/GmshMesh.hpp"

#include <catch2/catch.hpp>
#include <gmsh.h>

using namespace systole::fem;

TEST_CASE("a failed gmsh call is a ConfigError naming the step, and gmsh stays usable") {
  ensureGmsh();
  CHECK_THROWS_AS(runGmsh("meshing x", [] { throw std::string("broken"); }), systole::ConfigError);
  CHECK_THROWS_WITH(runGmsh("meshing x", [] { throw std::string("broken"); }), "meshing x: broken");
  gmsh::model::add("after");
  gmsh::model::occ::addRectangle(0, 0, 0, 1, 1);
  gmsh::model::occ::synchronize();
  gmsh::model::mesh::generate(2);
  CHECK(meshFromGmshModel("after").cellCount() > 0);
}

TEST_CASE("restartGmsh puts the options back at their defaults, the terminal quiet") {
  ensureGmsh();
  gmsh::option::setNumber("Mesh.MeshSizeMax", 0.125);
  restartGmsh();
  double sizeMax = 0, terminal = 1;
  gmsh::option::getNumber("Mesh.MeshSizeMax", sizeMax);
  gmsh::option::getNumber("General.Terminal", terminal);
  CHECK(sizeMax > 1e20); // gmsh's default: no limit
  CHECK(terminal == 0);
}
