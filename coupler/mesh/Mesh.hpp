#pragma once
// A participant's coupling mesh as the coupler sees it: plain data, filled from what the solver
// sends, checked once by validate() before any mapping is computed on it. Faces are optional: a
// point cloud (no triangles, quads or edges) is a valid mesh for nearest-neighbor mapping. Edges
// are the faces of a 2D interface (a polyline, usually in the z = 0 plane); a mesh may mix them
// with triangles and quads.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace systole::mesh {

struct Mesh {
  std::string name;  ///< e.g. Fluid-Nodes; used in every message
  std::string owner; ///< participant that provides the mesh, for messages; may be empty
  /// Vertex positions [m], interleaved: x0 y0 z0 x1 y1 z1 ...; vertex i starts at 3 i.
  std::vector<double> coordinates;
  /// Vertex ids, 3 per triangle: a0 b0 c0 a1 b1 c1 ...; ids index vertices (0-based).
  std::vector<std::int32_t> triangles;
  /// Vertex ids, 4 per quad in boundary order (a b c d, a-b-c-d-a is the outline).
  std::vector<std::int32_t> quads;
  /// Vertex ids, 2 per edge (a0 b0 a1 b1 ...), oriented a -> b (the orientation matters for
  /// vertexAreaVectors(), see VertexAreas.hpp).
  std::vector<std::int32_t> edges;

  /// True if the mesh has triangles, quads or edges: what projections and areas need.
  bool hasFaces() const;

  /// coordinates.size() / 3 (a trailing incomplete vertex is not counted; validate() rejects it).
  std::size_t vertexCount() const;

  /// Pointer to the 3 coordinates of vertex i. Precondition: i < vertexCount(). The pointer is
  /// valid until `coordinates` is resized.
  const double* vertex(std::size_t i) const;

  /// Throws systole::DataError, one line naming this mesh, its owner and the first offending item,
  /// if the mesh is: empty; has a coordinate count that is not a multiple of 3; has a non-finite
  /// coordinate; has a face list whose length is not a multiple of 3 (4, 2 for edges); has a face
  /// or edge id out of range; has a degenerate face (a repeated id, or zero area relative to the
  /// bounding box) or edge (a repeated id, or zero length relative to the bounding box); or has
  /// two exactly coincident vertices. Postcondition on return: none of these holds.
  /// Cost: O(n log n) in the vertex count, plus O(faces).
  void validate() const;
};

} // namespace systole::mesh
