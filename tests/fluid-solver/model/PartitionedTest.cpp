// (d) The partitioned fluid and the monolithic reference are the same equations: fed the
// monolithic area, the partitioned fluid step returns the monolithic pressure; and the in-process
// fixed-point iteration fluid ↔ tube law, under-relaxed, converges to the monolithic solution,
// while plain Gauss–Seidel does not (the benchmark's point).
#include "common/Error.hpp"
#include "fluid-solver/model/MonolithicTube1d.hpp"
#include "fluid-solver/model/Tube1d.hpp"

#include <catch2/catch.hpp>

#include <limits>
#include <span>

using namespace systole::fluid;

namespace {
std::span<const double> view(const Eigen::VectorXd& v) { return {v.data(), std::size_t(v.size())}; }

// Relative residual |a(P(a)) - a| / |a(P(a))| of one fluid solve from `start` with area `a`,
// and the relaxed update of `a`.
double relaxedIteration(Tube1d& fluid, const FlowState& start, const systole::tube::TubeLaw& law,
                        double omega, Eigen::VectorXd& a) {
  fluid.setState(start);
  fluid.step(0.01, view(a));
  Eigen::VectorXd next(a.size());
  for (int i = 0; i < a.size(); ++i) next[i] = law.area(fluid.state().pressure[i]);
  const double residual = (next - a).norm() / next.norm();
  a += omega * (next - a);
  return residual;
}
} // namespace

TEST_CASE("fed the monolithic area, the partitioned step reproduces the monolithic pressure",
          "[partitioned]") {
  const Tube1dSettings settings;
  MonolithicTube1d monolithic(settings);
  Tube1d partitioned(settings);
  double worstPressure = 0.0, worstVelocity = 0.0;
  for (int k = 0; k < 100; ++k) {
    monolithic.step(0.01);
    partitioned.step(0.01, view(monolithic.state().area));
    worstPressure = std::max(
        worstPressure,
        (partitioned.state().pressure - monolithic.state().pressure).lpNorm<Eigen::Infinity>());
    worstVelocity = std::max(
        worstVelocity,
        (partitioned.state().velocity - monolithic.state().velocity).lpNorm<Eigen::Infinity>());
  }
  CHECK(worstPressure < 1e-10); // [Pa]; pressures reach 200 Pa
  CHECK(worstVelocity < 1e-10);
}

TEST_CASE("under-relaxed coupling iterations converge to the monolithic solution",
          "[partitioned]") {
  // Measured for this discretization: ω = 0.05 converges, 0.06 and above do not; 0.04 needs
  // about 300 iterations to a residual of 1e-10 (and ω = 0.01 about 300 to 1e-5).
  const Tube1dSettings settings;
  const systole::tube::TubeLaw law(settings.wall);
  MonolithicTube1d monolithic(settings);
  Tube1d fluid(settings);
  Eigen::VectorXd a = fluid.state().area;
  for (int window = 0; window < 2; ++window) {
    monolithic.step(0.01);
    const FlowState start = fluid.state();
    int iterations = 0;
    double residual = 1.0;
    while (residual > 1e-10 && iterations < 1000) {
      residual = relaxedIteration(fluid, start, law, 0.04, a);
      ++iterations;
    }
    INFO("window " << window << ": " << iterations << " iterations");
    CHECK(residual <= 1e-10);
    CHECK(iterations > 100); // the benchmark's hallmark: plain relaxation is slow
    const double scale = monolithic.state().pressure.lpNorm<Eigen::Infinity>();
    CHECK((fluid.state().pressure - monolithic.state().pressure).lpNorm<Eigen::Infinity>() <
          1e-6 * scale);
  }
}

TEST_CASE("plain Gauss-Seidel coupling iterations diverge", "[partitioned]") {
  const Tube1dSettings settings;
  const systole::tube::TubeLaw law(settings.wall);
  Tube1d fluid(settings);
  const FlowState start = fluid.state();
  Eigen::VectorXd a = start.area;
  const double first = relaxedIteration(fluid, start, law, 1.0, a);
  double second = 0.0;
  try {
    second = relaxedIteration(fluid, start, law, 1.0, a);
  } catch (const systole::DataError&) {
    // The fluid cannot even solve for the area it was handed.
    second = std::numeric_limits<double>::infinity();
  }
  CHECK(second > 10.0 * first);
}

TEST_CASE("a checkpoint restores the fluid exactly", "[partitioned]") {
  const Tube1dSettings settings;
  Tube1d fluid(settings);
  std::vector<double> area(fluid.vertexCount(), 1.01);
  fluid.step(0.01, area);
  const FlowState checkpoint = fluid.state();
  fluid.step(0.01, area);
  const Eigen::VectorXd first = fluid.state().pressure;
  fluid.setState(checkpoint);
  area[3] = 1.02; // an iteration that went elsewhere, then the restore
  fluid.step(0.01, area);
  fluid.setState(checkpoint);
  area[3] = 1.01;
  fluid.step(0.01, area);
  CHECK(fluid.state().pressure == first); // bitwise
  CHECK(fluid.state().time == Approx(0.02));
}

TEST_CASE("the partitioned fluid rejects unusable areas", "[partitioned]") {
  Tube1d fluid{Tube1dSettings{}};
  std::vector<double> area(fluid.vertexCount(), 1.0);
  area[7] = -0.5;
  CHECK_THROWS_WITH(fluid.step(0.01, area), Catch::Contains("vertex 7"));
  area.resize(10, 1.0);
  CHECK_THROWS_AS(fluid.step(0.01, area), systole::DataError);
  CHECK(fluid.state().time == 0.0); // untouched
}
