#pragma once
// The element shapes the finite-element code knows, with gmsh's numbering of them. Node order
// within a cell is always gmsh's (see https://gmsh.info/doc/texinfo/gmsh.html#Node-ordering).
#include <string>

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

} // namespace systole::fem
