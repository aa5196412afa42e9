// The stabilized equal-order element (element p1p1, StabilizedP1Kernel): convergence, forces,
// checkpoints and the scene keys. The GCL tests (GeometricConservationTest.cpp) cover it too.
//
// Poiseuille in a 2D channel: the exact velocity is quadratic, which P1 cannot represent, so the
// L² velocity error falls as the P1 interpolation error, O(h²) (the SUPG/PSPG method is
// quasi-optimal in the energy norm, O(h), and duality gains one order in L²). The pressure is
// linear but not reproduced exactly either: PSPG's strong residual lacks −μΔu on P1 cells, a
// consistency error τ μΔu in the continuity equation; the pressure drop converges at first order
// (measured 1.25 and 1.15 on these meshes).
#include "tests/fluid-solver/ns/FlowErrors.hpp"
#include "tests/fluid-solver/ns/FlowSetups.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "common/Error.hpp"
#include "common/yaml/Settings.hpp"
#include "fluid-solver/ns/FluidSceneSettings.hpp"
#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

using namespace systole::fluid::ns;
using Kind = BoundaryCondition::Kind;

namespace {

NavierStokesSettings p1Settings() {
  NavierStokesSettings settings;
  settings.element = FlowElement::StabilizedP1;
  settings.linearization = Linearization::Picard;
  settings.maxNonlinearIterations = 60;
  settings.nonlinearTolerance = 1e-9;
  return settings;
}

// L² norm of u_h − u_exact over a 2D mesh, u_exact = 4 Um y (H − y)/H² e_x.
double channelError(const NavierStokesSolver& solver, double height, double peak) {
  return test::velocityL2Error(solver, 4, [&](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(4 * peak * x.y() * (height - x.y()) / (height * height), 0, 0);
  });
}

} // namespace

TEST_CASE("P1-P1: 2D Poiseuille velocity converges at second order in L2") {
  const double length = 1.0, height = 0.4, peak = 0.5, mu = 0.01;
  const std::vector<double> sizes{0.04, 0.02, 0.01};
  std::vector<double> errors, dropErrors;
  for (double h : sizes) {
    NavierStokesSettings settings = p1Settings();
    settings.scheme = TimeScheme::Steady;
    settings.viscosity = mu;
    settings.boundaries = {test::inlet("inlet", peak, BoundaryCondition::Profile::Parabolic),
                           test::condition("top", Kind::Wall), test::condition("bottom", Kind::Wall),
                           test::condition("outlet", Kind::TractionFree)};
    NavierStokesSolver solver(test::channel2d(length, height, h), settings);
    const StepReport report = solver.solveSteady();
    errors.push_back(channelError(solver, height, peak));
    const double drop = 8 * mu * peak * length / (height * height);
    const double dropError = std::abs(*solver.pressureAt({0.0, 0.2, 0}) - drop) / drop;
    std::printf("P1-P1 channel h %.3f: %d unknowns, %d Picard iterations, L2 velocity error "
                "%.3e, pressure drop error %.2e\n",
                h, solver.unknownCount(), report.nonlinearIterations, errors.back(), dropError);
    CHECK(dropError < 0.05);
    dropErrors.push_back(dropError);
  }
  for (std::size_t k = 1; k < sizes.size(); ++k) {
    const double order = std::log(errors[k - 1] / errors[k]) / std::log(sizes[k - 1] / sizes[k]);
    std::printf("P1-P1 channel: L2 order %.2f between h %.3f and %.3f\n", order, sizes[k - 1], sizes[k]);
    CHECK(order >= 1.8);
    CHECK(std::log(dropErrors[k - 1] / dropErrors[k]) / std::log(2.0) >= 0.9);
  }
}

