// Reading gmsh meshes: groups, cell types, validation errors that name the problem.
#include "common/Error.hpp"
#include "common/fem/Geometry.hpp"
#include "common/fem/GmshMesh.hpp"
#include "common/fem/Quadrature.hpp"

#include <catch2/catch.hpp>
#include <gmsh.h>

#include <cmath>
#include <filesystem>

using namespace systole::fem;

namespace {

// The unit square meshed by gmsh, with physical groups "body" and "left".
void unitSquare(int order, bool quads) {
  ensureGmsh();
  gmsh::clear();
  gmsh::model::add("square");
  const int s = gmsh::model::occ::addRectangle(0, 0, 0, 1, 1);
  gmsh::model::occ::synchronize();
  gmsh::model::addPhysicalGroup(2, {s}, 1);
  gmsh::model::setPhysicalName(2, 1, "body");
  gmsh::vectorpair boundary;
  gmsh::model::getBoundary({{2, s}}, boundary, false, false, false);
  std::vector<int> left;
  for (auto [dim, tag] : boundary) {
    double x, y, z;
    gmsh::model::occ::getCenterOfMass(dim, tag, x, y, z);
    if (x < 1e-9) left.push_back(tag);
  }
  gmsh::model::addPhysicalGroup(1, left, 2);
  gmsh::model::setPhysicalName(1, 2, "left");
  gmsh::option::setNumber("Mesh.MeshSizeMax", 0.25);
  gmsh::option::setNumber("Mesh.RecombineAll", quads ? 1 : 0); // options outlive gmsh::clear()
  gmsh::model::mesh::generate(2);
  gmsh::model::mesh::setOrder(order);
}

} // namespace

TEST_CASE("a gmsh model becomes a Mesh with its groups; area is exact") {
  for (bool quads : {false, true}) {
    for (int order : {1, 2}) {
      unitSquare(order, quads);
      const Mesh mesh = meshFromGmshModel("square");
      gmsh::clear();
      REQUIRE(mesh.dimension == 2);
      REQUIRE_NOTHROW(mesh.validate());
      double area = 0;
      Eigen::MatrixXd X, G;
      Eigen::VectorXd N;
      for (const auto& block : mesh.cells) {
        const auto& ref = ReferenceElement::of(block.type);
        const auto& rule = quadratureRule(shapeOf(block.type), 2);
        for (int c = 0; c < block.size(); ++c) {
          cellCoordinates(mesh, block, c, X);
          for (int q = 0; q < rule.size(); ++q)
            area += rule.weights[q] * physicalGradients(ref, X, rule.points[q], N, G);
        }
      }
      CHECK(area == Approx(1.0).epsilon(1e-12));
      const auto& left = mesh.group("left", 1);
      CHECK(left.cellCount() >= 4);
      for (int n : left.nodes()) CHECK(mesh.point(n).x() == Approx(0.0).margin(1e-14));
      // The outward normal of the left side points to -x.
      const auto signs = outwardSigns(mesh, left.blocks[0]);
      Eigen::MatrixXd x;
      Eigen::VectorXd area2;
      const auto& facetRef = ReferenceElement::of(left.blocks[0].type);
      double length = 0;
      for (int f = 0; f < left.blocks[0].size(); ++f) {
        cellCoordinates(mesh, left.blocks[0], f, x);
        facetNormal(facetRef, x, Eigen::Vector3d::Zero(), N, area2);
        CHECK(signs[f] * area2[0] < 0);
        CHECK(std::abs(area2[1]) < 1e-12);
        length += 2 * area2.norm(); // reference line [-1,1], straight facet
      }
      CHECK(length == Approx(1.0).epsilon(1e-12));
    }
  }
}

TEST_CASE("a missing physical group names the groups that exist") {
  unitSquare(1, false);
  const Mesh mesh = meshFromGmshModel("square");
  gmsh::clear();
  try {
    (void)mesh.group("wall");
    FAIL("no error");
  } catch (const systole::ConfigError& e) {
    const std::string what = e.what();
    CHECK(what.find("'wall'") != std::string::npos);
    CHECK(what.find("'body'") != std::string::npos);
    CHECK(what.find("'left'") != std::string::npos);
  }
}

TEST_CASE("an inverted element is reported with its gmsh tag") {
  unitSquare(1, false);
  Mesh mesh = meshFromGmshModel("square");
  gmsh::clear();
  auto& block = mesh.cells[0];
  std::swap(block.nodes[1], block.nodes[2]); // reverse cell 0's orientation
  try {
    mesh.validate();
    FAIL("no error");
  } catch (const systole::DataError& e) {
    const std::string what = e.what();
    CHECK(what.find("element " + std::to_string(block.tags[0])) != std::string::npos);
    CHECK(what.find("inverted") != std::string::npos);
  }
}

TEST_CASE("a mesh file round-trips through .msh format 4; a missing file is a clear error") {
  unitSquare(2, false);
  const Mesh direct = meshFromGmshModel("square");
  const auto path = std::filesystem::temp_directory_path() / "systole-fem-square.msh";
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::write(path.string());
  gmsh::clear();
  const Mesh read = readGmshMesh(path.string());
  CHECK(read.nodeCount() == direct.nodeCount());
  CHECK(read.cellCount() == direct.cellCount());
  CHECK(read.cells[0].type == CellType::Tri6);
  // The file stores coordinates as decimal text (16 significant digits).
  REQUIRE(read.coordinates.size() == direct.coordinates.size());
  double worst = 0;
  for (std::size_t i = 0; i < read.coordinates.size(); ++i)
    worst = std::max(worst, std::abs(read.coordinates[i] - direct.coordinates[i]));
  CHECK(worst < 1e-14);
  std::filesystem::remove(path);
  CHECK_THROWS_WITH(readGmshMesh("/nonexistent/x.msh"), Catch::Contains("/nonexistent/x.msh"));
}
