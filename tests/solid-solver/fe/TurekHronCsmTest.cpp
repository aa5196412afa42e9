// Turek & Hron (2006) CSM1 and CSM2: the bar of the FSI benchmark bending under gravity
// (2 m/s² downward), Saint Venant–Kirchhoff, plane strain, ρs = 1000, νs = 0.4, μs = 0.5e6 (CSM1)
// and 2e6 (CSM2). Reference tip displacements (their finest mesh, 2nd order elements):
//   CSM1 ux = -7.187e-3, uy = -6.610e-2 m;  CSM2 ux = -4.690e-4, uy = -1.690e-2 m.
// Asserted: on the finest of three Tri6 meshes both components within 1 % (the issue's
// criterion), and the change between successive meshes shrinks (mesh convergence, printed).
// CI runs h = 8, 4, 2 mm; the [.long] cases repeat it at 4, 2, 1 mm (about a minute; label long).
#include "common/fem/GmshMesh.hpp"
#include "common/fem/WatchPoints.hpp"
#include "solid-solver/fe/TimeIntegrator.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

using namespace systole;
using namespace systole::solid;

namespace {

Eigen::Vector2d tipDisplacement(double mu, double h) {
  const double nu = 0.4;
  const Material material{MaterialLaw::StVenantKirchhoff, 2 * mu * (1 + nu), nu, 1000};
  SolidModel model(fem::generateGmshMesh(SYSTOLE_SOURCE_DIR "/meshes/solid/turek-hron-csm.geo", 2, h),
                   material);
  model.fixGroup("clamp", 0, 0.0);
  model.fixGroup("clamp", 1, 0.0);
  model.setGravity(Eigen::Vector2d(0, -2.0));
  TimeIntegrator integrator(model, {});
  integrator.solveStaticIncrementally(2);
  const int a = fem::nearestNode(model.mesh(), {0.6, 0.2, 0});
  return {integrator.state().u[2 * a], integrator.state().u[2 * a + 1]};
}

void checkCsm(const char* name, double mu, Eigen::Vector2d reference, double coarsest) {
  std::vector<Eigen::Vector2d> tips;
  for (double h : {coarsest, coarsest / 2, coarsest / 4}) {
    tips.push_back(tipDisplacement(mu, h));
    std::cout << name << " h = " << h << ": ux = " << tips.back()[0] << ", uy = " << tips.back()[1]
              << " (reference " << reference[0] << ", " << reference[1] << ")\n";
  }
  CHECK((tips[2] - tips[1]).norm() < (tips[1] - tips[0]).norm());
  CHECK(tips[2][0] == Approx(reference[0]).epsilon(0.01));
  CHECK(tips[2][1] == Approx(reference[1]).epsilon(0.01));
}

} // namespace

TEST_CASE("Turek-Hron CSM1: tip displacement within 1 % of the reference") {
  checkCsm("CSM1", 0.5e6, {-7.187e-3, -6.610e-2}, 0.008);
}

TEST_CASE("Turek-Hron CSM2: tip displacement within 1 % of the reference") {
  checkCsm("CSM2", 2.0e6, {-4.690e-4, -1.690e-2}, 0.008);
}

TEST_CASE("Turek-Hron CSM1 on finer meshes (4, 2, 1 mm): tip displacement within 1 %", "[.long]") {
  checkCsm("CSM1", 0.5e6, {-7.187e-3, -6.610e-2}, 0.004);
}

TEST_CASE("Turek-Hron CSM2 on finer meshes (4, 2, 1 mm): tip displacement within 1 %", "[.long]") {
  checkCsm("CSM2", 2.0e6, {-4.690e-4, -1.690e-2}, 0.004);
}
