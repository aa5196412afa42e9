#pragma once
// Do the writer's and the reader's meshes of an exchange describe the same interface? Checked
// once before the first window, because a mesh in millimetres coupled to one in metres, a shifted
// or mirrored interface, or the wrong boundary group otherwise maps silently into garbage.
//
// - The source (writer's mesh) has faces (edges, triangles or quads): every target vertex's
//   distance from the source surface (FaceIndex::closest) is compared with the local mesh size
//   there, the larger of the nearest source face's diameter and the target vertex's distance to
//   its nearest target neighbour. They meet if no ratio exceeds the tolerance.
// - The source is a point cloud: only the bounding boxes are compared, the largest distance of a
//   corner of either box from the other box against the larger box diagonal. (A point cloud has
//   no surface to measure against, and some sit off their partner by design: the 1D tube's fluid
//   vertices lie on the axis, its wall's on the wall.)
//
// The scene's default tolerance, 0.5 (config::ExchangeSettings::overlapTolerance). Two polygons inscribed in one circle, each chord spanning an angle
// theta < pi, are at most tan(theta / 4) / 2 < 0.5 chord lengths apart: 0.10 for 8 segments
// per circle, 0.0098 for 80 (~h / (8 R) for h << R). Measured (tests/coupler/mesh/
// test_InterfaceOverlap.cpp, "measured ratios"): 2D arcs and circles 40/57 .. 8/11 segments
// 0.003 .. 0.05, 3D cylinder quads against unstructured triangles and two sphere triangulations
// 0.01 .. 0.03. A real mismatch is >= 1 local size (a shift by one spacing) and usually 10^2 ..
// 10^5 (units, the wrong group), so 0.5 leaves a factor 10 above what non-matching meshes of
// one surface give and a factor 2 below the smallest mistake worth reporting.
#include "coupler/mesh/Mesh.hpp"

#include <array>
#include <string>

namespace systole::mesh {

/// How far the target lies from the source, as measureOverlap() found it.
struct Overlap {
  bool byFaces = false;        ///< true: per target vertex against the source's faces; false: boxes
  double ratio = 0;            ///< worst distance / size
  double distance = 0;         ///< [m] the worst distance found
  double size = 0;             ///< [m] the size it was compared with (local mesh size, or diagonal)
  std::array<double, 3> where{}; ///< byFaces: the target vertex of the worst ratio
};

/// Measures the overlap as described above (no early exit: the worst vertex of all).
/// Preconditions: both meshes passed validate(). Cost: a FaceIndex and a VertexIndex, then one
/// closest-face and one nearest-vertex query per target vertex.
Overlap measureOverlap(const Mesh& source, const Mesh& target);

/// Throws systole::DataError, one line starting with `context` (e.g. "scene.yaml:14: exchange of
/// Pressure"), if measureOverlap() gives a ratio above `tolerance` (> 0): the line names both
/// meshes and their owners, the worst distance (and vertex), the size it was compared with, and
/// the likely cause, found by trying corrections on the target: scaling by 1000, 0.001, 100, 0.01
/// (units), moving its box centre onto the source's (shifted), reflecting it in a coordinate plane
/// with the box centres put together (mirrored; faces only). A correction counts only if the
/// corrected boxes agree as well (as for a point cloud); if none does, the meshes describe
/// different surfaces. Preconditions as measureOverlap().
void checkOverlap(const Mesh& source, const Mesh& target, double tolerance,
                  const std::string& context);

} // namespace systole::mesh
