// Cantilever (L = 1 m, depth d = 0.1 m, plane strain with ν = 0 so it equals plane stress)
// clamped at x = 0, shear traction P/d on the free end. Timoshenko beam theory:
//   δ = P L³ / (3 E I) + P L / (κ G A),  I = d³/12, A = d, κ = 5/6, G = E/2.
// Asserted within 1 %: the beam theory's own error for L/d = 10 with a fully clamped end and a
// uniform (not parabolic) end traction is a few tenths of a percent (Saint-Venant end effects).
#include "common/fem/GmshMesh.hpp"
#include "common/fem/WatchPoints.hpp"
#include "solid-solver/fe/TimeIntegrator.hpp"

#include <catch2/catch.hpp>
#include <gmsh.h>

#include <cmath>
#include <iostream>

using namespace systole;
using namespace systole::solid;

namespace {

constexpr double L = 1.0, d = 0.1, E = 1e9, P = 1e3;

fem::Mesh beam(int order, bool quads) {
  fem::ensureGmsh();
  gmsh::clear();
  gmsh::model::add("beam");
  gmsh::model::occ::addPoint(L, d / 2, 0, 0, 10); // tip node at mid-depth
  const int s = gmsh::model::occ::addRectangle(0, 0, 0, L, d);
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;
  gmsh::model::occ::fragment({{2, s}}, {{0, 10}}, out, map);
  gmsh::model::occ::synchronize();
  gmsh::model::addPhysicalGroup(2, {out[0].second}, 1);
  gmsh::vectorpair boundary;
  gmsh::model::getBoundary({out[0]}, boundary, false, false, false);
  std::vector<int> left, right;
  for (auto [dim, tag] : boundary) {
    double x, y, z;
    gmsh::model::occ::getCenterOfMass(dim, tag, x, y, z);
    if (std::abs(x) < 1e-9) left.push_back(tag);
    if (std::abs(x - L) < 1e-9) right.push_back(tag);
  }
  gmsh::model::addPhysicalGroup(1, left, 2);
  gmsh::model::setPhysicalName(1, 2, "clamp");
  gmsh::model::addPhysicalGroup(1, right, 3);
  gmsh::model::setPhysicalName(1, 3, "tip");
  gmsh::option::setNumber("Mesh.MeshSizeMax", d / 4);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0);
  gmsh::option::setNumber("Mesh.RecombineAll", quads ? 1 : 0);
  gmsh::option::setNumber("Mesh.SecondOrderIncomplete", 0);
  gmsh::model::mesh::generate(2);
  gmsh::model::mesh::setOrder(order);
  fem::Mesh mesh = fem::meshFromGmshModel("cantilever");
  gmsh::clear();
  return mesh;
}

} // namespace

TEST_CASE("cantilever under tip load matches Timoshenko beam theory within 1 %") {
  const double I = d * d * d / 12, G = E / 2, kappa = 5.0 / 6;
  const double exact = P * L * L * L / (3 * E * I) + P * L / (kappa * G * d);
  for (bool quads : {false, true}) {
    SolidModel model(beam(2, quads), {MaterialLaw::LinearElastic, E, 0.0, 1000});
    model.fixGroup("clamp", 0, 0.0);
    model.fixGroup("clamp", 1, 0.0);
    model.addSurfaceLoad("tip", SurfaceLoadKind::Traction, false, {0.0, -P / d});
    TimeIntegrator integrator(model, {});
    integrator.solveStatic(1.0);
    double distance = 1;
    const int tip = fem::nearestNode(model.mesh(), {L, d / 2, 0}, &distance);
    REQUIRE(distance < 1e-12);
    const double deflection = -integrator.state().u[2 * tip + 1];
    std::cout << "cantilever " << (quads ? "Quad9" : "Tri6") << ": tip deflection " << deflection
              << " m, Timoshenko " << exact << " m\n";
    CHECK(deflection == Approx(exact).epsilon(0.01));
  }
}