// Schäfer & Turek 2D-1 (Re 20, steady, Picard) as in SchaeferTurekTest.cpp, on a mesh as fine
// near the cylinder as Taylor–Hood's and coarser away from it; the forces come from the same
// residual evaluation. Drag and pressure difference are robust on P1 meshes and held to the
// issue's 1 % (measured −0.03 % and −0.30 % here; +0.04/+0.07 % and −0.20/−0.45 % on the meshes
// (0.01, 0.0015) and (0.012, 0.002)). The lift, 500 times smaller than the drag, is not: measured
// +12.6 % here, +0.41 % and −15.2 % on those meshes, so it is held to 20 % only (sign and size),
// and lift-accurate benchmarks stay with Taylor–Hood, the default element.
TEST_CASE("P1-P1: Schaefer-Turek 2D-1 drag, lift and pressure difference") {
  NavierStokesSettings settings = p1Settings();
  settings.scheme = TimeScheme::Steady;
  settings.density = 1.0;
  settings.viscosity = 1e-3;
  settings.boundaries = {test::inlet("inlet", 0.3, BoundaryCondition::Profile::Parabolic),
                         test::condition("walls", Kind::Wall), test::condition("cylinder", Kind::Wall),
                         test::condition("outlet", Kind::TractionFree)};
  NavierStokesSolver solver(test::cylinderChannel(0.02, 0.0015), settings);
  const StepReport report = solver.solveSteady();
  const Eigen::Vector3d force = solver.force({"cylinder"});
  const double drag = 2 * force.x() / (1.0 * 0.04 * 0.1);
  const double lift = 2 * force.y() / (1.0 * 0.04 * 0.1);
  const double dp = *solver.pressureAt({0.15, 0.2, 0}) - *solver.pressureAt({0.25, 0.2, 0});
  std::printf("P1-P1 Schaefer-Turek 2D-1: %d unknowns, %d Picard iterations, %.2f s: cD %.6f "
              "(%.2f %%), cL %.6f (%.2f %%), dp %.6f (%.2f %%)\n",
              solver.unknownCount(), report.nonlinearIterations, report.seconds, drag,
              100 * (drag / 5.57953523384 - 1), lift, 100 * (lift / 0.010618948146 - 1), dp,
              100 * (dp / 0.11752016697 - 1));
  CHECK(drag == Approx(5.57953523384).epsilon(0.01));
  CHECK(lift == Approx(0.010618948146).epsilon(0.2));
  CHECK(dp == Approx(0.11752016697).epsilon(0.01));
}

// The 3D default for P1–P1, GMRES + ILU(0) on the node-blocked matrix (kept across steps while
// it converges fast), against MUMPS on a coarse pipe: three semi-implicit steps agree to the
// linear tolerance (1e-10 relative, preconditioned), so the blocked layout and the lagged
// factorization change nothing but the cost.
TEST_CASE("P1-P1: the ILU solver gives the direct solver's flow on a 3D pipe") {
  auto run = [](LinearSolverKind kind) {
    NavierStokesSettings settings = p1Settings();
    settings.linearization = Linearization::SemiImplicit;
    settings.viscosity = 0.004;
    settings.linear.kind = kind;
    settings.linear.relativeTolerance = 1e-10;
    settings.boundaries = {test::inlet("inlet", 1.0, BoundaryCondition::Profile::Parabolic),
                           test::condition("wall", Kind::Wall),
                           test::condition("outlet", Kind::TractionFree)};
    NavierStokesSolver solver(test::pipe3d(0.5, 1.0, 0.2), settings);
    int krylov = 0;
    for (int n = 0; n < 3; ++n) krylov += solver.step(0.01).linearIterations;
    return std::make_pair(solver.state(), krylov);
  };
  const auto [direct, directIterations] = run(LinearSolverKind::Direct);
  const auto [ilu, iluIterations] = run(LinearSolverKind::Ilu);
  const double u = direct.velocity.cwiseAbs().maxCoeff(), p = direct.pressure.cwiseAbs().maxCoeff();
  std::printf("P1-P1 pipe: ILU %d Krylov iterations in 3 steps; max velocity %.3f, pressure %.3f\n",
              iluIterations, u, p);
  CHECK(directIterations == 3);
  CHECK(iluIterations > 3);
  CHECK((ilu.velocity - direct.velocity).cwiseAbs().maxCoeff() <= 1e-7 * u);
  CHECK((ilu.pressure - direct.pressure).cwiseAbs().maxCoeff() <= 1e-7 * p);
}

