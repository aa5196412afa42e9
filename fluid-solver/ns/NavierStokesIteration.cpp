// NavierStokesSolver: the nonlinear iteration of a time level — Newton or Picard, or the single
// linear solve of a semi-implicit or Stokes step — as the steps of the common Newton loop
// (common/Newton.hpp), with the fluid's policies: the Krylov start of a semi-implicit step, the
// lagged LU's tolerance inside Newton, the residual of a linear step by linearity, and a stop
// test on update, residual or predicted error.
#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include "fluid-solver/ns/BlockMatrix.hpp"

#include "common/Error.hpp"
#include "common/Newton.hpp"
#include "common/fem/LinearSolver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace systole::fluid::ns {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

class NavierStokesSolver::StepIteration : public NewtonIteration {
public:
  StepIteration(NavierStokesSolver& solver, const TimeLevel& level)
      : s_(solver), level_(level), fixed_(solver.dirichletValues(level)),
        // Semi-implicit steps are linear (the convecting velocity is given); a steady solve has
        // no earlier levels to extrapolate from and iterates as Picard.
        linear_(solver.settings_.model == FlowModel::Stokes || level.advecting.size() > 0),
        // A linear step's residual after the solve is R(x) + K δ exactly: kept from the raw
        // (before boundary rows) residual and matrix instead of assembling again (one rank: over
        // several the matrix is partial).
        byLinearity_(linear_ && solver.ranks_ == 1),
        lagged_(solver.linearSolver_ && solver.settings_.linear.kind == LinearSolverKind::LaggedLu),
        // Newton with a direct or lagged LU knows how well each linear solve went (converged()).
        predict_(!linear_ && solver.settings_.linearization == Linearization::Newton &&
                 solver.linearSolver_ &&
                 (solver.settings_.linear.kind == LinearSolverKind::Direct ||
                  solver.settings_.linear.kind == LinearSolverKind::LaggedLu)) {}

  StepReport report;
  Eigen::VectorXd raw; ///< the residual without boundary rows (for the wall forces)

private:
  void start(const Eigen::VectorXd& x) override {
    const auto mark = std::chrono::steady_clock::now();
    s_.assemble(level_, x, residual_, true);
    report.assemblySeconds += secondsSince(mark);
    if (byLinearity_) {
      raw = residual_;
      // The blocked matrix keeps only its Dirichlet rows' raw values (applyDirichlet).
      if (!s_.blocks_) s_.rawMatrix_ = *s_.jacobian_;
    }
    s_.applyDirichlet(fixed_, x, residual_, true);
    initialResidual_ = residual_.lpNorm<Eigen::Infinity>();
  }

  void direction(int iteration, const Eigen::VectorXd& x, Eigen::VectorXd& update) override {
    const Eigen::VectorXd guess = krylovGuess(x);
    // Lagged LU inside Newton: loose at first (Newton corrects it), tighter later, where what a
    // solve leaves decides whether the stop test can end the iteration.
    if (lagged_)
      s_.linearSolver_->setRelativeTolerance(linear_          ? 0.0
                                             : iteration == 1 ? s_.settings_.linear.newtonTolerance
                                                              : 1e-1 * s_.settings_.linear.newtonTolerance);
    // Later Newton iterations of a step change the matrix little: the field split keeps the
    // first iteration's preconditioner (its setup is a large share of a 3D solve).
    report.linearIterations +=
        s_.linearSolve(-residual_, update, iteration > 1, guess.size() > 0 ? &guess : nullptr);
    if (s_.linearSolver_) {
      const auto& timing = s_.linearSolver_->lastTiming();
      report.matrixSeconds += timing.matrix;
      report.preconditionerSeconds += timing.preconditioner;
      report.krylovSeconds += timing.krylov;
    }
  }

  bool converged(int iteration, Eigen::VectorXd& x, const Eigen::VectorXd& update) override {
    report.nonlinearIterations = iteration;
    if (byLinearity_) {
      addLinearChange(update);
      return true;
    }
    // The residual without boundary rows is kept for the wall forces; with them, for convergence.
    const auto mark = std::chrono::steady_clock::now();
    s_.assemble(level_, x, raw, false);
    report.assemblySeconds += secondsSince(mark);
    residual_ = raw;
    s_.applyDirichlet(fixed_, x, residual_, false);
    const int velocities = s_.dim_ * s_.space_.nodeCount(), pressures = s_.mesh_.vertexCount();
    const double du = update.head(velocities).lpNorm<Eigen::Infinity>();
    const double dp = update.tail(pressures).lpNorm<Eigen::Infinity>();
    const double u = x.head(velocities).lpNorm<Eigen::Infinity>();
    const double p = x.tail(pressures).lpNorm<Eigen::Infinity>();
    const double tol = s_.settings_.nonlinearTolerance;
    // The pressure is measured against the dynamic pressure too: in a uniform flow it is zero up
    // to roundoff, and roundoff must not count as an unconverged update.
    const double pressureScale = std::max(p, s_.settings_.density * u * u);
    const bool updateSmall = du <= tol * std::max(u, 1e-300) && dp <= tol * std::max(pressureScale, 1e-300);
    const bool residualSmall = residual_.lpNorm<Eigen::Infinity>() <= tol * initialResidual_;
    const bool predicted = predictedConverged(iteration, du, dp, tol * u, tol * pressureScale);
    lastDu_ = du;
    lastDp_ = dp;
    if (linear_ || updateSmall || residualSmall || predicted || (du == 0 && dp == 0)) return true;
    if (!std::isfinite(du)) fail(iteration);
    return false;
  }

