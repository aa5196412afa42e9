// The round-off floor of the strain and of Newton's residual (Material.hpp: E from H = F - I).
//  - E of a rotation θ times a small stretch ε (H formed without cancellation) is exact to
//    round-off relative to |H| + |H|² (printed: ε = 3e-9 and θ = 0, 1e-3, 0.1 have relative errors
//    0, 3e-11, 3e-9; (FᵀF - I)/2 has 2e-8, 2e-8, 7e-9). A large rotation leaves the 1e-16 |H|²
//    of HᵀH either way (θ = 1: both 2e-8).
//  - Newton on the Turek-Hron flag (Tri6, h = 5 mm, Saint Venant-Kirchhoff, a follower traction
//    of 1 Pa, FSI1's size, Newmark Δt = 1 ms) reaches ‖R‖ ≤ 1e-13 × the force scale in 3
//    iterations per step (measured 2e-15 to 1.3e-14 over 20 steps). With E from FᵀF it stalled
//    at 2.7e-11 N/m, 3e-10 of the force scale, and did not converge in 30 iterations.
#include "common/fem/GmshMesh.hpp"
#include "solid-solver/fe/TimeIntegrator.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <limits>

using namespace systole;
using namespace systole::solid;

TEST_CASE("Green-Lagrange strain of a rotation times a small stretch is exact to round-off") {
  const double eps = std::numeric_limits<double>::epsilon();
  for (double theta : {0.0, 1e-3, 0.1, 1.0}) {
    const double e1 = 3e-9, e2 = -2e-9, c1 = -2 * std::pow(std::sin(theta / 2), 2), s = std::sin(theta);
    // F = R(θ) diag(1 + e1, 1 + e2); H = (R - I) + R diag(e1, e2), R - I with cos θ - 1 = -2 sin²(θ/2).
    Eigen::Matrix2d H;
    H << c1 + (1 + c1) * e1, -s * (1 + e2), s * (1 + e1), c1 + (1 + c1) * e2;
    const Eigen::Matrix2d exact = Eigen::Vector2d(e1 + e1 * e1 / 2, e2 + e2 * e2 / 2).asDiagonal();
    const Eigen::Matrix2d F = Eigen::Matrix2d::Identity() + H;
    const double error = (greenLagrange<2>(H) - exact).norm();
    const double fromF = (0.5 * (F.transpose() * F - Eigen::Matrix2d::Identity()) - exact).norm();
    std::cout << "theta " << theta << ": |E - exact| / |E| from H " << error / exact.norm() << ", from F "
              << fromF / exact.norm() << "\n";
    CHECK(error <= 8 * eps * (H.norm() + H.squaredNorm() + exact.norm()));
  }
}

TEST_CASE("Newton on the Turek-Hron flag converges below 1e-13 of the force scale") {
  const double mu = 0.5e6, nu = 0.4;
  SolidModel model(fem::generateGmshMesh(SYSTOLE_SOURCE_DIR "/meshes/solid/turek-hron-csm.geo", 2, 0.005),
                   {MaterialLaw::StVenantKirchhoff, 2 * mu * (1 + nu), nu, 1e4});
  model.fixGroup("clamp", 0, 0.0);
  model.fixGroup("clamp", 1, 0.0);
  model.addSurfaceLoad("interface", SurfaceLoadKind::Traction, true, {0.2, 1.0});
  IntegratorSettings settings;
  settings.scheme = TimeScheme::Newmark;
  settings.newton.residualTolerance = 1e-13;
  settings.newton.incrementTolerance = 1e-13;
  settings.newton.tangentReuse = 0;
  TimeIntegrator integrator(model, settings);
  for (int n = 1; n <= 20; ++n) {
    const NewtonResult r = integrator.step(1e-3);
    INFO("step " << n << ": |R| / reference = " << r.residual / r.reference << " after " << r.iterations
                 << " iterations");
    REQUIRE(r.residual <= 1e-13 * r.reference);
  }
}
