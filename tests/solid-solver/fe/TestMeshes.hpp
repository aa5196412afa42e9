#pragma once
// Meshes the solid tests generate in-process with the gmsh API (no mesh files in the tree).
#include "common/fem/CellType.hpp"
#include "common/fem/Mesh.hpp"

namespace systole::solid::test {

/// The unit square (dim 2) or cube (dim 3) meshed with cells of `type`, mesh size h.
/// Triangles/tetrahedra are unstructured; quads from recombination; hexahedra transfinite with
/// interior nodes then moved randomly by up to 0.15 h (so no cell is affine). Groups: "body",
/// "left" (x = 0), "right" (x = 1), "bottom" (y = 0), "boundary" (all of it).
fem::Mesh unitBox(fem::CellType type, double h);

/// The quarter annulus a ≤ r ≤ b, x, y ≥ 0 (2D), mesh size h, elements of `order` (triangles, or
/// quads by recombination). Groups: "wall", "inner" (r = a), "symmetry-x" (x = 0), "symmetry-y".
fem::Mesh quarterAnnulus(double a, double b, double h, int order, bool quads);

/// That quarter annulus extruded to a tube piece 0 ≤ z ≤ length in one layer of hexahedra:
/// Hex8 (order 1), Hex27 (order 2) or Hex20 (order 2, serendipity). Groups: "wall", "inner",
/// "symmetry-x", "symmetry-y", "end0" (z = 0), "end1" (z = length).
fem::Mesh quarterTube(double a, double b, double length, double h, int order, bool serendipity);

} // namespace systole::solid::test
