// Thick-walled cylinder under internal pressure (Lamé), plane strain, quarter section with
// symmetry planes. Exact radial displacement for inner radius a, outer b, pressure p:
//   u_r(r) = (1+ν) p a² / (E (b²-a²)) · ((1-2ν) r + b²/r).
// The L2 norm of the displacement error must fall at the element's order h^(k+1): measured on
// three meshes (h, h/2, h/4) and asserted from the two finest. Tolerances: k+1 - 0.25, the
// pre-asymptotic slack seen for unstructured meshes (measured orders are printed).
#include "common/fem/Geometry.hpp"
#include "common/fem/GmshMesh.hpp"
#include "common/fem/Quadrature.hpp"
#include "solid-solver/fe/TimeIntegrator.hpp"

#include <catch2/catch.hpp>
#include <gmsh.h>

#include <cmath>
#include <iostream>

using namespace systole;
using namespace systole::solid;

namespace {

constexpr double a = 0.1, b = 0.2, p = 50e6, E = 200e9, nu = 0.3;

double exactRadial(double r) {
  return (1 + nu) * p * a * a / (E * (b * b - a * a)) * ((1 - 2 * nu) * r + b * b / r);
}

fem::Mesh quarterAnnulus(double h, int order, bool quads) {
  fem::ensureGmsh();
  gmsh::clear();
  gmsh::model::add("lame");
  const int outer = gmsh::model::occ::addDisk(0, 0, 0, b, b);
  const int inner = gmsh::model::occ::addDisk(0, 0, 0, a, a);
  const int box = gmsh::model::occ::addRectangle(0, 0, 0, b, b);
  gmsh::vectorpair ring, quarter;
  std::vector<gmsh::vectorpair> ringMap, quarterMap;
  gmsh::model::occ::cut({{2, outer}}, {{2, inner}}, ring, ringMap);
  gmsh::model::occ::intersect(ring, {{2, box}}, quarter, quarterMap);
  gmsh::model::occ::synchronize();
  gmsh::model::addPhysicalGroup(2, {quarter[0].second}, 1);
  gmsh::model::setPhysicalName(2, 1, "wall");
  gmsh::vectorpair boundary;
  gmsh::model::getBoundary(quarter, boundary, false, false, false);
  std::vector<int> innerCurves, xSym, ySym;
  for (auto [d, tag] : boundary) {
    double x, y, z;
    gmsh::model::occ::getCenterOfMass(d, tag, x, y, z);
    const double r = std::hypot(x, y);
    if (std::abs(x) < 1e-9) xSym.push_back(tag);
    else if (std::abs(y) < 1e-9) ySym.push_back(tag);
    else if (r < 0.5 * (a + b)) innerCurves.push_back(tag);
  }
  gmsh::model::addPhysicalGroup(1, innerCurves, 2);
  gmsh::model::setPhysicalName(1, 2, "inner");
  gmsh::model::addPhysicalGroup(1, xSym, 3);
  gmsh::model::setPhysicalName(1, 3, "symmetry-x");
  gmsh::model::addPhysicalGroup(1, ySym, 4);
  gmsh::model::setPhysicalName(1, 4, "symmetry-y");
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0);
  gmsh::option::setNumber("Mesh.RecombineAll", quads ? 1 : 0);
  gmsh::option::setNumber("Mesh.SecondOrderIncomplete", 0);
  gmsh::model::mesh::generate(2);
  gmsh::model::mesh::setOrder(order);
  fem::Mesh mesh = fem::meshFromGmshModel("quarter annulus h=" + std::to_string(h));
  gmsh::clear();
  return mesh;
}

double displacementErrorL2(double h, int order, bool quads) {
  SolidModel model(quarterAnnulus(h, order, quads), {MaterialLaw::LinearElastic, E, nu, 7800});
  model.symmetryGroup("symmetry-x");
  model.symmetryGroup("symmetry-y");
  model.addSurfaceLoad("inner", true, false, {p});
  TimeIntegrator integrator(model, {});
  integrator.solveStatic(1.0);
  const auto& u = integrator.state().u;
  const auto& mesh = model.mesh();
  double sum = 0;
  Eigen::MatrixXd X, G;
  Eigen::VectorXd N;
  for (const auto& block : mesh.cells) {
    const auto& ref = fem::ReferenceElement::of(block.type);
    const auto& rule = fem::quadratureRule(fem::shapeOf(block.type), 2 * order + 2);
    for (int c = 0; c < block.size(); ++c) {
      fem::cellCoordinates(mesh, block, c, X);
      for (int q = 0; q < rule.size(); ++q) {
        const double dV = rule.weights[q] * fem::physicalGradients(ref, X, rule.points[q], N, G);
        Eigen::Vector2d x = X.transpose() * N, uh(0, 0);
        for (int n = 0; n < block.nodesPerCell(); ++n)
          uh += N[n] * Eigen::Vector2d(u[2 * block.cell(c)[n]], u[2 * block.cell(c)[n] + 1]);
        const double r = x.norm();
        const Eigen::Vector2d exact = exactRadial(r) * x / r;
        sum += (uh - exact).squaredNorm() * dV;
      }
    }
  }
  return std::sqrt(sum);
}

void checkOrder(int order, bool quads) {
  const double h0 = 0.02;
  std::vector<double> errors;
  for (double h : {h0, h0 / 2, h0 / 4}) errors.push_back(displacementErrorL2(h, order, quads));
  const double rate1 = std::log2(errors[0] / errors[1]), rate2 = std::log2(errors[1] / errors[2]);
  std::cout << "Lame " << (quads ? "quad" : "tri") << " order " << order << ": L2 errors "
            << errors[0] << " " << errors[1] << " " << errors[2] << ", rates " << rate1 << " "
            << rate2 << "\n";
  CHECK(rate2 > order + 1 - 0.25);
}

} // namespace

TEST_CASE("Lame cylinder: Tri3 displacement error falls as h^2") { checkOrder(1, false); }
TEST_CASE("Lame cylinder: Tri6 displacement error falls as h^3") { checkOrder(2, false); }
TEST_CASE("Lame cylinder: Quad4 displacement error falls as h^2") { checkOrder(1, true); }
TEST_CASE("Lame cylinder: Quad9 displacement error falls as h^3") { checkOrder(2, true); }
