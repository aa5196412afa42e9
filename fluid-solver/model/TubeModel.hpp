#pragma once
// What the two solvers of model tube-1d share (Tube1d, partitioned; MonolithicTube1d, the
// reference): the flow equations, Newton's options and the state they advance by one Newton
// solve per step.
//
// Ownership: a model owns its state; state()/setState() copy it, which is the whole checkpoint.
#include "Newton.hpp"
#include "TubeFlowEquations.hpp"

namespace systole::fluid {

class TubeModel {
public:
  const TubeFlowEquations& equations() const { return equations_; }
  int vertexCount() const { return equations_.vertexCount(); }

  const FlowState& state() const { return state_; }
  /// Restores a state previously returned by state() (checkpoint). Pre: same vertex count.
  void setState(const FlowState& state);

protected:
  /// The outlet holds the incoming invariant of `initial`'s outlet values.
  TubeModel(const Tube1dSettings& settings, FlowState initial, NewtonOptions newton);
  ~TubeModel() = default;

  TubeFlowEquations equations_;
  NewtonOptions newton_;
  FlowState state_;
};

} // namespace systole::fluid
