// Interfaces that do not meet are refused with a line that names the likely cause; interfaces
// that do (non-matching meshes of one surface, the 1D tube's point clouds) pass.
#include "common/Error.hpp"
#include "coupler/config/Scene.hpp"
#include "coupler/mapping/InterfaceOverlap.hpp"
#include "tests/coupler/support/GmshMeshes.hpp"
#include "tests/coupler/support/Polylines.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

using namespace systole;
using Catch::Matchers::Contains;

namespace {

const double kTolerance = config::ExchangeSettings{}.overlapTolerance; // the scene's default

mesh::Mesh owned(mesh::Mesh m, const std::string& name, const std::string& owner) {
  m.name = name;
  m.owner = owner;
  return m;
}

// The same mesh with every vertex moved by f(x, y, z) -> (x', y', z').
template <class F> mesh::Mesh moved(mesh::Mesh m, F f) {
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    double* p = &m.coordinates[3 * i];
    f(p[0], p[1], p[2]);
  }
  return m;
}

// The message checkOverlap() throws, "" if the meshes meet.
std::string refusal(const mesh::Mesh& source, const mesh::Mesh& target,
                    double tolerance = kTolerance) {
  try {
    mapping::checkOverlap(source, target, tolerance, "scene.yaml:14: exchange of Pressure");
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

// The 1D elastic tube as its solvers send it: fluid vertices on the axis, wall vertices at the
// undeformed radius, listed outlet first; no connectivity.
mesh::Mesh tubeFluid() {
  mesh::Mesh m;
  m.name = "Fluid-Nodes";
  m.owner = "Fluid";
  for (int i = 0; i <= 100; ++i) m.coordinates.insert(m.coordinates.end(), {0.1 * i, 0.0, 0.0});
  return m;
}
mesh::Mesh tubeWall(double radius = std::sqrt(1.0 / std::numbers::pi)) {
  mesh::Mesh m;
  m.name = "Solid-Nodes";
  m.owner = "Solid";
  for (int i = 100; i >= 0; --i) m.coordinates.insert(m.coordinates.end(), {0.1 * i, radius, 0.0});
  return m;
}

// An artery-sized arc (radius 5 mm), not symmetric about any coordinate plane.
mesh::Mesh arc(const std::string& name, const std::string& owner, int segments) {
  return owned(test::arcEdges(name, 0.005, 0.2, 2.6, segments), name, owner);
}

} // namespace

TEST_CASE("overlap: non-matching meshes of one surface pass, far below the tolerance",
          "[mesh][overlap]") {
  struct Case {
    const char* what;
    mesh::Mesh source, target;
  };
  const std::vector<Case> cases = {
      {"2D arc, 40 / 57 edges", arc("F", "Fluid", 40), arc("S", "Solid", 57)},
      {"2D arc, 57 / 40 edges", arc("F", "Fluid", 57), arc("S", "Solid", 40)},
      {"2D arc, 8 / 80 edges (coarse source)", arc("F", "Fluid", 8), arc("S", "Solid", 80)},
      {"2D circle, 8 / 11 edges", test::circleEdges("F", 1.0, 8), test::circleEdges("S", 1.0, 11, 0.3)},
      {"2D circle, 80 / 113 edges", test::circleEdges("F", 1.0, 80), test::circleEdges("S", 1.0, 113, 0.3)},
      {"3D cylinder, quads / triangles", test::cylinderQuads("F", 1.0, 2.0, 24, 8),
       test::cylinderTriangles("S", 1.0, 2.0, 0.15)},
      {"3D cylinder, triangles / quads", test::cylinderTriangles("F", 1.0, 2.0, 0.15),
       test::cylinderQuads("S", 1.0, 2.0, 24, 8)},
      {"3D sphere, two triangulations", test::sphereTriangles("F", 1.0, 0.2),
       test::sphereTriangles("S", 1.0, 0.17)},
  };
  for (const Case& c : cases) {
    const mapping::Overlap o = mapping::measureOverlap(c.source, c.target);
    INFO(c.what << ": worst ratio " << o.ratio << " (distance " << o.distance << ", size " << o.size
                << ")");
    CHECK(o.byFaces);
    CHECK(o.ratio < kTolerance / 4);
    CHECK(refusal(c.source, c.target).empty());
  }
  // The analytic bound for inscribed polygons, tan(theta / 4) / 2 per chord of angle theta: a
  // target vertex at a chord's middle angle is at the sagitta, the chord is the face size.
  const mesh::Mesh octagon = test::circleEdges("F", 1.0, 8);
  const mesh::Mesh rotated = test::circleEdges("S", 1.0, 8, std::numbers::pi / 8);
  CHECK(mapping::measureOverlap(octagon, rotated).ratio ==
        Approx(std::tan(std::numbers::pi / 16) / 2).epsilon(1e-12));
}

TEST_CASE("overlap: point clouds compare bounding boxes; the 1D tube passes", "[mesh][overlap]") {
  const mesh::Mesh fluid = tubeFluid(), wall = tubeWall();
  for (const auto& [source, target] : {std::pair{&fluid, &wall}, std::pair{&wall, &fluid}}) {
    const mapping::Overlap o = mapping::measureOverlap(*source, *target);
    CHECK_FALSE(o.byFaces);
    CHECK(o.distance == Approx(std::sqrt(1.0 / std::numbers::pi)));
    CHECK(o.ratio == Approx(o.distance / 10)); // both boxes are lines of length 10
    CHECK(refusal(*source, *target).empty());
  }
  // The tube's wall given in millimetres.
  const mesh::Mesh millimetres = moved(wall, [](double& x, double& y, double& z) {
    x *= 1000;
    y *= 1000;
    z *= 1000;
  });
  const std::string message = refusal(fluid, millimetres);
  CHECK_THAT(message, Contains("scene.yaml:14: exchange of Pressure: meshes Fluid-Nodes "
                               "(participant Fluid) and Solid-Nodes (participant Solid) do not "
                               "meet: their bounding boxes (0, 0, 0)..(10, 0, 0) and (0, 564, "
                               "0)..(1e+04, 564, 0) lie up to 1e+04 m apart, 1 times the larger "
                               "diagonal 1e+04 m (allowed: 0.5)"));
  CHECK_THAT(message, Contains("likely cause: mesh Solid-Nodes (participant Solid) seems to be in "
                               "millimetres while Fluid-Nodes (participant Fluid) is in metres"));
  CHECK(message.find('\n') == std::string::npos);
}

TEST_CASE("overlap: units are recognised both ways, millimetres and centimetres", "[mesh][overlap]") {
  const mesh::Mesh fluid = arc("Fluid-Flag", "Fluid", 40);
  const auto scaled = [](const mesh::Mesh& m, double s, const char* name, const char* owner) {
    return owned(moved(m, [s](double& x, double& y, double& z) {
                   x *= s;
                   y *= s;
                   z *= s;
                 }),
                 name, owner);
  };
  const mesh::Mesh solid = arc("Solid-Flag", "Solid", 57);
  const std::string mm = refusal(fluid, scaled(solid, 1000, "Solid-Flag", "Solid"));
  CHECK_THAT(mm, Contains("meshes Fluid-Flag (participant Fluid) and Solid-Flag (participant "
                          "Solid) do not meet: vertex ("));
  CHECK_THAT(mm, Contains(") of Solid-Flag is ") && Contains(" m from the faces of Fluid-Flag, ") &&
                     Contains(" times the local mesh size ") && Contains("(allowed: 0.5)"));
  CHECK_THAT(mm, Contains("likely cause: mesh Solid-Flag (participant Solid) seems to be in "
                          "millimetres while Fluid-Flag (participant Fluid) is in metres; give "
                          "both in metres"));
  CHECK_THAT(refusal(scaled(fluid, 1000, "Fluid-Flag", "Fluid"), solid),
             Contains("likely cause: mesh Fluid-Flag (participant Fluid) seems to be in "
                      "millimetres while Solid-Flag (participant Solid) is in metres"));
  CHECK_THAT(refusal(fluid, scaled(solid, 100, "Solid-Flag", "Solid")),
             Contains("mesh Solid-Flag (participant Solid) seems to be in centimetres while "
                      "Fluid-Flag (participant Fluid) is in metres"));
  CHECK_THAT(refusal(scaled(fluid, 100, "Fluid-Flag", "Fluid"), solid),
             Contains("mesh Fluid-Flag (participant Fluid) seems to be in centimetres"));
  // The reported vertex is the worst one: 1000 times its position, far off the arc.
  const mapping::Overlap o = mapping::measureOverlap(fluid, scaled(solid, 1000, "S", "Solid"));
  CHECK(o.ratio > 10); // the size there is the target's spacing, also 1000 times too large
  CHECK(std::hypot(o.where[0], o.where[1]) == Approx(5.0));
}

TEST_CASE("overlap: a shifted interface is named with the shift", "[mesh][overlap]") {
  const mesh::Mesh fluid = owned(test::cylinderQuads("", 1.0, 2.0, 24, 8), "Fluid-Wall", "Fluid");
  const mesh::Mesh solid = owned(moved(test::cylinderTriangles("", 1.0, 2.0, 0.15),
                                       [](double&, double&, double& z) { z += 0.5; }),
                                 "Solid-Wall", "Solid");
  const std::string message = refusal(fluid, solid);
  CHECK_THAT(message, Contains("meshes Fluid-Wall (participant Fluid) and Solid-Wall (participant "
                               "Solid) do not meet: vertex (") &&
                          Contains(", 2.5) of Solid-Wall is 0.5 m from the faces of Fluid-Wall"));
  CHECK_THAT(message, Contains("likely cause: mesh Solid-Wall (participant Solid) seems shifted by "
                               "(0, 0, 0.5) from Fluid-Wall (participant Fluid); check the origin "
                               "of both meshes"));
  // A shift below half the local mesh size is within what two discretizations differ by.
  const mesh::Mesh nudged = moved(test::cylinderTriangles("Solid-Wall", 1.0, 2.0, 0.15),
                                  [](double& x, double&, double&) { x += 0.02; });
  CHECK(refusal(fluid, nudged).empty());
}

TEST_CASE("overlap: a mirrored interface is named with the axis", "[mesh][overlap]") {
  const mesh::Mesh fluid = arc("Fluid-Flag", "Fluid", 40);
  const mesh::Mesh solid = moved(arc("Solid-Flag", "Solid", 57),
                                 [](double&, double& y, double&) { y = -y; });
  CHECK_THAT(refusal(fluid, solid),
             Contains("do not meet") &&
                 Contains("likely cause: mesh Solid-Flag (participant Solid) seems mirrored in y "
                          "(y -> -y) relative to Fluid-Flag (participant Fluid)"));
  // Mirrored about another plane (x = 0.02): the box centres are put together first.
  const mesh::Mesh beside = moved(arc("Solid-Flag", "Solid", 57),
                                  [](double& x, double&, double&) { x = 0.04 - x; });
  CHECK_THAT(refusal(fluid, beside), Contains("seems mirrored in x (x -> -x)"));
}

TEST_CASE("overlap: the wrong boundary group describes a different surface", "[mesh][overlap]") {
  // A 2D channel of height 1 and length 10 with a stenosis (a bump of 0.3) in its bottom wall.
  // The fluid couples the bottom wall; the solid sent the top wall instead.
  mesh::Mesh bottom = test::lineEdges("Fluid-Wall", 0.0, 10.0, 0.0, 100);
  bottom.owner = "Fluid";
  for (std::size_t i = 0; i < bottom.vertexCount(); ++i) {
    const double x = bottom.coordinates[3 * i];
    if (std::abs(x - 5) < 2) bottom.coordinates[3 * i + 1] = 0.15 * (1 + std::cos(std::numbers::pi * (x - 5) / 2));
  }
  mesh::Mesh top = test::lineEdges("Solid-Wall", 10.0, 0.0, 1.0, 70);
  top.owner = "Solid";
  const std::string message = refusal(bottom, top);
  CHECK_THAT(message, Contains("meshes Fluid-Wall (participant Fluid) and Solid-Wall (participant "
                               "Solid) do not meet: vertex ("));
  CHECK_THAT(message, Contains("likely cause: they describe different surfaces: check the "
                               "boundary group each participant couples"));
  // The top wall of a straight channel is the bottom one shifted: said so, with the group hint.
  // The whole line, but for which of the equally far vertices is named.
  const mesh::Mesh straight = owned(test::lineEdges("", 0.0, 10.0, 0.0, 100), "Fluid-Wall", "Fluid");
  const std::string shifted = refusal(straight, top);
  CHECK_THAT(shifted, Catch::Matchers::StartsWith(
                          "scene.yaml:14: exchange of Pressure: meshes Fluid-Wall (participant "
                          "Fluid) and Solid-Wall (participant Solid) do not meet: vertex ("));
  CHECK_THAT(shifted, Catch::Matchers::EndsWith(
                          ", 1, 0) of Solid-Wall is 1 m from the faces of Fluid-Wall, 7 times the "
                          "local mesh size 0.143 m (allowed: 0.5); likely cause: mesh Solid-Wall "
                          "(participant Solid) seems shifted by (0, 1, 0) from Fluid-Wall "
                          "(participant Fluid); check the origin of both meshes (or whether each "
                          "participant couples the right boundary group); if the gap is by design, "
                          "set check-overlap: {tolerance: F} (or false) on this exchange"));
}

TEST_CASE("overlap: the tolerance loosens the check for a gap by design", "[mesh][overlap]") {
  // The solid's wall 0.5 mm outside the fluid's; the local size is the solid's spacing, 0.61 mm.
  const mesh::Mesh fluid = owned(test::circleEdges("", 0.005, 80), "Fluid-Wall", "Fluid");
  const mesh::Mesh solid = owned(test::circleEdges("", 0.0055, 57, 0.1), "Solid-Wall", "Solid");
  const mapping::Overlap o = mapping::measureOverlap(fluid, solid);
  CHECK(o.size == Approx(2 * 0.0055 * std::sin(std::numbers::pi / 57)));
  CHECK(o.ratio == Approx(0.0005 / o.size).epsilon(0.02));
  CHECK_THAT(refusal(fluid, solid), Contains("do not meet"));
  CHECK(refusal(fluid, solid, 1.0).empty());
}
