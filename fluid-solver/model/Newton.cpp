#include "Newton.hpp"

#include "common/Error.hpp"
#include "common/Newton.hpp"

#include <Eigen/SparseLU>

#include <sstream>

namespace systole::fluid {
namespace {

// Full Newton: a new Jacobian and sparse LU every iteration, the update test to stop.
class TubeNewton : public NewtonIteration {
public:
  TubeNewton(const NewtonSystem& system, double tolerance, int maxIterations, const std::string& what)
      : system_(system), tolerance_(tolerance), maxIterations_(maxIterations), what_(what) {}

private:
  void start(const Eigen::VectorXd& u) override {
    residual_.resize(u.size());
    system_(u, residual_, jacobian_);
    // The interleaved unknowns already make the Jacobian banded; a fill-reducing column ordering
    // would only scatter the band (and doubles the cost, measured).
    lu_.analyzePattern(jacobian_);
    factorize(1);
  }
  void direction(int, const Eigen::VectorXd&, Eigen::VectorXd& step) override {
    step = lu_.solve(-residual_);
  }
  void advance(int iteration, Eigen::VectorXd& u, const Eigen::VectorXd& step) override {
    u += step;
    if (!u.allFinite())
      throw DataError(what_ + ": Newton iterate is not finite after iteration " + std::to_string(iteration) +
                      "; the time step is probably too large");
  }
  bool converged(int, Eigen::VectorXd& u, const Eigen::VectorXd& step) override {
    update_ = step.lpNorm<Eigen::Infinity>();
    return smallUpdate(step, u, tolerance_);
  }
  void prepare(int iteration, const Eigen::VectorXd& u) override {
    system_(u, residual_, jacobian_);
    factorize(iteration + 1);
  }
  [[noreturn]] void fail(int) override {
    std::ostringstream message;
    message << what_ << ": Newton did not converge in " << maxIterations_ << " iterations (last update "
            << update_ << ")";
    throw DataError(message.str());
  }

  void factorize(int iteration) {
    lu_.factorize(jacobian_);
    if (lu_.info() != Eigen::Success)
      throw DataError(what_ + ": singular Jacobian in Newton iteration " + std::to_string(iteration) + " (" +
                      lu_.lastErrorMessage() + ")");
  }

  const NewtonSystem& system_;
  double tolerance_;
  int maxIterations_;
  const std::string& what_;
  Eigen::VectorXd residual_;
  Eigen::SparseMatrix<double> jacobian_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::NaturalOrdering<int>> lu_;
  double update_ = 0.0;
};

} // namespace

int solveNewton(const NewtonSystem& system, Eigen::VectorXd& u, const NewtonOptions& options,
                const std::string& what) {
  TubeNewton newton(system, options.tolerance, options.maxIterations, what);
  return newton.solve(u, options.maxIterations);
}

} // namespace systole::fluid
