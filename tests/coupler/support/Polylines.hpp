#pragma once
// 2D interface meshes for mapping tests: polylines in the z = 0 plane (vertices and edges), the
// connectivity a 2D solver sends. Two calls with different segment counts or start angles give
// non-matching discretizations of the same curve.
#include "coupler/mesh/Mesh.hpp"

#include <string>

namespace systole::test {

/// The arc of radius R around the origin from angle `from` to angle `to` [rad] (to > from), as
/// `segments` edges of equal angle, vertices on the arc, edges oriented from `from` to `to`
/// (counter-clockwise).
mesh::Mesh arcEdges(const std::string& name, double radius, double from, double to, int segments);

/// The closed polygon inscribed in the circle of radius R around (cx, cy), `segments` edges, the
/// first vertex at angle `start`; counter-clockwise unless `clockwise`.
mesh::Mesh circleEdges(const std::string& name, double radius, int segments, double start = 0.0,
                       bool clockwise = false, double cx = 0.0, double cy = 0.0);

/// The straight segment from (x0, y) to (x1, y) as `segments` equal edges, oriented x0 -> x1.
mesh::Mesh lineEdges(const std::string& name, double x0, double x1, double y, int segments);

} // namespace systole::test
