#pragma once
// The pipe case for OpenFOAM's pimpleFoam (v1912, Debian package `openfoam`): dictionaries with
// the same Δt, viscosity, boundary conditions and solver tolerances as systole's run.
#include <string>

namespace systole::bench {

struct PipeCase {
  double dt = 0.01;
  int steps = 10;
  double kinematicViscosity = 0.004; ///< [m²/s]
  double inletVelocity = 1.0;        ///< uniform [m/s]
  double tolerance = 1e-8;           ///< absolute linear tolerance per solve
};

/// Writes system/, constant/ and 0/ under `dir` (the mesh comes from gmshToFoam).
void writeOpenFoamCase(const std::string& dir, const PipeCase& pipe);

} // namespace systole::bench
