#include "TubeModel.hpp"

#include <cassert>

namespace systole::fluid {

TubeModel::TubeModel(const Tube1dSettings& settings, FlowState initial, NewtonOptions newton)
    : equations_(settings, initial), newton_(newton), state_(std::move(initial)) {
  assert(state_.velocity.size() == vertexCount() && state_.pressure.size() == vertexCount());
}

void TubeModel::setState(const FlowState& state) {
  assert(state.velocity.size() == vertexCount());
  state_ = state;
}

} // namespace systole::fluid
