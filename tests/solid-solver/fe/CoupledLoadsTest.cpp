// The loads the solid reads from the coupler (SurfaceLoadKind), on a bar stretched at large
// strain: the unit square/cube held by symmetry planes at x = 0 (and y = 0, z = 0), neo-Hookean
// (E = 1e6, ν = 0.3), so the stretch is homogeneous and the end stays flat.
//  - Traction, follower (a Cauchy traction t_x = 3e5 Pa, as a fluid writes it): the reaction at
//    x = 0 equals t × the end's CURRENT area to the Newton tolerance, which differs from t × the
//    reference area by the lateral contraction (11 % in 2D, 15 % in 3D here);
//  - Traction, dead (the scene's loads.surface traction): the reaction is t × the REFERENCE area;
//  - Force (nodal forces, N; N/m in 2D): the reaction equals the sum of the given nodal forces
//    to round-off, whatever the deformation;
//  - the follower traction's load stiffness is the derivative of its force (central difference,
//    relative 1e-6) and with the full tangent Newton converges quadratically.
#include "tests/solid-solver/fe/TestMeshes.hpp"
#include "solid-solver/fe/TimeIntegrator.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <random>

using namespace systole;
using namespace systole::solid;
using fem::CellType;

namespace {

constexpr double E = 1e6, nu = 0.3, t = 3e5;

// The unit box held by symmetry: u_x = 0 on x = 0, u_y = 0 on y = 0, u_z = 0 on z = 0 (3D).
SolidModel heldBox(CellType cell) {
  SolidModel model(test::unitBox(cell, fem::dimensionOf(cell) == 2 ? 0.25 : 0.34),
                   {MaterialLaw::NeoHookean, E, nu, 0});
  model.symmetryGroup("left");
  model.symmetryGroup("bottom");
  if (model.dimension() == 3)
    for (int n = 0; n < model.mesh().nodeCount(); ++n)
      if (std::abs(model.mesh().point(n).z()) < 1e-12) model.fixDof(3 * n + 2, 0.0);
  return model;
}

IntegratorSettings tight(LoadStiffness loadStiffness = LoadStiffness::Full) {
  IntegratorSettings settings;
  settings.linearSolver.kind = "umfpack";
  settings.loadStiffness = loadStiffness;
  settings.newton.residualTolerance = 1e-12;
  settings.newton.incrementTolerance = 1e-12;
  return settings;
}

// The reaction: the axial force the body puts on its support at x = 0, -Σ f_int,x over the
// support's nodes (Σ f_int vanishes over all nodes, and equals f_ext at the free ones).
double reactionX(const SolidModel& model, const Eigen::VectorXd& u) {
  Eigen::VectorXd f;
  model.internalForce(u, f, nullptr);
  double sum = 0;
  for (int n : model.mesh().group("left").nodes()) sum -= f[n * model.dimension()];
  return sum;
}

// Measure (length in 2D, area in 3D) of the group's facets with nodes moved by u; the end stays
// flat, so its pieces measure it exactly.
double measure(const SolidModel& model, int load, const Eigen::VectorXd& u) {
  const int dim = model.dimension();
  const auto& nodes = model.surfaceLoad(load).nodes;
  auto x = [&](int entry) {
    Eigen::Vector3d p = model.mesh().point(nodes[entry]);
    for (int k = 0; k < dim; ++k) p[k] += u[nodes[entry] * dim + k];
    return p;
  };
  const SurfacePieces pieces = model.surfacePieces(load);
  double sum = 0;
  for (const auto& e : pieces.edges) sum += (x(e[1]) - x(e[0])).norm();
  for (const auto& tri : pieces.triangles) sum += 0.5 * (x(tri[1]) - x(tri[0])).cross(x(tri[2]) - x(tri[0])).norm();
  for (const auto& q : pieces.quads) sum += 0.5 * (x(q[2]) - x(q[0])).cross(x(q[3]) - x(q[1])).norm();
  return sum;
}

} // namespace

TEST_CASE("coupled Traction acts per deformed area: the reaction is t times the current end area") {
  for (CellType cell : {CellType::Tri6, CellType::Quad9, CellType::Hex8, CellType::Tet10}) {
    INFO(fem::nameOf(cell));
    SolidModel model = heldBox(cell);
    std::vector<double> traction(model.dimension(), 0.0);
    traction[0] = t;
    const int load = model.addSurfaceLoad("right", SurfaceLoadKind::Traction, true, traction);
    TimeIntegrator integrator(model, tight());
    const NewtonResult r = integrator.solveStatic(1.0);
    const auto& u = integrator.state().u;
    const double reference = measure(model, load, Eigen::VectorXd::Zero(u.size()));
    const double current = measure(model, load, u);
    std::cout << "Cauchy traction on " << fem::nameOf(cell) << ": reaction " << reactionX(model, u)
              << ", t x current area " << t * current << ", t x reference area " << t * reference
              << " (" << r.iterations << " Newton iterations)\n";
    CHECK(reference == Approx(1.0).epsilon(1e-12));
    CHECK(current < 0.95 * reference); // large strain: the areas differ measurably
    CHECK(reactionX(model, u) == Approx(t * current).epsilon(1e-9));
    // What interface-load.csv reports: the applied load's total on the deformed end.
    CHECK(model.loadResultant(load, u).x() == Approx(t * current).epsilon(1e-12));
    CHECK(std::abs(model.loadResultant(load, u).y()) <= 1e-12 * t);
  }
}

