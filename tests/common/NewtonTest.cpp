// The Newton loop of common/Newton.hpp on x² = 2 (one unknown): the order of its steps, the
// iterations it counts, a start that is already the answer, and the limit on iterations.
#include "common/Newton.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace {

class SquareRoot : public systole::NewtonIteration {
public:
  std::string trace; // s(tart) d(irection) a(dvance) c(onverged) p(repare)
  bool startIsAnswer = false;

private:
  void start(const Eigen::VectorXd& x) override {
    trace += "s";
    tangent_ = 2 * x[0];
  }
  bool startConverged(Eigen::VectorXd&) override { return startIsAnswer; }
  void direction(int, const Eigen::VectorXd& x, Eigen::VectorXd& dx) override {
    trace += "d";
    dx = Eigen::VectorXd::Constant(1, -(x[0] * x[0] - 2) / tangent_);
  }
  void advance(int, Eigen::VectorXd& x, const Eigen::VectorXd& dx) override {
    trace += "a";
    x += dx;
  }
  bool converged(int, Eigen::VectorXd& x, const Eigen::VectorXd& dx) override {
    trace += "c";
    return systole::smallUpdate(dx, x, 1e-12);
  }
  void prepare(int, const Eigen::VectorXd& x) override {
    trace += "p";
    tangent_ = 2 * x[0];
  }
  [[noreturn]] void fail(int iteration) override {
    throw std::runtime_error("no convergence in " + std::to_string(iteration));
  }
  double tangent_ = 0;
};

} // namespace

TEST_CASE("the Newton loop converges quadratically and counts its iterations") {
  SquareRoot newton;
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 1.0);
  // 1 → 1.5 → 1.41667 → 1.414216 → 1.41421356237469 → the last update (1.6e-12) below 1e-12·2.4.
  CHECK(newton.solve(x, 30) == 5);
  CHECK(x[0] == Approx(std::sqrt(2.0)).epsilon(1e-15));
  CHECK(newton.trace == "sdacpdacpdacpdacpdac");
}

TEST_CASE("the Newton loop returns 0 for a start that passes, and fails after the limit") {
  SquareRoot atAnswer;
  atAnswer.startIsAnswer = true;
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 1.0);
  CHECK(atAnswer.solve(x, 30) == 0);
  CHECK(atAnswer.trace == "s");
  SquareRoot limited;
  CHECK_THROWS_WITH(limited.solve(x, 2), "no convergence in 2");
  CHECK(limited.trace == "sdacpdac");
}
