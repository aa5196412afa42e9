// The 2D Taylor–Hood kernel from reference integrals (TaylorHoodTriangleKernel) against the
// quadrature kernel it replaces: the same residual and Jacobian to round-off on random straight
// triangles and fields, for Newton, Picard, Stokes and a semi-implicit convecting velocity.
#include "fluid-solver/ns/TaylorHoodKernel.hpp"
#include "fluid-solver/ns/TaylorHoodTriangleKernel.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace systole::fluid::ns;

TEST_CASE("Taylor-Hood triangle kernel: same residual and Jacobian as the quadrature kernel") {
  const TaylorHoodKernel<2> quadrature;
  const TaylorHoodTriangleKernel tables;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const auto fill = [&](auto& m) {
    for (int i = 0; i < m.rows(); ++i)
      for (int j = 0; j < m.cols(); ++j) m(i, j) = uniform(random);
  };
  for (int trial = 0; trial < 40; ++trial) {
    TaylorHoodTriangleKernel::Values cell;
    // A thin or skewed cell as often as a regular one.
    cell.corners << 0, 1, 0.3, 0, 0, 1;
    Eigen::Matrix<double, 2, 3> jitter;
    fill(jitter);
    cell.corners = 3.0 * (cell.corners + 0.3 * jitter);
    cell.corners.row(1) *= trial % 3 == 0 ? 0.01 : 1.0;
    fill(cell.u);
    fill(cell.w);
    fill(cell.h);
    fill(cell.p);
    cell.advecting = trial % 4 == 3 ? Eigen::Matrix<double, 6, 2>(cell.u * 0.7 + cell.w) : cell.u;
    KernelCoefficients k;
    k.density = 1000.0;
    k.viscosity = 0.5;
    k.alpha = trial % 5 == 0 ? 0.0 : 150.0;
    k.convection = trial % 4 != 1;
    k.newton = trial % 4 != 2;
    TaylorHoodTriangleKernel::LocalVector r1, r2;
    TaylorHoodTriangleKernel::LocalMatrix j1, j2;
    const double det1 = quadrature.evaluate(cell, k, r1, &j1);
    const double det2 = tables.evaluate(cell, k, r2, &j2);
    REQUIRE(det2 == Approx(det1).epsilon(1e-14));
    if (det1 <= 0) continue;
    CHECK((r2 - r1).cwiseAbs().maxCoeff() <= 1e-12 * r1.cwiseAbs().maxCoeff());
    CHECK((j2 - j1).cwiseAbs().maxCoeff() <= 1e-12 * j1.cwiseAbs().maxCoeff());
    TaylorHoodTriangleKernel::LocalVector r3;
    tables.evaluate(cell, k, r3, nullptr);
    CHECK(r3 == r2);
  }
}
