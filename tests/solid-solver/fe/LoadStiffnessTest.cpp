// The follower-pressure load stiffness (SolidModel::addLoadStiffness):
//  - it is the derivative of the pressure force: K_load v against the central difference of
//    f_ext along v, on 2D and 3D facets of linear and quadratic cells;
//  - with it Newton converges quadratically: on a pressure-loaded case the residual ratios
//    log(r_{k+1}/r_0) / log(r_k/r_0) of the last iterations above round-off are ≥ 1.8, and the
//    converged answer is the one Newton reaches without it (load stiffness off).
#include "tests/solid-solver/fe/TestMeshes.hpp"
#include "solid-solver/fe/TimeIntegrator.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <random>

using namespace systole;
using namespace systole::solid;

namespace {

Eigen::VectorXd randomVector(int n, double scale, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> d(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = d(random);
  return v;
}

// ‖K_load v + (f(u+εv) - f(u-εv))/2ε‖ / ‖K_load v‖ (K_load is the tangent of -f_ext).
double loadStiffnessError(fem::Mesh mesh, const std::string& group) {
  SolidModel model(std::move(mesh), {MaterialLaw::StVenantKirchhoff, 1e6, 0.3, 0});
  const int load = model.addSurfaceLoad(group, SurfaceLoadKind::Pressure, true, {1e3});
  // A pressure that varies over the surface: the non-symmetric part of K_load depends on it.
  auto& values = model.surfaceLoad(load).values;
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = 1e3 * (1 + 0.5 * std::sin(3.0 * i));
  const Eigen::VectorXd u = randomVector(model.dofCount(), 0.02, 1);
  const Eigen::VectorXd v = randomVector(model.dofCount(), 1.0, 2);
  fem::SparseMatrix K(model.pattern());
  K.setZero();
  REQUIRE(model.addLoadStiffness(u, 0.7, K));
  Eigen::VectorXd Kv, plus, minus;
  K.multiply(v, Kv);
  const double eps = 1e-6;
  model.externalForce(u + eps * v, 0.7, plus);
  model.externalForce(u - eps * v, 0.7, minus);
  const Eigen::VectorXd difference = -(plus - minus) / (2 * eps);
  return (Kv - difference).norm() / Kv.norm();
}

// Relative residuals r_k/r_0 and the convergence orders log(r_{k+1})/log(r_k) of those pairs
// whose r_{k+1} is above the round-off floor (1e-13).
std::vector<double> convergenceOrders(const std::vector<double>& residuals) {
  std::vector<double> orders;
  for (std::size_t k = 1; k + 1 < residuals.size(); ++k) {
    const double r = residuals[k] / residuals[0], next = residuals[k + 1] / residuals[0];
    if (next > 1e-13 && r < 0.1) orders.push_back(std::log(next) / std::log(r));
  }
  return orders;
}

struct NewtonRun {
  Eigen::VectorXd u;
  NewtonResult result;
};

// The quarter annulus in SVK under a follower pressure large enough for finite strain (about 8 %
// hoop strain at the bore), one load step, with a uniform or a varying pressure.
NewtonRun annulusUnderPressure(LoadStiffness loadStiffness, const std::string& solver, bool varying) {
  SolidModel model(test::quarterAnnulus(0.1, 0.2, 0.02, 2, true),
                   {MaterialLaw::StVenantKirchhoff, 1e6, 0.3, 0});
  model.symmetryGroup("symmetry-x");
  model.symmetryGroup("symmetry-y");
  const int load = model.addSurfaceLoad("inner", SurfaceLoadKind::Pressure, true, {5e4});
  if (varying) {
    // p = p0 (1 + x/a)/2 on the bore: the load stiffness is not symmetric.
    auto& s = model.surfaceLoad(load);
    for (std::size_t i = 0; i < s.nodes.size(); ++i)
      s.values[i] = 5e4 * 0.5 * (1 + model.mesh().point(s.nodes[i])[0] / 0.1);
  }
  IntegratorSettings settings;
  settings.loadStiffness = loadStiffness;
  settings.linearSolver.kind = solver;
  settings.newton.residualTolerance = 1e-11;
  settings.newton.incrementTolerance = 1e-11;
  TimeIntegrator integrator(model, settings);
  NewtonRun run;
  run.result = integrator.solveStatic(1.0);
  run.u = integrator.state().u;
  return run;
}

void print(const char* name, const NewtonRun& run) {
  std::cout << name << ": " << run.result.iterations << " iterations, r_k/r_0 =";
  for (double r : run.result.residuals) std::cout << " " << r / run.result.residuals[0];
  std::cout << "\n";
}

} // namespace

TEST_CASE("load stiffness is the derivative of the follower pressure force") {
  using fem::CellType;
  CHECK(loadStiffnessError(test::unitBox(CellType::Quad4, 0.25), "right") < 1e-6);
  CHECK(loadStiffnessError(test::unitBox(CellType::Tri6, 0.25), "right") < 1e-6);
  CHECK(loadStiffnessError(test::unitBox(CellType::Hex8, 0.34), "right") < 1e-6);
  CHECK(loadStiffnessError(test::unitBox(CellType::Tet10, 0.5), "right") < 1e-6);
  CHECK(loadStiffnessError(test::unitBox(CellType::Hex27, 0.5), "right") < 1e-6);
}

TEST_CASE("uniform follower pressure: Newton converges quadratically with the symmetric tangent") {
  const NewtonRun off = annulusUnderPressure(LoadStiffness::Off, "cholmod", false);
  const NewtonRun on = annulusUnderPressure(LoadStiffness::Symmetric, "cholmod", false);
  print("uniform, load stiffness off", off);
  print("uniform, symmetric load stiffness", on);
  const auto orders = convergenceOrders(on.result.residuals);
  REQUIRE(!orders.empty());
  CHECK(orders.back() >= 1.8);
  CHECK(on.result.iterations < off.result.iterations);
  CHECK((on.u - off.u).norm() <= 1e-8 * on.u.norm());
}

TEST_CASE("varying follower pressure: Newton converges quadratically with the full tangent (UMFPACK)") {
  const NewtonRun off = annulusUnderPressure(LoadStiffness::Off, "cholmod", true);
  const NewtonRun full = annulusUnderPressure(LoadStiffness::Full, "umfpack", true);
  const NewtonRun symmetric = annulusUnderPressure(LoadStiffness::Symmetric, "cholmod", true);
  print("varying, load stiffness off", off);
  print("varying, full load stiffness", full);
  print("varying, symmetric part only", symmetric);
  const auto orders = convergenceOrders(full.result.residuals);
  REQUIRE(!orders.empty());
  CHECK(orders.back() >= 1.8);
  CHECK(full.result.iterations < off.result.iterations);
  CHECK((full.u - off.u).norm() <= 1e-8 * full.u.norm());
  CHECK((symmetric.u - off.u).norm() <= 1e-8 * full.u.norm());
}
