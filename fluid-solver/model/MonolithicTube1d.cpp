#include "MonolithicTube1d.hpp"

#include "common/Error.hpp"

#include <cassert>
#include <sstream>

namespace systole::fluid {
namespace {
std::vector<double> toVector(const Eigen::VectorXd& values) {
  return {values.data(), values.data() + values.size()};
}
} // namespace

MonolithicTube1d::MonolithicTube1d(const Tube1dSettings& settings, NewtonOptions newton)
    : MonolithicTube1d(settings, restState(settings), newton) {}

MonolithicTube1d::MonolithicTube1d(const Tube1dSettings& settings, FlowState initial,
                                   NewtonOptions newton)
    : TubeModel(settings, std::move(initial), newton) {
  state_.area = equations_.lawArea(equations_.pack(state_));
}

int MonolithicTube1d::step(double dt) {
  assert(dt > 0.0);
  const std::string what = "monolithic tube-1d at t = " + std::to_string(state_.time + dt);
  Eigen::VectorXd u = equations_.pack(state_);
  const int iterations = solveNewton(
      [&](const Eigen::VectorXd& x, Eigen::VectorXd& residual,
          Eigen::SparseMatrix<double>& jacobian) {
        equations_.evaluateMonolithic(state_, dt, x, residual, &jacobian);
      },
      u, newton_, what);
  for (int i = 0; i < vertexCount(); ++i) {
    const double p = u[TubeFlowEquations::pressureIndex(i)];
    if (!equations_.tubeLaw().valid(p)) {
      std::ostringstream message;
      message << what << ": pressure " << p << " at vertex " << i
              << " is outside the tube law's range; reduce the time step";
      throw DataError(message.str());
    }
  }
  equations_.unpack(u, state_);
  state_.area = equations_.lawArea(u);
  state_.time += dt;
  return iterations;
}

std::vector<TubeSnapshot> runMonolithic(const Tube1dSettings& settings, double dt, int steps) {
  assert(dt > 0.0 && steps >= 0);
  MonolithicTube1d tube(settings);
  std::vector<TubeSnapshot> snapshots;
  snapshots.reserve(steps);
  for (int k = 0; k < steps; ++k) {
    const int iterations = tube.step(dt);
    const FlowState& s = tube.state();
    snapshots.push_back(
        {s.time, toVector(s.velocity), toVector(s.pressure), toVector(s.area), iterations});
  }
  return snapshots;
}

} // namespace systole::fluid
