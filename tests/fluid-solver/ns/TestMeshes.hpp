#pragma once
// Meshes for the fluid tests, generated with the gmsh API at test time (no binary files in the
// repository). Each meshes in a freshly restarted gmsh session and returns the FluidMesh.
#include "fluid-solver/ns/FluidMesh.hpp"

namespace systole::fluid::ns::test {

/// Rectangle [0, length] × [0, height] with groups inlet (x = 0), outlet, bottom, top.
FluidMesh channel2d(double length, double height, double size);
/// Schäfer–Turek channel 2.2 × 0.41 with the cylinder r = 0.05 at (0.2, 0.2): groups inlet,
/// outlet, walls, cylinder. `far` is the element size away from the cylinder, `near` on it.
FluidMesh cylinderChannel(double far, double near);
/// Turek–Hron CFD geometry: channel 2.5 × 0.41, cylinder r = 0.05 at (0.2, 0.2) with the bar
/// 0.35 × 0.02 behind it (rigid here): groups inlet, outlet, walls, cylinder, bar.
FluidMesh turekHronChannel(double far, double near);
/// Pipe of radius R along z from 0 to length: groups inlet (z = 0), outlet, wall.
FluidMesh pipe3d(double radius, double length, double size);
/// Unit square or cube with every side in one group "wall".
FluidMesh box(int dim, double size);

} // namespace systole::fluid::ns::test
