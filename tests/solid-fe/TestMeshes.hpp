#pragma once
// Meshes the solid tests generate in-process with the gmsh API (no mesh files in the tree).
#include "common/fem/CellType.hpp"
#include "common/fem/Mesh.hpp"

namespace systole::solid::test {

/// The unit square (dim 2) or cube (dim 3) meshed with cells of `type`, mesh size h.
/// Triangles/tetrahedra are unstructured; quads from recombination; hexahedra transfinite with
/// interior nodes then moved randomly by up to 0.15 h (so no cell is affine). Groups: "body",
/// "left" (x = 0), "right" (x = 1), "bottom" (y = 0).
fem::Mesh unitBox(fem::CellType type, double h);

} // namespace systole::solid::test
