// Thick-walled cylinder under internal pressure (Lamé), plane strain, quarter section with
// symmetry planes (3D: one layer of hexahedra, ends held axially). Exact radial displacement for inner radius a, outer b, pressure p:
//   u_r(r) = (1+ν) p a² / (E (b²-a²)) · ((1-2ν) r + b²/r).
// The L2 norm of the displacement error must fall at the element's order h^(k+1): measured on
// three meshes (h, h/2, h/4) and asserted from the two finest. Tolerances: k+1 - 0.25, the
// pre-asymptotic slack seen for unstructured meshes (measured orders are printed).
#include "common/fem/Geometry.hpp"
#include "common/fem/GmshMesh.hpp"
#include "common/fem/Quadrature.hpp"
#include "solid-solver/fe/TimeIntegrator.hpp"
#include "tests/solid-solver/fe/TestMeshes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

using namespace systole;
using namespace systole::solid;

namespace {

constexpr double a = 0.1, b = 0.2, p = 50e6, E = 200e9, nu = 0.3;

double exactRadial(double r) {
  return (1 + nu) * p * a * a / (E * (b * b - a * a)) * ((1 - 2 * nu) * r + b * b / r);
}

// dim 2: the quarter annulus (triangles or quads); dim 3: one layer of hexahedra of the quarter
// tube, ends held axially (plane strain, so the 2D solution holds in 3D).
fem::Mesh lameMesh(int dim, double h, int order, bool quads, bool serendipity) {
  if (dim == 2) return test::quarterAnnulus(a, b, h, order, quads);
  return test::quarterTube(a, b, 0.01, h, order, serendipity);
}

double displacementErrorL2(int dim, double h, int order, bool quads, bool serendipity = false) {
  SolidModel model(lameMesh(dim, h, order, quads, serendipity), {MaterialLaw::LinearElastic, E, nu, 7800});
  model.symmetryGroup("symmetry-x");
  model.symmetryGroup("symmetry-y");
  if (dim == 3) {
    model.symmetryGroup("end0");
    model.symmetryGroup("end1");
  }
  model.addSurfaceLoad("inner", SurfaceLoadKind::Pressure, false, {p});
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
        const Eigen::VectorXd x = X.transpose() * N;
        Eigen::VectorXd uh = Eigen::VectorXd::Zero(dim);
        for (int n = 0; n < block.nodesPerCell(); ++n)
          for (int k = 0; k < dim; ++k) uh[k] += N[n] * u[dim * block.cell(c)[n] + k];
        const double r = std::hypot(x[0], x[1]);
        Eigen::VectorXd exact = Eigen::VectorXd::Zero(dim);
        exact[0] = exactRadial(r) * x[0] / r;
        exact[1] = exactRadial(r) * x[1] / r;
        sum += (uh - exact).squaredNorm() * dV;
      }
    }
  }
  return std::sqrt(sum);
}

void checkOrder(int order, bool quads, int dim = 2, bool serendipity = false) {
  const double h0 = 0.02;
  std::vector<double> errors;
  for (double h : {h0, h0 / 2, h0 / 4}) errors.push_back(displacementErrorL2(dim, h, order, quads, serendipity));
  const double rate1 = std::log2(errors[0] / errors[1]), rate2 = std::log2(errors[1] / errors[2]);
  const char* kind = dim == 3 ? (order == 1 ? "hex8" : serendipity ? "hex20" : "hex27") : quads ? "quad" : "tri";
  std::cout << "Lame " << kind << " order " << order << ": L2 errors "
            << errors[0] << " " << errors[1] << " " << errors[2] << ", rates " << rate1 << " "
            << rate2 << "\n";
  CHECK(rate2 > order + 1 - 0.25);
}

} // namespace

TEST_CASE("Lame cylinder: Tri3 displacement error falls as h^2") { checkOrder(1, false); }
TEST_CASE("Lame cylinder: Tri6 displacement error falls as h^3") { checkOrder(2, false); }
TEST_CASE("Lame cylinder: Quad4 displacement error falls as h^2") { checkOrder(1, true); }
TEST_CASE("Lame cylinder: Quad9 displacement error falls as h^3") { checkOrder(2, true); }
TEST_CASE("Lame cylinder: Hex8 displacement error falls as h^2") { checkOrder(1, true, 3); }
TEST_CASE("Lame cylinder: Hex27 displacement error falls as h^3") { checkOrder(2, true, 3); }
TEST_CASE("Lame cylinder: Hex20 displacement error falls as h^3") { checkOrder(2, true, 3, true); }
