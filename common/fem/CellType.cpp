#include "common/fem/CellType.hpp"

#include <array>
#include <cassert>

namespace systole::fem {
namespace {

struct Info {
  CellType type;
  int gmsh, dim, nodes, corners, degree;
  Shape shape;
  CellType facet, linear;
  const char* name;
};

using enum CellType;
constexpr std::array<Info, 13> table{{
    {Point1, 15, 0, 1, 1, 1, Shape::Point, Point1, Point1, "Point1"},
    {Line2, 1, 1, 2, 2, 1, Shape::Line, Point1, Line2, "Line2"},
    {Line3, 8, 1, 3, 2, 2, Shape::Line, Point1, Line2, "Line3"},
    {Tri3, 2, 2, 3, 3, 1, Shape::Triangle, Line2, Tri3, "Tri3"},
    {Tri6, 9, 2, 6, 3, 2, Shape::Triangle, Line3, Tri3, "Tri6"},
    {Quad4, 3, 2, 4, 4, 1, Shape::Quadrilateral, Line2, Quad4, "Quad4"},
    {Quad8, 16, 2, 8, 4, 2, Shape::Quadrilateral, Line3, Quad4, "Quad8"},
    {Quad9, 10, 2, 9, 4, 2, Shape::Quadrilateral, Line3, Quad4, "Quad9"},
    {Tet4, 4, 3, 4, 4, 1, Shape::Tetrahedron, Tri3, Tet4, "Tet4"},
    {Tet10, 11, 3, 10, 4, 2, Shape::Tetrahedron, Tri6, Tet4, "Tet10"},
    {Hex8, 5, 3, 8, 8, 1, Shape::Hexahedron, Quad4, Hex8, "Hex8"},
    {Hex20, 17, 3, 20, 8, 2, Shape::Hexahedron, Quad8, Hex8, "Hex20"},
    {Hex27, 12, 3, 27, 8, 2, Shape::Hexahedron, Quad9, Hex8, "Hex27"},
}};

const Info& info(CellType type) {
  const auto& entry = table[static_cast<int>(type)];
  assert(entry.type == type);
  return entry;
}

} // namespace

int gmshTypeOf(CellType type) { return info(type).gmsh; }
bool cellTypeFromGmsh(int gmshType, CellType& type) {
  for (const auto& entry : table) {
    if (entry.gmsh == gmshType) {
      type = entry.type;
      return true;
    }
  }
  return false;
}
std::string nameOf(CellType type) { return info(type).name; }
int dimensionOf(CellType type) { return info(type).dim; }
int nodeCountOf(CellType type) { return info(type).nodes; }
int cornerCountOf(CellType type) { return info(type).corners; }
int degreeOf(CellType type) { return info(type).degree; }
Shape shapeOf(CellType type) { return info(type).shape; }
CellType facetTypeOf(CellType type) { return info(type).facet; }
CellType linearTypeOf(CellType type) { return info(type).linear; }

std::vector<std::vector<int>> linearPiecesOf(CellType type) {
  // Mid-edge nodes follow the corners in gmsh order: Tri6 3 = (0,1), 4 = (1,2), 5 = (2,0); Quad8/9
  // 4 = (0,1), 5 = (1,2), 6 = (2,3), 7 = (3,0), Quad9 8 = centre. Every piece keeps the
  // counter-clockwise order of the reference cell.
  switch (type) {
  case Line2: return {{0, 1}};
  case Line3: return {{0, 2}, {2, 1}};
  case Tri3: return {{0, 1, 2}};
  case Tri6: return {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}, {3, 4, 5}};
  case Quad4: return {{0, 1, 2, 3}};
  case Quad8: return {{0, 4, 7}, {4, 1, 5}, {5, 2, 6}, {7, 6, 3}, {4, 5, 6, 7}};
  case Quad9: return {{0, 4, 8, 7}, {4, 1, 5, 8}, {8, 5, 2, 6}, {7, 8, 6, 3}};
  default: return {};
  }
}

} // namespace systole::fem
