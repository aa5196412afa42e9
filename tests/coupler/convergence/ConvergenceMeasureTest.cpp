#include "common/Error.hpp"
#include "coupler/convergence/ConvergenceMeasure.hpp"

#include <catch2/catch.hpp>

#include <limits>

using systole::config::ConvergenceKind;
using systole::convergence::ConvergenceMeasure;

namespace {
Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}
} // namespace

TEST_CASE("ConvergenceMeasure: absolute", "[convergence]") {
  const ConvergenceMeasure measure("Area", ConvergenceKind::Absolute, 0.5);
  // difference (3, 4, 0): norm 5
  auto result = measure.measure(vec({1, 1, 1}), vec({4, 5, 1}));
  CHECK(result.residual == Approx(5.0));
  CHECK_FALSE(result.converged);
  result = measure.measure(vec({1, 1, 1}), vec({1, 1.5, 1}));
  CHECK(result.residual == 0.5); // exactly at the limit counts as converged
  CHECK(result.converged);
  result = measure.measure(vec({1, 1, 1}), vec({1.03, 1.04, 1}));
  CHECK(result.residual == Approx(0.05));
  CHECK(result.converged);
  CHECK(measure.describe() == "absolute 0.5 on Area");
}

TEST_CASE("ConvergenceMeasure: relative", "[convergence]") {
  const ConvergenceMeasure measure("Pressure", ConvergenceKind::Relative, 1e-5);
  // difference norm 5e-5, current norm 10: residual 5e-6
  auto result = measure.measure(vec({6, 8}), vec({6 + 3e-5, 8 + 4e-5}));
  CHECK(result.residual == Approx(5e-5 / std::hypot(6 + 3e-5, 8 + 4e-5)));
  CHECK(result.converged);
  result = measure.measure(vec({6, 8}), vec({6.003, 8.004}));
  CHECK(result.residual == Approx(0.005 / std::hypot(6.003, 8.004)));
  CHECK_FALSE(result.converged);
  // Exactly at the limit counts as converged.
  const ConvergenceMeasure half("Pressure", ConvergenceKind::Relative, 0.5);
  result = half.measure(vec({0, 0}), vec({0, 1}));
  CHECK(result.residual == 1.0); // |(0,1) - (0,0)| / |(0,1)|
  CHECK_FALSE(result.converged);
  result = half.measure(vec({0, 1}), vec({0, 2}));
  CHECK(result.residual == 0.5);
  CHECK(result.converged);
  CHECK(measure.describe() == "relative 1e-05 on Pressure");
}

TEST_CASE("ConvergenceMeasure: relative with a zero current norm falls back to absolute",
          "[convergence]") {
  const ConvergenceMeasure measure("Displacement", ConvergenceKind::Relative, 1e-3);
  auto result = measure.measure(vec({0, 0, 0}), vec({0, 0, 0}));
  CHECK(result.residual == 0.0);
  CHECK(result.converged);
  result = measure.measure(vec({0, 3e-4, 4e-4}), vec({0, 0, 0}));
  CHECK(result.residual == Approx(5e-4));
  CHECK(result.converged);
  result = measure.measure(vec({0, 3, 4}), vec({0, 0, 0}));
  CHECK(result.residual == Approx(5.0));
  CHECK_FALSE(result.converged);
}

TEST_CASE("ConvergenceMeasure: non-finite values never converge", "[convergence]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (auto kind : {ConvergenceKind::Absolute, ConvergenceKind::Relative}) {
    const ConvergenceMeasure measure("Pressure", kind, 1e3);
    CHECK_FALSE(measure.measure(vec({1, 2}), vec({1, nan})).converged);
    CHECK_FALSE(measure.measure(vec({nan, 2}), vec({1, 2})).converged);
    CHECK_FALSE(measure.measure(vec({1, 2}), vec({inf, 2})).converged);
    CHECK_FALSE(measure.measure(vec({inf, 2}), vec({inf, 2})).converged); // inf - inf = NaN
  }
}

TEST_CASE("ConvergenceMeasure: invalid limit and size mismatch", "[convergence]") {
  for (double limit : {0.0, -1e-5, std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity()}) {
    CHECK_THROWS_AS(ConvergenceMeasure("Pressure", ConvergenceKind::Relative, limit),
                    systole::ConfigError);
    CHECK_THROWS_WITH(ConvergenceMeasure("Pressure", ConvergenceKind::Relative, limit),
                      Catch::Matchers::Contains("on Pressure"));
  }
  const ConvergenceMeasure measure("Pressure", ConvergenceKind::Absolute, 1e-5);
  CHECK_THROWS_AS(measure.measure(vec({1, 2}), vec({1, 2, 3})), systole::Error);
  CHECK_THROWS_WITH(measure.measure(vec({1, 2}), vec({1, 2, 3})),
                    Catch::Matchers::Contains("previous iterate has 2 values but current has 3"));
  CHECK(measure.measure(Eigen::VectorXd(), Eigen::VectorXd()).converged);
}
