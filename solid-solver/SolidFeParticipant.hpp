#pragma once
// Model solid-fe of systole-solid, coupled: its vertices are the nodes of the `interface` group
// (its faces too: edges in 2D, triangles and quads in 3D, normals out of the solid); it reads
// the interface's read data there and writes Displacement, and DisplacementDelta (the change
// since the window's start) when an exchange carries it. Implicit coupling checkpoints the full
// state (u, v, a, t). Every completed window adds a row to <output dir>/interface-load.csv: the
// total force of the coupled load as applied.
#include "common/runtime/SolverMain.hpp"
#include "solid-solver/fe/SolidFeSettings.hpp"

namespace systole::solid {

/// Pre: settings.interfaceGroup is set (SolidFeSettings::fromScene checks it for coupled runs).
void runSolidFeCoupled(const runtime::SolverRun& run, const SolidFeSettings& settings);

} // namespace systole::solid