// Implicit coupling repeats windows from a checkpoint: restoring the FlowState must give the
// same steps again, to the last bit with the direct solver (2D).
TEST_CASE("P1-P1: a restored checkpoint repeats the same steps") {
  NavierStokesSettings settings = p1Settings();
  settings.linearization = Linearization::SemiImplicit;
  settings.viscosity = 0.01;
  settings.boundaries = {test::inlet("inlet", 0.5, BoundaryCondition::Profile::Parabolic),
                         test::condition("top", Kind::Wall), test::condition("bottom", Kind::Wall),
                         test::condition("outlet", Kind::TractionFree)};
  NavierStokesSolver solver(test::channel2d(1.0, 0.4, 0.05), settings);
  auto wall = [&](int n) { // the top wall bulges, interior vertices follow linearly in y
    Eigen::Matrix3Xd x = solver.mesh().points;
    for (int v = 0; v < x.cols(); ++v)
      x(1, v) += 0.01 * std::sin(0.5 * n) * x(1, v) / 0.4 * std::sin(M_PI * x(0, v));
    return x;
  };
  for (int n = 1; n <= 3; ++n) solver.step(0.01, wall(n));
  const FlowState saved = solver.state();
  for (int n = 4; n <= 5; ++n) solver.step(0.01, wall(n));
  const FlowState first = solver.state();
  const Eigen::Vector3d firstForce = solver.force({"top"});
  solver.setState(saved);
  for (int n = 4; n <= 5; ++n) solver.step(0.01, wall(n));
  CHECK((solver.state().velocity - first.velocity).cwiseAbs().maxCoeff() == 0.0);
  CHECK((solver.state().pressure - first.pressure).cwiseAbs().maxCoeff() == 0.0);
  CHECK((solver.force({"top"}) - firstForce).norm() == 0.0);
  CHECK(first.velocity.cwiseAbs().maxCoeff() > 0.4); // the flow did develop
  CHECK(firstForce.norm() > 0.0);
}

// The scene reader: p1p1 steps semi-implicitly by default, and the combinations it does not
// support are refused naming the key.
TEST_CASE("P1-P1: scene keys element, linearization and linear-solver") {
  auto read = [](const std::string& extra) {
    const std::string text = "settings:\n  mesh: pipe.msh\n  density: 1000\n  viscosity: 0.004\n"
                             "  boundaries: {wall: {type: wall}}\n" + extra;
    const auto scene = systole::yaml::Settings::loadString(text, "scene.yaml");
    return FluidSceneSettings::read(scene.child("settings"), "navier-stokes", "scene.yaml");
  };
  CHECK(read("").flow.element == FlowElement::TaylorHood);
  CHECK(read("").flow.linearization == Linearization::Newton);
  const auto p1 = read("  element: p1p1\n");
  CHECK(p1.flow.element == FlowElement::StabilizedP1);
  CHECK(p1.flow.linearization == Linearization::SemiImplicit);
  CHECK(read("  element: p1p1\n  linear-solver: ilu\n").flow.linear.kind == LinearSolverKind::Ilu);
  CHECK_THROWS_WITH(read("  element: p1p1\n  linearization: newton\n"),
                    Catch::Contains("linearization") && Catch::Contains("p1p1"));
  CHECK_THROWS_WITH(read("  linear-solver: ilu\n"),
                    Catch::Contains("linear-solver") && Catch::Contains("p1p1"));
  CHECK_THROWS_WITH(read("  element: p2p2\n"), Catch::Contains("element"));
}
