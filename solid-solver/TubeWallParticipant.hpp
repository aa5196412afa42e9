#pragma once
// Model tube-wall-1d of systole-solid: the tube wall of the 1D elastic-tube benchmark. Reads
// Pressure, writes CrossSectionLength (the cross-section area a(p) of the tube law, despite the
// preCICE-inherited name). The wall's vertices are (x_i, r0, 0) listed outlet first: the fluid
// lists the same x in the opposite order, so the coupler's mapping has real work to do.
#include "common/runtime/SolverMain.hpp"
#include "solid-solver/model/TubeWall1d.hpp"

namespace systole::solid {

void runTubeWallCoupled(const runtime::SolverRun& run, const TubeWall1dSettings& settings);

} // namespace systole::solid
