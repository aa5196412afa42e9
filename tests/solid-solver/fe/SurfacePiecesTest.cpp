// SolidModel::surfacePieces: a boundary group as linear pieces over its node list (what the
// coupler gets as the interface's edges, triangles and quads). On the unit square and cube, for
// every facet type (Line2, Line3; Tri3, Tri6, Quad4, Quad8, Quad9):
//  - orientation: every piece's right-hand-rule normal points out of the body (away from the
//    centre of the convex box), 2D edge a→b: n = (b - a) × e_z;
//  - coverage: the pieces' lengths/areas sum to the boundary's measure (4 and 6; the facets are
//    straight-sided, so exactly) and their area vectors to zero (a closed surface), to round-off;
//  - every entry is a valid index of the group's nodes, and every node is used.
#include "tests/solid-solver/fe/TestMeshes.hpp"
#include "solid-solver/fe/SolidModel.hpp"

#include <catch2/catch.hpp>

using namespace systole;
using namespace systole::solid;
using fem::CellType;

namespace {

struct Check {
  double measure = 0;
  Eigen::Vector3d areaSum = Eigen::Vector3d::Zero();
  int inward = 0, pieces = 0;
  bool everyNodeUsed = false, indicesValid = true;
};

Check checkPieces(CellType cell) {
  const double h = fem::dimensionOf(cell) == 2 ? 0.25 : 0.34;
  SolidModel model(test::unitBox(cell, h), {MaterialLaw::LinearElastic, 1e6, 0.3, 0});
  const int dim = model.dimension();
  const int load = model.addSurfaceLoad("boundary", SurfaceLoadKind::Force, false, std::vector<double>(dim, 0.0));
  const auto& nodes = model.surfaceLoad(load).nodes;
  const SurfacePieces pieces = model.surfacePieces(load);
  Check check;
  std::vector<char> used(nodes.size(), 0);
  const Eigen::Vector3d centre = Eigen::Vector3d::Constant(0.5);
  auto point = [&](int entry) {
    if (entry < 0 || entry >= static_cast<int>(nodes.size())) {
      check.indicesValid = false;
      return Eigen::Vector3d(0, 0, 0);
    }
    used[entry] = 1;
    Eigen::Vector3d x = model.mesh().point(nodes[entry]);
    if (dim == 2) x[2] = 0.5; // the centre's z: only x, y matter
    return x;
  };
  // area: the piece's area vector (2D: length × normal); centroid: where it sits.
  auto add = [&](const Eigen::Vector3d& area, const Eigen::Vector3d& centroid) {
    ++check.pieces;
    check.measure += area.norm();
    check.areaSum += area;
    if (area.dot(centroid - centre) <= 0) ++check.inward;
  };
  for (const auto& e : pieces.edges) {
    const Eigen::Vector3d a = point(e[0]), b = point(e[1]);
    add({b.y() - a.y(), -(b.x() - a.x()), 0}, 0.5 * (a + b));
  }
  for (const auto& t : pieces.triangles) {
    const Eigen::Vector3d a = point(t[0]), b = point(t[1]), c = point(t[2]);
    add(0.5 * (b - a).cross(c - a), (a + b + c) / 3);
  }
  for (const auto& q : pieces.quads) {
    const Eigen::Vector3d a = point(q[0]), b = point(q[1]), c = point(q[2]), d = point(q[3]);
    add(0.5 * (c - a).cross(d - b), (a + b + c + d) / 4); // planar quad: half the diagonals' cross product
  }
  check.everyNodeUsed = std::all_of(used.begin(), used.end(), [](char u) { return u != 0; });
  return check;
}

} // namespace

TEST_CASE("surface pieces cover the boundary once, oriented outward, for every facet type") {
  // Cell type → its facets: Tri3/Quad4 → Line2, Tri6/Quad8/Quad9 → Line3, Tet4 → Tri3, Tet10 → Tri6,
  // Hex8 → Quad4, Hex20 → Quad8, Hex27 → Quad9.
  for (CellType cell : {CellType::Tri3, CellType::Tri6, CellType::Quad4, CellType::Quad8, CellType::Quad9,
                        CellType::Tet4, CellType::Tet10, CellType::Hex8, CellType::Hex20, CellType::Hex27}) {
    INFO(fem::nameOf(cell) << " cells, " << fem::nameOf(fem::facetTypeOf(cell)) << " facets");
    const Check check = checkPieces(cell);
    const double measure = fem::dimensionOf(cell) == 2 ? 4.0 : 6.0;
    CHECK(check.pieces > 0);
    CHECK(check.indicesValid);
    CHECK(check.everyNodeUsed);
    CHECK(check.inward == 0);
    CHECK(check.measure == Approx(measure).epsilon(1e-12));
    CHECK(check.areaSum.norm() < 1e-12);
  }
}

TEST_CASE("surface pieces: a quadratic facet splits into pieces on all its nodes") {
  // Per facet: Line3 → 2 edges, Tri6 → 4 triangles, Quad8 → 4 triangles and 1 quad, Quad9 → 4 quads.
  for (auto [cell, edges, triangles, quads] :
       {std::tuple{CellType::Tri6, 2, 0, 0}, std::tuple{CellType::Tet10, 0, 4, 0},
        std::tuple{CellType::Hex20, 0, 4, 1}, std::tuple{CellType::Hex27, 0, 0, 4}}) {
    INFO(fem::nameOf(cell));
    SolidModel model(test::unitBox(cell, 0.5), {MaterialLaw::LinearElastic, 1e6, 0.3, 0});
    const int load = model.addSurfaceLoad("boundary", SurfaceLoadKind::Force, false,
                                          std::vector<double>(model.dimension(), 0.0));
    const int facets = model.mesh().group("boundary").cellCount();
    const SurfacePieces pieces = model.surfacePieces(load);
    CHECK(static_cast<int>(pieces.edges.size()) == edges * facets);
    CHECK(static_cast<int>(pieces.triangles.size()) == triangles * facets);
    CHECK(static_cast<int>(pieces.quads.size()) == quads * facets);
  }
}
