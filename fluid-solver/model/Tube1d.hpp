#pragma once
// Model `tube-1d` in partitioned mode: the fluid of the elastic tube, given the wall's area at the
// new time level, solves TubeFlowEquations for velocity and pressure (one Newton solve per step).
#include "TubeModel.hpp"

#include <span>
#include <vector>

namespace systole::fluid {

class Tube1d : public TubeModel {
public:
  /// Starts from the rest state: v = inlet mean, p = p0, a = a0, t = 0.
  explicit Tube1d(const Tube1dSettings& settings, NewtonOptions newton = {});
  /// Starts from `initial` (N+1 values each); the outlet holds the incoming invariant of its
  /// outlet values.
  Tube1d(const Tube1dSettings& settings, FlowState initial, NewtonOptions newton = {});

  /// x_i = i L / N for i = 0..N [m].
  std::vector<double> vertexPositions() const;

  /// Advances from state().time by dt with the wall area `area` (N+1 values, a_i at x_i) at the
  /// new time level. Postcondition: state() is the new level (area stored as given). Returns the
  /// Newton iterations. Throws DataError for a non-positive or non-finite area or a failed solve;
  /// the state is unchanged then.
  int step(double dt, std::span<const double> area);
};

} // namespace systole::fluid
