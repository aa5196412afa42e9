// Patch tests: a homogeneous deformation x = (I + H) X prescribed on the boundary must be
// reproduced exactly at every interior node, for every element type, on distorted meshes.
//  - linear-elastic: u = H X with a small H (linear problem);
//  - saint-venant-kirchhoff and neo-hookean: finite H (|H| ~ 0.2), solved by Newton.
// Constant F gives constant stress, so div P = 0 holds pointwise and the discrete solution equals
// the exact one: the only error is round-off and the Newton tolerance (1e-12 relative): 1e-9.
#include "tests/solid-solver/fe/TestMeshes.hpp"
#include "solid-solver/fe/TimeIntegrator.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace systole;
using namespace systole::solid;
using fem::CellType;

namespace {

double patchError(CellType type, MaterialLaw law, double scale) {
  const fem::Mesh mesh = test::unitBox(type, fem::dimensionOf(type) == 2 ? 0.25 : 0.34);
  const int dim = mesh.dimension;
  Material material{law, 1.0e6, 0.3, 1000};
  SolidModel model(mesh, material);
  Eigen::MatrixXd H(dim, dim);
  if (dim == 2) H << 0.10, 0.05, -0.04, 0.08;
  else H << 0.10, 0.05, -0.02, -0.04, 0.08, 0.03, 0.02, -0.05, -0.06;
  H *= scale;
  auto exact = [&](int node) { return Eigen::VectorXd(H * mesh.point(node).head(dim)); };
  std::vector<char> onBoundary(mesh.nodeCount(), 0);
  for (int n = 0; n < mesh.nodeCount(); ++n) {
    for (int k = 0; k < dim; ++k) {
      const double x = mesh.point(n)[k];
      if (std::abs(x) < 1e-9 || std::abs(x - 1) < 1e-9) onBoundary[n] = 1;
    }
    if (!onBoundary[n]) continue;
    const Eigen::VectorXd u = exact(n);
    for (int k = 0; k < dim; ++k) model.fixDof(n * dim + k, u[k]);
  }
  IntegratorSettings settings;
  settings.newton.residualTolerance = 1e-12;
  settings.newton.incrementTolerance = 1e-12;
  TimeIntegrator integrator(model, settings);
  integrator.solveStatic(1.0);
  double worst = 0;
  int interior = 0;
  for (int n = 0; n < mesh.nodeCount(); ++n) {
    if (onBoundary[n]) continue;
    ++interior;
    const Eigen::VectorXd u = exact(n);
    for (int k = 0; k < dim; ++k) worst = std::max(worst, std::abs(integrator.state().u[n * dim + k] - u[k]));
  }
  REQUIRE(interior > 0); // the test needs interior nodes to mean anything
  return worst / H.norm();
}

} // namespace

TEST_CASE("patch test: constant strain is exact for every element type and law") {
  for (CellType type : {CellType::Tri3, CellType::Tri6, CellType::Quad4, CellType::Quad8,
                        CellType::Quad9, CellType::Tet4, CellType::Tet10, CellType::Hex8,
                        CellType::Hex20, CellType::Hex27}) {
    for (auto [law, scale] : {std::pair{MaterialLaw::LinearElastic, 0.01},
                              std::pair{MaterialLaw::StVenantKirchhoff, 1.0},
                              std::pair{MaterialLaw::NeoHookean, 1.0}}) {
      INFO(fem::nameOf(type) << " " << nameOf(law));
      CHECK(patchError(type, law, scale) < 1e-9);
    }
  }
}
