#pragma once
// Newton's method: the one loop of every nonlinear solve (the tube-1d models, solid-fe's
// TimeIntegrator, the Navier–Stokes steps), with what differs between them as the steps of a
// NewtonIteration:
//   start      residual and tangent at the first iterate;
//   direction  the update δ from the tangent held (J δ = −R, a linear solve);
//   advance    the step along δ: x ← x + δ, or damped, or line-searched;
//   converged  the stop test after the step (update, residual, a predicted error, ...);
//   prepare    residual and tangent for the next iteration, or a kept tangent (tangent reuse);
//   fail       the solver's own error when the test is not passed in the iterations allowed.
// Header-only: the tube models link neither PETSc nor common/fem.
#include <Eigen/Dense>

namespace systole {

class NewtonIteration {
public:
  virtual ~NewtonIteration() = default;

  /// Iterates x in place, at most `maxIterations` (>= 1) times. Returns the iterations taken
  /// (0 when the start already passes startConverged). Throws what the steps throw.
  int solve(Eigen::VectorXd& x, int maxIterations) {
    start(x);
    if (startConverged(x)) return 0;
    Eigen::VectorXd dx;
    for (int iteration = 1;; ++iteration) {
      direction(iteration, x, dx);
      advance(iteration, x, dx);
      if (converged(iteration, x, dx)) return iteration;
      if (iteration >= maxIterations) fail(iteration);
      prepare(iteration, x);
    }
  }

protected:
  virtual void start(const Eigen::VectorXd& x) = 0;
  /// Whether the start is the answer already (it may correct x); by default not tested.
  virtual bool startConverged(Eigen::VectorXd& /*x*/) { return false; }
  virtual void direction(int iteration, const Eigen::VectorXd& x, Eigen::VectorXd& dx) = 0;
  virtual void advance(int /*iteration*/, Eigen::VectorXd& x, const Eigen::VectorXd& dx) { x += dx; }
  /// After the step of `iteration`; it may correct x (e.g. by the error estimate it computed).
  virtual bool converged(int iteration, Eigen::VectorXd& x, const Eigen::VectorXd& dx) = 0;
  /// Before iteration `iteration` + 1.
  virtual void prepare(int iteration, const Eigen::VectorXd& x) = 0;
  /// Not converged in `iteration` iterations: throws.
  [[noreturn]] virtual void fail(int iteration) = 0;
};

/// The update test max|δ| <= tolerance · (1 + max|x|): relative for large entries (pressures),
/// absolute near zero.
inline bool smallUpdate(const Eigen::VectorXd& dx, const Eigen::VectorXd& x, double tolerance) {
  return dx.lpNorm<Eigen::Infinity>() <= tolerance * (1.0 + x.lpNorm<Eigen::Infinity>());
}

} // namespace systole
