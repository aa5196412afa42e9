// What the fluid gives the coupler about its interface:
//  (a) Force (interface write: force): the nodal forces per interface vertex sum to
//      force({group}) to round-off, for Taylor–Hood (edge nodes split between their vertices)
//      and for P1–P1, on the Schäfer–Turek cylinder after a step of developed flow.
//  (b) interfaceFacets: every facet of the group once, as interface-vertex indices, with the
//      right-hand-rule normal pointing out of the fluid — checked against the centroid of the
//      fluid cell on the facet, computed here from the mesh alone — and the pieces covering the
//      group: summed lengths = the channel's length (2D), the cylinder's edges all facing its
//      centre, the pipe wall's triangles facing radially out with their areas summing to the
//      group's (3D); and the coupled loop registers exactly these triangles (3D), through the
//      coupling's vertex ids.
#include "tests/fluid-solver/ns/SceneSettings.hpp"
#include "tests/fluid-solver/ns/ScriptedCoupling.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "fluid-solver/ns/FluidRunLoops.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

using namespace systole::fluid::ns;

namespace {

const std::string kChannel = "  density: 1\n  viscosity: 1.0e-3\n  time-step: 0.5\n"
                             "  boundaries:\n"
                             "    inlet: {type: velocity-inlet, peak: 0.3}\n"
                             "    walls: {type: wall}\n    cylinder: {type: wall}\n"
                             "    outlet: {type: traction-free}\n"
                             "  interface: {group: cylinder, write: force}\n";

// Centroid of the cell that has `facet` (sorted vertex set) as a face.
std::map<std::vector<int>, Eigen::Vector3d> facetCellCentroids(const FluidMesh& mesh) {
  std::map<std::vector<int>, Eigen::Vector3d> result;
  for (const auto& cell : mesh.cells) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int k = 0; k <= mesh.dim; ++k) centroid += mesh.points.col(cell[k]) / (mesh.dim + 1);
    for (int skip = 0; skip <= mesh.dim; ++skip) {
      std::vector<int> face;
      for (int k = 0; k <= mesh.dim; ++k)
        if (k != skip) face.push_back(cell[k]);
      std::sort(face.begin(), face.end());
      result[face] = centroid;
    }
  }
  return result;
}

struct Piece {
  Eigen::Vector3d normal;   // right-hand rule, not normalised: |normal| = length, 2 × area
  Eigen::Vector3d midpoint;
  std::vector<int> vertices; // mesh vertex indices, sorted
};

// The runner's facets as geometry, checking each one faces away from its fluid cell.
std::vector<Piece> checkedPieces(const FluidRunner& runner) {
  const FluidMesh& mesh = runner.solver().mesh();
  const auto& ids = runner.interfaceVertices();
  const std::vector<int> facets = runner.interfaceFacets();
  const auto centroids = facetCellCentroids(mesh);
  REQUIRE(facets.size() % mesh.dim == 0);
  std::vector<Piece> pieces;
  for (std::size_t f = 0; f < facets.size(); f += mesh.dim) {
    Piece piece;
    std::vector<Eigen::Vector3d> x;
    for (int k = 0; k < mesh.dim; ++k) {
      REQUIRE(facets[f + k] >= 0);
      REQUIRE(facets[f + k] < static_cast<int>(ids.size()));
      piece.vertices.push_back(ids[facets[f + k]]);
      x.push_back(mesh.points.col(ids[facets[f + k]]));
    }
    piece.normal = mesh.dim == 2 ? Eigen::Vector3d(x[1].y() - x[0].y(), -(x[1].x() - x[0].x()), 0)
                                 : Eigen::Vector3d((x[1] - x[0]).cross(x[2] - x[0]));
    piece.midpoint = Eigen::Vector3d::Zero();
    for (const auto& p : x) piece.midpoint += p / mesh.dim;
    std::sort(piece.vertices.begin(), piece.vertices.end());
    const auto cell = centroids.find(piece.vertices);
    REQUIRE(cell != centroids.end());
    CHECK(piece.normal.dot(cell->second - piece.midpoint) < 0.0); // away from the fluid
    pieces.push_back(piece);
  }
  // Each facet of the group exactly once.
  std::set<std::vector<int>> seen, group;
  for (const auto& p : pieces) CHECK(seen.insert(p.vertices).second);
  for (const auto& facet : mesh.boundary(runner.settings().interfaceGroup)) {
    std::vector<int> v(facet.begin(), facet.begin() + mesh.dim);
    std::sort(v.begin(), v.end());
    group.insert(v);
  }
  CHECK(seen == group);
  return pieces;
}

} // namespace

