#pragma once
// The navier-stokes and stokes models of systole-fluid: a coupled run through the adapter
// (Displacement read on the interface vertices, Pressure, Traction or Force written, the full
// flow and mesh state checkpointed for implicit schemes) and the standalone run with prescribed
// wall motion to the scene's time.end. Both loops are fluid-solver/ns/FluidRunLoops.hpp; this
// file reads the scene and performs every check either run makes of it (also with --check).
#include "common/runtime/SolverMain.hpp"

namespace systole::fluid {

/// Runs (or with --check only checks) participant run.args.participant, coupled or standalone
/// as the command line says. Throws ConfigError / Error.
void runNavierStokes(const runtime::SolverRun& run);

} // namespace systole::fluid
