#pragma once
// Do the writer's and the reader's meshes of an exchange describe the same interface? Checked
// once before the first window, because a mesh in millimetres coupled to one in metres, a shifted
// or mirrored interface, or the wrong boundary group otherwise maps silently into garbage.
//
// - The source (writer's mesh) has faces (edges, triangles or quads): every target vertex's
//   distance from the source surface (FaceIndex::closest) is compared with the local mesh size
//   there: the larger of the nearest source face's diameter and the target's own size at that
//   vertex (the largest diameter of its faces; for a point cloud, the distance to its nearest
//   neighbour). They meet if no ratio exceeds the tolerance.
// - The source is a point cloud: only the bounding boxes are compared, the largest distance of a
//   corner of either box from the other box against the larger box diagonal. (A point cloud has
//   no surface to measure against, and some sit off their partner by design: the 1D tube's fluid
//   vertices lie on the axis, its wall's on the wall, 0.056 of the tube's length apart.)
//
// The scene's default tolerance, 0.5 (config::ExchangeSettings::overlapTolerance). Two polygons
// inscribed in one circle, each chord spanning an angle theta < pi, are at most tan(theta / 4) / 2
// < 0.5 chord lengths apart: 0.098 for 8 chords per circle, 0.0098 for 80 (about h / (8 R) for
// h << R). Measured on non-matching meshes of one surface (tests/coupler/mapping/
// InterfaceOverlapTest.cpp): 2D arcs and circles, 40/57 .. 8/11 edges, 0.0037 .. 0.099; 3D
// cylinder quads against unstructured triangles both ways and two sphere triangulations,
// 0.008 .. 0.040. The mistakes of the same file: millimetres or centimetres 17 .. 24 (the size
// there is the mis-scaled mesh's own spacing, scaled too), mirrored 27 .. 131, the wrong wall of
// a channel 7, a cylinder shifted by a quarter of its length 1.4, a wall 0.5 mm off (a gap by
// design) 0.83. So 0.5 lies a factor 5 above the coarsest polygons (12 above the 3D meshes) and
// still refuses an interface off by one mesh size.
#include "coupler/mesh/Mesh.hpp"

#include <array>
#include <string>

namespace systole::mapping {

/// How far the target lies from the source, as measureOverlap() found it.
struct Overlap {
  bool byFaces = false;        ///< true: per target vertex against the source's faces; false: boxes
  double ratio = 0;            ///< worst distance / size
  double distance = 0;         ///< [m] the worst distance found
  double size = 0;             ///< [m] the size it was compared with (local mesh size, or diagonal)
  std::array<double, 3> where{}; ///< byFaces: the target vertex of the worst ratio
};

/// Measures the overlap as described above, over all target vertices (the worst ratio; among
/// equal ones the lowest vertex id). Preconditions: both meshes passed validate(). Cost: a
/// FaceIndex on the source and one closest-face query per target vertex (threads as
/// parallelFor), plus a VertexIndex when the target is a point cloud.
Overlap measureOverlap(const mesh::Mesh& source, const mesh::Mesh& target);

/// Throws systole::DataError, one line starting with `context` (e.g. "scene.yaml:14: exchange of
/// Pressure"), if measureOverlap() gives a ratio above `tolerance` (> 0): the line names both
/// meshes and their owners, the worst distance (and vertex), the size it was compared with, and
/// the likely cause, found by trying corrections on the target: scaling by 1000, 0.001, 100, 0.01
/// (units), moving its box centre onto the source's (shifted), reflecting it in a coordinate plane
/// with the box centres put together (mirrored; faces only). A correction counts only if the
/// corrected boxes agree as well (as for a point cloud); if none does, the meshes describe
/// different surfaces. Preconditions as measureOverlap().
void checkOverlap(const mesh::Mesh& source, const mesh::Mesh& target, double tolerance,
                  const std::string& context);

} // namespace systole::mapping
