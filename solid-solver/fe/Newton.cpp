#include "solid-solver/fe/Newton.hpp"

#include "common/Error.hpp"
#include "common/Log.hpp"
#include "common/Newton.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace systole::solid {
namespace {

// The steps of NewtonIteration with the policies of Newton.hpp: the residual test with an error
// estimate, the energy line search, the round-off floor and the kept tangent.
class SolidNewton : public NewtonIteration {
public:
  SolidNewton(const ResidualFunction& evaluate, fem::SparseMatrix& K, fem::LinearSolver& solver,
              const NewtonSettings& settings, double loadNorm, bool& factored)
      : evaluate_(evaluate), K_(K), solver_(solver), settings_(settings), loadNorm_(loadNorm),
        factored_(factored) {}

  NewtonResult result;

private:
  void start(const Eigen::VectorXd& u) override {
    const double scale = evaluate_(u, R_, factored_ ? nullptr : &K_);
    if (!factored_) factor();
    norm_ = R_.norm();
    reference_ = std::max({loadNorm_, norm_, scale, 1e-300});
    result.residuals.push_back(norm_);
    result.reference = reference_;
    result.residual = norm_;
  }

  // A start at the solution (a repeated coupling window with an unchanged load): the error
  // estimate alone decides, without an iteration's line search and residual.
  bool startConverged(Eigen::VectorXd& u) override { return estimateConverged(u); }

  void direction(int, const Eigen::VectorXd&, Eigen::VectorXd& du) override { solver_.solve(-R_, du); }

  void advance(int iteration, Eigen::VectorXd& u, const Eigen::VectorXd& du) override {
    const double scale = lineSearch(u, du);
    u.swap(trial_);
    R_.swap(trialR_);
    reference_ = std::max(reference_, scale);
    result.reference = reference_;
    previous_ = norm_;
    increment_ = step_ * du.norm();
    norm_ = R_.norm();
    result.iterations = iteration;
    result.residual = norm_;
    result.residuals.push_back(norm_);
    log::debug("newton ", iteration, " |R| ", norm_, " (reference ", reference_, ") |du| ", increment_,
               " step ", step_);
  }

  bool converged(int, Eigen::VectorXd& u, const Eigen::VectorXd&) override {
    if (estimateConverged(u)) return true;
    // Round-off floor: an increment at machine precision cannot reduce ‖R‖ further (the residual
    // sums element forces far larger than the load), and a linear problem is solved in one step.
    if (norm_ <= 1e-14 * reference_ || increment_ <= 1e-13 * std::max(u.norm(), 1e-300)) {
      result.converged = true;
      return true;
    }
    return false;
  }

  void prepare(int, const Eigen::VectorXd& u) override {
    if (norm_ > settings_.tangentReuse * previous_) {
      evaluate_(u, R_, &K_); // the tangent at the accepted point (R is the same)
      factor();
    }
  }

  [[noreturn]] void fail(int) override {
    std::ostringstream message;
    message << "newton: no convergence in " << settings_.maxIterations << " iterations (|R| = " << norm_
            << ", reference " << reference_ << "); reduce the load or time step, or raise max-iterations";
    throw DataError(message.str());
  }

  void factor() {
    factored_ = false;
    solver_.setOperator(K_);
    factored_ = true;
    ++result.factorizations;
  }

  // The residual test and, when it passes, this iterate's error estimate: the correction the
  // factored tangent gives for R (one back-substitution), applied when small enough.
  bool estimateConverged(Eigen::VectorXd& u) {
    if (norm_ > settings_.residualTolerance * reference_) return false;
    solver_.solve(-R_, estimate_);
    if (estimate_.norm() > settings_.incrementTolerance * std::max(u.norm(), 1e-300)) return false;
    u += estimate_;
    result.converged = true;
    return true;
  }

  // Line search on the energy along du (the system is conservative but for follower loads):
  // s(α) = du · R(u + α du) is the slope of the energy, s(0) < 0. Accept α when the slope has
  // not turned strongly positive (|s| ≤ 0.8 |s0| or still downhill); otherwise take the secant
  // root of s between 0 and α. A step that inverts an element is halved. Leaves the accepted
  // point in trial_, its residual in trialR_ and α in step_; returns its force scale.
  double lineSearch(const Eigen::VectorXd& u, const Eigen::VectorXd& du) {
    const double s0 = du.dot(R_);
    step_ = 1.0;
    for (int cut = 0; cut <= settings_.maxLineSearch; ++cut) {
      trial_ = u + step_ * du;
      double scale;
      try {
        scale = evaluate_(trial_, trialR_, nullptr);
      } catch (const DataError&) { // e.g. an element turned inside out by a too long step
        step_ *= 0.5;
        continue;
      }
      const double s = du.dot(trialR_);
      if (s <= 0.8 * std::abs(s0) || cut == settings_.maxLineSearch) return scale;
      step_ = std::clamp(step_ * s0 / (s0 - s), 0.1 * step_, 0.9 * step_);
    }
    throw DataError("newton: every line-search step inverts an element");
  }

  const ResidualFunction& evaluate_;
  fem::SparseMatrix& K_;
  fem::LinearSolver& solver_;
  const NewtonSettings& settings_;
  double loadNorm_;
  bool& factored_;
  Eigen::VectorXd R_, trial_, trialR_, estimate_;
  double norm_ = 0, previous_ = 0, reference_ = 0, increment_ = 0, step_ = 1.0;
};

} // namespace

NewtonResult solveNewton(const ResidualFunction& evaluate, Eigen::VectorXd& u,
                         fem::SparseMatrix& K, fem::LinearSolver& solver,
                         const NewtonSettings& settings, double loadNorm, bool& factored) {
  SolidNewton newton(evaluate, K, solver, settings, loadNorm, factored);
  newton.solve(u, settings.maxIterations);
  return newton.result;
}

} // namespace systole::solid
