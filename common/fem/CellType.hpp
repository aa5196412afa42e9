#pragma once
// The element shapes the finite-element code knows, with gmsh's numbering of them. Node order
// within a cell is always gmsh's (see https://gmsh.info/doc/texinfo/gmsh.html#Node-ordering).
#include <string>
#include <vector>

namespace systole::fem {

enum class CellType { Point1, Line2, Line3, Tri3, Tri6, Quad4, Quad8, Quad9, Tet4, Tet10, Hex8, Hex20, Hex27 };

enum class Shape { Point, Line, Triangle, Quadrilateral, Tetrahedron, Hexahedron };

/// gmsh element type number (1 = 2-node line, 2 = 3-node triangle, ...).
int gmshTypeOf(CellType type);
/// The CellType of a gmsh element type number; false when the type is not supported.
bool cellTypeFromGmsh(int gmshType, CellType& type);
std::string nameOf(CellType type);

int dimensionOf(CellType type);
int nodeCountOf(CellType type);
/// Nodes that are vertices of the shape (the first ones in gmsh order).
int cornerCountOf(CellType type);
/// Polynomial degree of the shape functions (1 linear, 2 quadratic).
int degreeOf(CellType type);
Shape shapeOf(CellType type);
/// The type of one facet (boundary face/edge) of a cell of this type, e.g. Tet10 -> Tri6.
/// Only for cells whose facets are all of one type (every type here).
CellType facetTypeOf(CellType type);
/// The linear cell on the corners (Tri6 -> Tri3), for visualization.
CellType linearTypeOf(CellType type);
/// A line or surface cell split into linear pieces on all its nodes (local indices, gmsh order),
/// each with the cell's own orientation (same normal by the right-hand rule) and together covering
/// it exactly when the cell is straight-sided: Line2/Tri3/Quad4 → themselves, Line3 → 2 lines
/// (a–m, m–b), Tri6 → 4 triangles (3 at the corners, 1 on the mid-edge nodes), Quad8 → 4 corner
/// triangles and the quad on the mid-edge nodes, Quad9 → 4 quads around the centre node.
/// Empty for other types.
std::vector<std::vector<int>> linearPiecesOf(CellType type);

} // namespace systole::fem