  void prepare(int, const Eigen::VectorXd& x) override {
    const auto mark = std::chrono::steady_clock::now();
    s_.assemble(level_, x, residual_, true);
    report.assemblySeconds += secondsSince(mark);
    s_.applyDirichlet(fixed_, x, residual_, true);
  }

  [[noreturn]] void fail(int iteration) override {
    throw DataError("fluid step " + std::to_string(s_.state_.step + 1) + " (t = " +
                    std::to_string(level_.time) + " s): nonlinear iteration did not converge in " +
                    std::to_string(iteration) +
                    " iterations (velocity update " + std::to_string(lastDu_) +
                    "); reduce the time step or raise max-nonlinear-iterations");
  }

  // A semi-implicit step starts its Krylov solve from the extrapolated state (the convecting
  // velocity and the pressure trend) instead of the last one: the same tolerance, relative to
  // the right-hand side, is then reached in 6–8 % fewer ILU iterations (bench/fluid: 29.9 →
  // 28.3 per step at 35 000 tets). Empty: start from zero.
  Eigen::VectorXd krylovGuess(const Eigen::VectorXd& x) const {
    Eigen::VectorXd guess;
    if (!linear_ || level_.advecting.size() == 0 || !s_.linearSolver_) return guess;
    guess.resize(x.size());
    const int nodes = s_.space_.nodeCount(), pressures = s_.mesh_.vertexCount();
    for (int i = 0; i < s_.dim_; ++i)
      for (int a = 0; a < nodes; ++a) guess[i * nodes + a] = level_.advecting(i, a) - x[i * nodes + a];
    guess.tail(pressures) = level_.pressureGuess - x.tail(pressures);
    for (int row = 0; row < s_.unknownCount(); ++row)
      if (!std::isnan(fixed_[row])) guess[row] = fixed_[row] - x[row]; // the identity rows
    return guess;
  }

  // The update measures the last iterate's error, not this one's: Newton's next update is about
  // θ² times this one (θ the last contraction) plus what the linear solve left. When that, with a
  // margin of 10, is within the tolerance, the iteration that would only show it is skipped (on
  // the flap's coupling iterations: 1e-13 updates after 1e-9 ones).
  bool predictedConverged(int iteration, double du, double dp, double velocityBound,
                          double pressureBound) const {
    if (!predict_ || iteration <= 1 || !(lastDu_ > 0) || !(lastDp_ > 0)) return false;
    const double thetaU = du / lastDu_, thetaP = dp / lastDp_;
    const double left = s_.linearSolver_->lastResidualRatio();
    return thetaU < 0.1 && thetaP < 0.1 && 10 * (thetaU * thetaU + left) * du <= velocityBound &&
           10 * (thetaP * thetaP + left) * dp <= pressureBound;
  }

  // raw += K δ with the raw (before boundary rows) matrix.
  void addLinearChange(const Eigen::VectorXd& update) {
    Eigen::VectorXd product;
    if (s_.blocks_) {
      s_.blocks_->multiply(update, product);
      const double* row = s_.rawRows_.data();
      for (const int r : s_.fixedRows_) product[r] = s_.blocks_->savedRowProduct(r, row, update);
    } else {
      s_.rawMatrix_->multiply(update, product);
    }
    raw += product;
  }

  NavierStokesSolver& s_;
  const TimeLevel& level_;
  const Eigen::VectorXd fixed_; // Dirichlet values per unknown (NaN where free)
  const bool linear_, byLinearity_, lagged_, predict_;
  Eigen::VectorXd residual_; // with the boundary rows
  double initialResidual_ = 0.0;
  double lastDu_ = 0.0, lastDp_ = 0.0; // the last iteration's updates
};

StepReport NavierStokesSolver::solve(const TimeLevel& level) {
  const auto start = std::chrono::steady_clock::now();
  Eigen::VectorXd x = level.guess.size() > 0 ? level.guess : packState();
  const int factorizations = linearSolver_ ? linearSolver_->factorizations() : 0;
  StepIteration iteration(*this, level);
  iteration.solve(x, settings_.maxNonlinearIterations);
  unpackState(x);
  lastResidual_ = std::move(iteration.raw);
  StepReport report = iteration.report;
  if (linearSolver_) report.factorizations = linearSolver_->factorizations() - factorizations;
  report.seconds = secondsSince(start);
  return report;
}

int NavierStokesSolver::linearSolve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x,
                                    bool reusePreconditioner, const Eigen::VectorXd* guess) {
  if (linearSolver_) {
    // ILU is also kept across steps: a step's matrix differs from the last by the change of the
    // convecting velocity and of the mesh, and the old factorization stays a good preconditioner
    // until the Krylov count grows by half over the count right after it was built.
    const bool lagged = settings_.linear.kind == LinearSolverKind::Ilu && setupIterations_ > 0 &&
                        lastIterations_ <= 1.5 * setupIterations_ + 2;
    const bool reuse = reusePreconditioner || lagged;
    lastIterations_ = blocks_ ? linearSolver_->solve(*blocks_, rhs, x, reuse, guess)
                              : linearSolver_->solve(*jacobian_, rhs, x, reuse, guess);
    if (!reuse) setupIterations_ = lastIterations_;
    return lastIterations_;
  }
  distributedSolver_->setOperator(*jacobian_);
  distributedSolver_->solve(rhs, x);
  return std::max(1, distributedSolver_->lastIterations());
}

} // namespace systole::fluid::ns
