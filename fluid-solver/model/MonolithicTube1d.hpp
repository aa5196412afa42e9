#pragma once
// The monolithic reference of the 1D elastic tube: the very equations of the partitioned fluid
// (TubeFlowEquations) with the wall's tube law a_i = a(p_i) substituted, solved for (v, p) by one
// Newton solve per time step. A converged partitioned run with the same step (one fluid step per
// coupling window, window = dt) solves the same algebraic system each window, so it must agree
// with this reference to the coupling tolerance; that is what the integration tests check.
#include "TubeModel.hpp"

#include <vector>

namespace systole::fluid {

class MonolithicTube1d : public TubeModel {
public:
  /// Starts from the rest state (restState()): v = inlet mean, p = p0, a = a0, t = 0.
  explicit MonolithicTube1d(const Tube1dSettings& settings, NewtonOptions newton = {});
  /// Starts from `initial`; its area is replaced by a(p) so the state is on the tube law. The
  /// outlet holds the incoming invariant of the initial outlet values.
  MonolithicTube1d(const Tube1dSettings& settings, FlowState initial, NewtonOptions newton = {});

  /// Advances by dt > 0. Postcondition: state() is the new level with area = a(pressure). Returns
  /// the Newton iterations. Throws DataError when Newton fails or a pressure leaves the tube
  /// law's range; the state is unchanged then.
  int step(double dt);
};

/// Vertex values after one step, for comparisons with coupled runs.
struct TubeSnapshot {
  double time = 0.0;            ///< t after the step [s]
  std::vector<double> velocity; ///< v_i [m/s] at x_i = i L / N, i = 0..N (inlet first)
  std::vector<double> pressure; ///< p_i [Pa], same vertices
  std::vector<double> area;     ///< a_i = a(p_i) [m²], same vertices
  int newtonIterations = 0;     ///< Newton iterations of this step
};

/// Runs `steps` monolithic steps of size dt from the rest state of `settings` and returns one
/// snapshot per step (the initial state is not included): result[k].time = (k + 1) dt.
/// Throws DataError as MonolithicTube1d::step. Pre: dt > 0, steps >= 0.
std::vector<TubeSnapshot> runMonolithic(const Tube1dSettings& settings, double dt, int steps);

} // namespace systole::fluid
