#pragma once
// Model tube-1d of systole-fluid: the flow in the 1D elastic-tube benchmark as a coupled
// participant. Reads CrossSectionLength (the wall's cross-section area, name inherited from
// preCICE) on its mesh, solves the tube-1d fluid for the new time level and writes Pressure.
// Implicit coupling schemes repeat windows, so the flow state is checkpointed at each window
// start.
//
// Vertices are (x_i, 0, 0) on the tube axis, inlet first; the solid lists its vertices in the
// opposite order, so data always pass through the coupler's mapping.
#include "common/runtime/SolverMain.hpp"
#include "fluid-solver/model/Tube1dSettings.hpp"

namespace systole::fluid {

/// The coupled run of participant run.args.participant. Throws ConfigError / Error.
void runTube1dCoupled(const runtime::SolverRun& run, const Tube1dSettings& settings);

} // namespace systole::fluid
