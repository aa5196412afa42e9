#include "Tube1d.hpp"

#include "common/Error.hpp"

#include <cassert>
#include <cmath>
#include <sstream>

namespace systole::fluid {

Tube1d::Tube1d(const Tube1dSettings& settings, NewtonOptions newton)
    : Tube1d(settings, restState(settings), newton) {}

Tube1d::Tube1d(const Tube1dSettings& settings, FlowState initial, NewtonOptions newton)
    : TubeModel(settings, std::move(initial), newton) {
  assert(state_.area.size() == vertexCount());
}

std::vector<double> Tube1d::vertexPositions() const {
  std::vector<double> x(vertexCount());
  const auto& s = equations_.settings();
  for (int i = 0; i < vertexCount(); ++i) x[i] = s.length * i / s.cells;
  return x;
}

int Tube1d::step(double dt, std::span<const double> area) {
  assert(dt > 0.0);
  if (area.size() != static_cast<std::size_t>(vertexCount())) {
    throw DataError("tube-1d: got " + std::to_string(area.size()) + " area values, expected " +
                    std::to_string(vertexCount()) + " (one per vertex)");
  }
  for (std::size_t i = 0; i < area.size(); ++i) {
    if (!(std::isfinite(area[i]) && area[i] > 0.0)) {
      std::ostringstream message;
      message << "tube-1d: cross-section area " << area[i] << " at vertex " << i
              << " must be finite and positive";
      throw DataError(message.str());
    }
  }
  const Eigen::VectorXd a = Eigen::Map<const Eigen::VectorXd>(area.data(), vertexCount());
  Eigen::VectorXd u = equations_.pack(state_);
  const int iterations = solveNewton(
      [&](const Eigen::VectorXd& x, Eigen::VectorXd& residual,
          Eigen::SparseMatrix<double>& jacobian) {
        equations_.evaluatePartitioned(state_, dt, x, a, residual, &jacobian);
      },
      u, newton_, "tube-1d at t = " + std::to_string(state_.time + dt));
  equations_.unpack(u, state_);
  state_.area = a;
  state_.time += dt;
  return iterations;
}

} // namespace systole::fluid
