#include "solid-solver/fe/Newton.hpp"

#include "common/Error.hpp"
#include "common/Log.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace systole::solid {

NewtonResult solveNewton(const ResidualFunction& evaluate, Eigen::VectorXd& u,
                         fem::SparseMatrix& K, fem::LinearSolver& solver,
                         const NewtonSettings& settings, double loadNorm) {
  Eigen::VectorXd R, du, trialR;
  evaluate(u, R, &K);
  double norm = R.norm();
  const double reference = std::max({loadNorm, norm, 1e-300});
  NewtonResult result;
  result.residuals.push_back(norm);
  for (int iteration = 1; iteration <= settings.maxIterations; ++iteration) {
    solver.setOperator(K);
    solver.solve(-R, du);
    // Line search on the energy along du (the system is conservative but for follower loads):
    // s(α) = du · R(u + α du) is the slope of the energy, s(0) < 0. Accept α when the slope has
    // not turned strongly positive (|s| ≤ 0.8 |s0| or still downhill); otherwise take the secant
    // root of s between 0 and α. A step that inverts an element is halved.
    // The full step is nearly always taken: its trial also assembles the tangent, so an
    // accepted full step needs no second assembly at the new u.
    const double s0 = du.dot(R);
    double step = 1.0;
    Eigen::VectorXd trial;
    bool accepted = false, tangentAtTrial = false;
    for (int cut = 0; cut <= settings.maxLineSearch; ++cut) {
      trial = u + step * du;
      try {
        tangentAtTrial = cut == 0;
        evaluate(trial, trialR, tangentAtTrial ? &K : nullptr);
      } catch (const DataError&) { // e.g. an element turned inside out by a too long step
        tangentAtTrial = false;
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
    u = trial;
    const double increment = step * du.norm();
    if (tangentAtTrial) R = trialR;
    else evaluate(u, R, &K);
    norm = R.norm();
    result.iterations = iteration;
    result.residual = norm;
    result.residuals.push_back(norm);
    log::debug("newton ", iteration, " |R| ", norm, " |du| ", increment, " step ", step);
    if (norm <= settings.residualTolerance * reference &&
        increment <= settings.incrementTolerance * std::max(u.norm(), 1e-300)) {
      result.converged = true;
      return result;
    }
    // Round-off floor: an increment at machine precision cannot reduce ‖R‖ further (the residual
    // sums element forces far larger than the load), and a linear problem is solved in one step.
    if (norm <= 1e-14 * reference || increment <= 1e-13 * std::max(u.norm(), 1e-300)) {
      result.converged = true;
      return result;
    }
  }
  std::ostringstream message;
  message << "newton: no convergence in " << settings.maxIterations << " iterations (|R| = " << norm
          << ", reference " << reference << "); reduce the load or time step, or raise max-iterations";
  throw DataError(message.str());
}

} // namespace systole::solid
