#include "common/Error.hpp"
#include "coupler/acceleration/AccelerationFactory.hpp"
#include "coupler/acceleration/ConstantRelaxation.hpp"

#include <catch2/catch.hpp>

#include <limits>

using systole::acceleration::ConstantRelaxation;

TEST_CASE("ConstantRelaxation: hand values", "[acceleration]") {
  ConstantRelaxation relaxation(0.25);
  Eigen::VectorXd input(3), output(3);
  input << 1.0, -2.0, 4.0;
  output << 5.0, 2.0, 4.0;
  // 0.25 * output + 0.75 * input
  const Eigen::VectorXd next = relaxation.next(input, output);
  REQUIRE(next.size() == 3);
  CHECK(next[0] == Approx(2.0));
  CHECK(next[1] == Approx(-1.0));
  CHECK(next[2] == Approx(4.0)); // a fixed point stays put
  CHECK(relaxation.name() == "constant");
  CHECK(relaxation.relaxation() == 0.25);

  ConstantRelaxation plain(1.0); // r = 1: plain fixed-point iteration
  CHECK(plain.next(input, output) == output);
}

TEST_CASE("ConstantRelaxation: converges on a linear contraction", "[acceleration]") {
  // H(x) = 3 - 2x has fixed point 1 and diverges without relaxation (|H'| = 2 > 1); with r = 0.5
  // the iteration matrix is 1 - r - 2r = -0.5: contraction.
  ConstantRelaxation relaxation(0.5);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 10.0);
  for (int k = 0; k < 60; ++k)
    x = relaxation.next(x, Eigen::VectorXd::Constant(1, 3.0 - 2.0 * x[0]));
  CHECK(x[0] == Approx(1.0).margin(1e-12));
}

TEST_CASE("ConstantRelaxation: factor out of range", "[acceleration]") {
  for (double r : {0.0, -0.5, 1.0000001, 2.0, std::numeric_limits<double>::quiet_NaN()}) {
    CHECK_THROWS_AS(ConstantRelaxation(r), systole::ConfigError);
    CHECK_THROWS_WITH(ConstantRelaxation(r), Catch::Matchers::Contains("use 0 < r <= 1"));
  }
  CHECK_NOTHROW(ConstantRelaxation(1e-6));
}

TEST_CASE("ConstantRelaxation: size mismatch", "[acceleration]") {
  ConstantRelaxation relaxation(0.5);
  CHECK_THROWS_AS(relaxation.next(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(4)),
                  systole::Error);
  CHECK_THROWS_WITH(relaxation.next(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(4)),
                    Catch::Matchers::Contains("input has 3 values but output has 4"));
}

TEST_CASE("AccelerationFactory: none, constant, invalid", "[acceleration]") {
  systole::config::AccelerationSettings settings;
  settings.method = systole::config::AccelerationMethod::None;
  CHECK(systole::acceleration::makeAcceleration(settings) == nullptr);

  settings.method = systole::config::AccelerationMethod::Constant;
  settings.relaxation = 0.3;
  auto acceleration = systole::acceleration::makeAcceleration(settings);
  REQUIRE(acceleration);
  CHECK(acceleration->name() == "constant");
  acceleration->windowConverged(); // no history: a no-op
  Eigen::VectorXd input = Eigen::VectorXd::Zero(2), output = Eigen::VectorXd::Constant(2, 10.0);
  CHECK(acceleration->next(input, output)[1] == Approx(3.0));

  settings.relaxation = 1.5;
  CHECK_THROWS_AS(systole::acceleration::makeAcceleration(settings), systole::ConfigError);
}
