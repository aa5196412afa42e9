#include "solid-solver/fe/Newton.hpp"

#include "common/Error.hpp"
#include "common/Log.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace systole::solid {

NewtonResult solveNewton(const ResidualFunction& evaluate, Eigen::VectorXd& u,
                         fem::SparseMatrix& K, fem::LinearSolver& solver,
                         const NewtonSettings& settings, double loadNorm, bool& factored) {
  NewtonResult result;
  auto factor = [&] {
    factored = false;
    solver.setOperator(K);
    factored = true;
    ++result.factorizations;
  };
  Eigen::VectorXd R, du, trial, trialR;
  double scale = evaluate(u, R, factored ? nullptr : &K);
  if (!factored) factor();
  double norm = R.norm();
  double reference = std::max({loadNorm, norm, scale, 1e-300});
  result.residuals.push_back(norm);
  result.reference = reference;
  result.residual = norm;
  // A start at the solution (a repeated coupling window with an unchanged load): the error
  // estimate alone decides, without an iteration's line search and residual.
  if (norm <= settings.residualTolerance * reference) {
    solver.solve(-R, du);
    if (du.norm() <= settings.incrementTolerance * std::max(u.norm(), 1e-300)) {
      u += du;
      result.converged = true;
      return result;
    }
  }
  for (int iteration = 1; iteration <= settings.maxIterations; ++iteration) {
    solver.solve(-R, du);
    // Line search on the energy along du (the system is conservative but for follower loads):
    // s(α) = du · R(u + α du) is the slope of the energy, s(0) < 0. Accept α when the slope has
    // not turned strongly positive (|s| ≤ 0.8 |s0| or still downhill); otherwise take the secant
    // root of s between 0 and α. A step that inverts an element is halved.
    const double s0 = du.dot(R);
    double step = 1.0;
    bool accepted = false;
    for (int cut = 0; cut <= settings.maxLineSearch; ++cut) {
      trial = u + step * du;
      try {
        scale = evaluate(trial, trialR, nullptr);
      } catch (const DataError&) { // e.g. an element turned inside out by a too long step
        step *= 0.5;
        continue;
      }
      const double s = du.dot(trialR);
      if (s <= 0.8 * std::abs(s0) || cut == settings.maxLineSearch) {
        accepted = true;
        break;
      }
      step = std::clamp(step * s0 / (s0 - s), 0.1 * step, 0.9 * step);
    }
    if (!accepted) throw DataError("newton: every line-search step inverts an element");
    u.swap(trial);
    R.swap(trialR);
    reference = std::max(reference, scale);
    result.reference = reference;
    const double previous = norm, increment = step * du.norm();
    norm = R.norm();
    result.iterations = iteration;
    result.residual = norm;
    result.residuals.push_back(norm);
    log::debug("newton ", iteration, " |R| ", norm, " (reference ", reference, ") |du| ", increment,
               " step ", step);
    const double size = std::max(u.norm(), 1e-300);
    if (norm <= settings.residualTolerance * reference) {
      solver.solve(-R, du); // this iterate's error estimate
      if (du.norm() <= settings.incrementTolerance * size) {
        u += du;
        result.converged = true;
        return result;
      }
    }
    // Round-off floor: an increment at machine precision cannot reduce ‖R‖ further (the residual
    // sums element forces far larger than the load), and a linear problem is solved in one step.
    if (norm <= 1e-14 * reference || increment <= 1e-13 * size) {
      result.converged = true;
      return result;
    }
    if (norm > settings.tangentReuse * previous) {
      evaluate(u, R, &K); // the tangent at the accepted point (R is the same)
      factor();
    }
  }
  std::ostringstream message;
  message << "newton: no convergence in " << settings.maxIterations << " iterations (|R| = " << norm
          << ", reference " << reference << "); reduce the load or time step, or raise max-iterations";
  throw DataError(message.str());
}

} // namespace systole::solid