TEST_CASE("the scene's dead traction acts per reference area") {
  SolidModel model = heldBox(CellType::Tri6);
  const int load = model.addSurfaceLoad("right", SurfaceLoadKind::Traction, false, {t, 0.0});
  TimeIntegrator integrator(model, tight());
  integrator.solveStatic(1.0);
  const auto& u = integrator.state().u;
  CHECK(measure(model, load, u) < 0.95);
  CHECK(reactionX(model, u) == Approx(t * 1.0).epsilon(1e-9));
  CHECK(model.loadResultant(load, u).x() == Approx(t * 1.0).epsilon(1e-12));
}

TEST_CASE("coupled Force: the reaction is the sum of the nodal forces, to round-off") {
  for (CellType cell : {CellType::Tri6, CellType::Hex8}) {
    INFO(fem::nameOf(cell));
    SolidModel model(test::unitBox(cell, fem::dimensionOf(cell) == 2 ? 0.25 : 0.34),
                     {MaterialLaw::NeoHookean, E, nu, 0});
    const int dim = model.dimension();
    for (int k = 0; k < dim; ++k) model.fixGroup("left", k, 0.0);
    const int load = model.addSurfaceLoad("right", SurfaceLoadKind::Force, false, std::vector<double>(dim, 0.0));
    // Uneven nodal forces, summing to about 0.3 E × the end area: a large, non-uniform stretch.
    auto& values = model.surfaceLoad(load).values;
    std::mt19937 random(3);
    std::uniform_real_distribution<double> spread(0.5, 1.5);
    const int count = static_cast<int>(model.surfaceLoad(load).nodes.size());
    Eigen::VectorXd total = Eigen::VectorXd::Zero(dim);
    for (int i = 0; i < count; ++i)
      for (int k = 0; k < dim; ++k) {
        values[i * dim + k] = (k == 0 ? 0.3 : 0.02) * E / count * spread(random);
        total[k] += values[i * dim + k];
      }
    TimeIntegrator integrator(model, tight());
    integrator.solveStatic(1.0);
    Eigen::VectorXd f;
    model.internalForce(integrator.state().u, f, nullptr);
    Eigen::VectorXd reaction = Eigen::VectorXd::Zero(dim);
    for (int n : model.mesh().group("left").nodes())
      for (int k = 0; k < dim; ++k) reaction[k] -= f[n * dim + k];
    std::cout << "nodal forces on " << fem::nameOf(cell) << ": sum " << total.transpose() << ", reaction "
              << reaction.transpose() << "\n";
    CHECK(integrator.state().u.cwiseAbs().maxCoeff() > 0.1); // large deformation
    CHECK((reaction - total).norm() <= 1e-12 * total.norm());
    CHECK((model.loadResultant(load, integrator.state().u).head(dim) - total).norm() <= 1e-14 * total.norm());
  }
}

namespace {

// ‖K_load v + (f(u+εv) - f(u-εv))/2ε‖ / ‖K_load v‖ for a varying follower traction.
double tractionStiffnessError(CellType cell) {
  SolidModel model(test::unitBox(cell, fem::dimensionOf(cell) == 2 ? 0.25 : 0.5),
                   {MaterialLaw::StVenantKirchhoff, 1e6, 0.3, 0});
  const int dim = model.dimension();
  const int load = model.addSurfaceLoad("right", SurfaceLoadKind::Traction, true, std::vector<double>(dim, 0.0));
  auto& values = model.surfaceLoad(load).values;
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = 1e3 * (1 + 0.5 * std::sin(3.0 * i));
  std::mt19937 random(5);
  std::uniform_real_distribution<double> d(-1, 1);
  Eigen::VectorXd u(model.dofCount()), v(model.dofCount());
  for (int i = 0; i < model.dofCount(); ++i) u[i] = 0.02 * d(random), v[i] = d(random);
  fem::SparseMatrix K(model.pattern());
  K.setZero();
  REQUIRE(model.addLoadStiffness(u, 0.7, K));
  Eigen::VectorXd Kv, plus, minus;
  K.multiply(v, Kv);
  const double eps = 1e-6;
  model.externalForce(u + eps * v, 0.7, plus);
  model.externalForce(u - eps * v, 0.7, minus);
  return (Kv + (plus - minus) / (2 * eps)).norm() / Kv.norm();
}

} // namespace

TEST_CASE("follower traction: load stiffness is the derivative of its force; Newton is quadratic") {
  for (CellType cell : {CellType::Quad4, CellType::Tri6, CellType::Hex8, CellType::Tet10, CellType::Hex27}) {
    INFO(fem::nameOf(cell));
    CHECK(tractionStiffnessError(cell) < 1e-6);
  }
  SolidModel model = heldBox(CellType::Tri6);
  model.addSurfaceLoad("right", SurfaceLoadKind::Traction, true, {t, 0.0});
  TimeIntegrator integrator(model, tight());
  const NewtonResult r = integrator.solveStatic(1.0);
  const auto& res = r.residuals;
  std::cout << "Cauchy traction, full tangent: r_k/r_0 =";
  for (double x : res) std::cout << " " << x / res[0];
  std::cout << "\n";
  // The last pair above round-off: log(r_k+1/r_0) / log(r_k/r_0) ≥ 1.8.
  double order = 0;
  for (std::size_t k = 1; k + 1 < res.size(); ++k)
    if (res[k + 1] / res[0] > 1e-13 && res[k] / res[0] < 0.1) order = std::log(res[k + 1] / res[0]) / std::log(res[k] / res[0]);
  CHECK(order >= 1.8);
}
