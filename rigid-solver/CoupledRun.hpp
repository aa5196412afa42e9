#pragma once
// The coupled run of systole-rigid: the bodies' surfaces registered with the coupler, the fluid
// load read at every step, the rigid displacement of every vertex written back; the loop is the
// solvers' one (common/runtime/CoupledRun.hpp).
#include "common/runtime/SolverMain.hpp"
#include "rigid-solver/model/RigidSettings.hpp"

#include <string>

namespace systole::rigid {

/// Runs participant run.args.participant to the end of the coupling, writing the trajectories
/// into `outputDirectory`. Pre: missingSurfaceProblem(settings) is empty. Throws whatever
/// systole::Participant throws.
void runCoupled(const runtime::SolverRun& run, const RigidSettings& settings,
                const std::string& outputDirectory);

/// ConfigError text unless some body has a `shape` (a coupled run needs a surface).
std::string missingSurfaceProblem(const RigidSettings& settings);

} // namespace systole::rigid
