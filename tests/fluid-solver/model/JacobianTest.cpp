// (a) The analytic Jacobians of TubeFlowEquations against central finite differences of the
// residual: ∂R/∂u and ∂R/∂a of the partitioned system, and the chain-rule Jacobian of the
// monolithic one, at perturbed states with forward and with reversed flow (both upwind branches).
#include "fluid-solver/model/TubeFlowEquations.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace systole::fluid;

namespace {

struct Point {
  FlowState old;
  double dt = 0.01;
  Eigen::VectorXd u, area;
};

// A state well away from the rest state, so every term of the residual contributes.
Point perturbedPoint(const Tube1dSettings& settings, double velocity, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int n = static_cast<int>(settings.cells) + 1;
  Point point;
  point.old = restState(settings);
  point.old.time = 0.037;
  point.u.resize(2 * n);
  point.area.resize(n);
  for (int i = 0; i < n; ++i) {
    point.old.velocity[i] = velocity + 0.5 * unit(random);
    point.old.pressure[i] = 100.0 * unit(random);
    point.old.area[i] = 1.0 + 0.02 * unit(random);
    point.u[2 * i] = velocity + 0.5 * unit(random);
    point.u[2 * i + 1] = 150.0 * unit(random);
    point.area[i] = 1.0 + 0.02 * unit(random);
  }
  return point;
}

// Largest entry-wise difference, scaled by the entry's size (>= 1).
double relativeDifference(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric) {
  return ((analytic - numeric).array().abs() / (1.0 + analytic.array().abs())).maxCoeff();
}

template <typename Residual>
Eigen::MatrixXd finiteDifferences(const Residual& residual, const Eigen::VectorXd& x, int rows) {
  Eigen::MatrixXd jacobian(rows, x.size());
  Eigen::VectorXd plus(rows), minus(rows);
  for (int j = 0; j < x.size(); ++j) {
    const double h = 1e-6 * (1.0 + std::abs(x[j]));
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    residual(xp, plus);
    residual(xm, minus);
    jacobian.col(j) = (plus - minus) / (2.0 * h);
  }
  return jacobian;
}

void checkJacobians(const Tube1dSettings& settings, double velocity) {
  const Point point = perturbedPoint(settings, velocity, 42);
  const TubeFlowEquations equations(settings, point.old);
  const int m = equations.unknownCount();

  SECTION("partitioned: dR/du") {
    Eigen::VectorXd r(m);
    Eigen::SparseMatrix<double> jacobian;
    equations.evaluatePartitioned(point.old, point.dt, point.u, point.area, r, &jacobian);
    const auto numeric = finiteDifferences(
        [&](const Eigen::VectorXd& u, Eigen::VectorXd& out) {
          equations.evaluatePartitioned(point.old, point.dt, u, point.area, out, nullptr);
        },
        point.u, m);
    CHECK(relativeDifference(Eigen::MatrixXd(jacobian), numeric) < 1e-6);
  }
  SECTION("partitioned: dR/da") {
    Eigen::VectorXd r(m);
    Triplets dRda;
    equations.evaluate(point.old, point.dt, point.u, point.area, r, nullptr, &dRda);
    Eigen::SparseMatrix<double> analytic(m, equations.vertexCount());
    analytic.setFromTriplets(dRda.begin(), dRda.end());
    const auto numeric = finiteDifferences(
        [&](const Eigen::VectorXd& a, Eigen::VectorXd& out) {
          equations.evaluate(point.old, point.dt, point.u, a, out, nullptr, nullptr);
        },
        point.area, m);
    CHECK(relativeDifference(Eigen::MatrixXd(analytic), numeric) < 1e-6);
  }
  SECTION("monolithic: dR/du with a = a(p)") {
    Eigen::VectorXd r(m);
    Eigen::SparseMatrix<double> jacobian;
    equations.evaluateMonolithic(point.old, point.dt, point.u, r, &jacobian);
    const auto numeric = finiteDifferences(
        [&](const Eigen::VectorXd& u, Eigen::VectorXd& out) {
          equations.evaluateMonolithic(point.old, point.dt, u, out, nullptr);
        },
        point.u, m);
    CHECK(relativeDifference(Eigen::MatrixXd(jacobian), numeric) < 1e-6);
  }
}

} // namespace

TEST_CASE("analytic Jacobians match finite differences, forward flow", "[jacobian]") {
  Tube1dSettings settings;
  settings.cells = 12; // every kind of row, small enough for dense comparisons
  checkJacobians(settings, 10.0);
}

TEST_CASE("analytic Jacobians match finite differences, reversed flow", "[jacobian]") {
  Tube1dSettings settings;
  settings.cells = 7;
  settings.density = 1.7;
  settings.wall = {3.0e4, 1.0, 50.0};
  checkJacobians(settings, -4.0); // every face flux < 0: the other upwind branch
}

TEST_CASE("the Jacobian is banded with half-bandwidth 4", "[jacobian]") {
  const Tube1dSettings settings;
  const Point point = perturbedPoint(settings, 10.0, 7);
  const TubeFlowEquations equations(settings, point.old);
  Eigen::VectorXd r;
  Eigen::SparseMatrix<double> jacobian;
  equations.evaluateMonolithic(point.old, point.dt, point.u, r, &jacobian);
  int band = 0;
  for (int k = 0; k < jacobian.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(jacobian, k); it; ++it) {
      band = std::max(band, static_cast<int>(std::abs(it.row() - it.col())));
    }
  }
  CHECK(band == 4);
}