TEST_CASE("Interface Force: the vertex forces sum to force() of the group, both elements") {
  const FluidMesh mesh = test::cylinderChannel(0.05, 0.01);
  for (const std::string element : {"taylor-hood", "p1p1"}) {
    FluidRunner runner(test::readSettings(kChannel + "  element: " + element + "\n"), mesh);
    runner.step(0.5);
    runner.step(0.5);
    const std::vector<double> force = runner.interfaceData();
    REQUIRE(force.size() == 3 * runner.interfaceVertices().size());
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < force.size() / 3; ++k)
      sum += Eigen::Vector3d(force[3 * k], force[3 * k + 1], force[3 * k + 2]);
    const Eigen::Vector3d total = runner.solver().force({"cylinder"});
    std::printf("%s: interface Force sum (%.15g, %.15g), force() (%.15g, %.15g)\n",
                element.c_str(), sum.x(), sum.y(), total.x(), total.y());
    CHECK(total.x() > 0.0); // drag downstream: the flow did develop
    CHECK((sum - total).norm() <= 1e-13 * total.norm());
    CHECK(sum.z() == 0.0);
  }
}

TEST_CASE("Interface facets: 2D edges face out of the fluid and cover the group") {
  for (const std::string group : {"top", "bottom", "inlet", "outlet"}) {
    INFO("group " << group);
    const FluidSceneSettings settings = test::readSettings(
        "  density: 1\n  viscosity: 0.01\n  boundaries:\n    inlet: {type: velocity-inlet, peak: 1}\n"
        "    top: {type: wall}\n    bottom: {type: wall}\n    outlet: {type: traction-free}\n"
        "  interface: {group: " + group + "}\n");
    FluidRunner runner(settings, test::channel2d(1.2, 0.4, 0.07));
    const auto pieces = checkedPieces(runner);
    double length = 0.0;
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
    for (const auto& p : pieces) {
      length += p.normal.norm();
      direction += p.normal;
    }
    const bool side = group == "top" || group == "bottom";
    CHECK(length == Approx(side ? 1.2 : 0.4).epsilon(1e-12));
    const Eigen::Vector3d outward = group == "top"      ? Eigen::Vector3d::UnitY()
                                    : group == "bottom" ? Eigen::Vector3d(-Eigen::Vector3d::UnitY())
                                    : group == "inlet"  ? Eigen::Vector3d(-Eigen::Vector3d::UnitX())
                                                        : Eigen::Vector3d::UnitX();
    CHECK((direction / length - outward).norm() <= 1e-12);
  }
  // Around an obstacle, out of the fluid is into the cylinder: every edge faces its centre.
  FluidRunner runner(test::readSettings(kChannel), test::cylinderChannel(0.05, 0.01));
  double length = 0.0;
  for (const auto& p : checkedPieces(runner)) {
    length += p.normal.norm();
    CHECK(p.normal.dot(Eigen::Vector3d(0.2, 0.2, 0) - p.midpoint) > 0.0);
  }
  CHECK(length == Approx(2 * M_PI * 0.05).epsilon(2e-3)); // inscribed polygon, edges ≤ 0.01
}

TEST_CASE("Interface facets: 3D triangles face out of the fluid and cover the group") {
  const FluidSceneSettings settings = test::readSettings(
      "  density: 1\n  viscosity: 0.01\n  boundaries:\n    inlet: {type: velocity-inlet, peak: 1}\n"
      "    wall: {type: wall}\n    outlet: {type: traction-free}\n  interface: {group: wall}\n");
  FluidRunner runner(settings, test::pipe3d(0.1, 0.4, 0.04));
  const FluidMesh& mesh = runner.solver().mesh();
  double area = 0.0, groupArea = 0.0;
  for (const auto& p : checkedPieces(runner)) {
    area += 0.5 * p.normal.norm();
    CHECK(p.normal.dot(Eigen::Vector3d(p.midpoint.x(), p.midpoint.y(), 0)) > 0.0); // radially out
  }
  for (const auto& f : mesh.boundary("wall"))
    groupArea += 0.5 * (mesh.points.col(f[1]) - mesh.points.col(f[0]))
                           .cross(mesh.points.col(f[2]) - mesh.points.col(f[0]))
                           .norm();
  CHECK(area == Approx(groupArea).epsilon(1e-12));
  CHECK(area == Approx(2 * M_PI * 0.1 * 0.4).epsilon(0.02)); // faceted cylinder
}

TEST_CASE("Interface facets: the coupled loop registers the 3D triangles by vertex id") {
  const FluidSceneSettings settings = test::readSettings(
      "  density: 1\n  viscosity: 0.01\n  time-step: 0.01\n"
      "  boundaries:\n    inlet: {type: velocity-inlet, peak: 0.1}\n"
      "    wall: {type: wall}\n    outlet: {type: traction-free}\n  interface: {group: wall}\n");
  FluidRunner runner(settings, test::pipe3d(0.1, 0.3, 0.05));
  test::ScriptedCoupling coupling;
  coupling.window = coupling.end = 0.01;
  coupling.wallY = [](double) { return 0.0; };
  coupling.firstId = 100;
  runCoupled(coupling, runner, "Fluid-Wall");
  const std::vector<int> facets = runner.interfaceFacets();
  REQUIRE(coupling.triangleCalls == 1);
  REQUIRE(coupling.triangles.size() == facets.size());
  REQUIRE(facets.size() == 3 * runner.solver().mesh().boundary("wall").size());
  for (std::size_t k = 0; k < facets.size(); ++k) CHECK(coupling.triangles[k] == 100 + facets[k]);
  CHECK(coupling.writtenName == "Pressure");
  CHECK(coupling.windowData.size() == 1);
}
