#pragma once
// `convert: pressure-to-force` of an exchange: nodal forces from a scalar pressure on the
// writer's mesh, F_i = p_i a_i, where a_i is vertex i's area vector (mesh::vertexAreaVectors():
// a third of each adjacent triangle's, a quarter of each adjacent quad's vector area, by the
// right-hand rule of the face's vertex order; half of each adjacent edge's (b - a) x e_z). So the
// sum of the F_i is the pressure integral over the faces for a piecewise-constant p per vertex
// patch (for a p linear along each edge, exactly), and a conservative mapping then carries that
// total force to the reader. Orient the writer's faces so that their normals point the way the
// pressure pushes (from the fluid into the wall); flip the vertex order otherwise.
//
// Edges (2D, z = 0 plane): the force is per unit depth [N/m], and the normal of edge a -> b is
// (b - a) x e_z = (b_y - a_y, -(b_x - a_x), 0), pointing to the right of a -> b seen from +z. So
// orient every edge with the fluid on its left, i.e. walk the fluid domain's boundary
// counter-clockwise: left to right along a channel's bottom wall, right to left along its top
// wall, clockwise around a body immersed in the fluid (a cylinder, a flag).
#include "coupler/mesh/Mesh.hpp"

#include <span>
#include <string>
#include <vector>

namespace systole::mapping {

class PressureToForce {
public:
  /// Validates the mesh and keeps its vertex area vectors. Throws systole::DataError naming the
  /// mesh if it has no faces.
  explicit PressureToForce(const mesh::Mesh& mesh);

  /// force (3 per vertex, [N]) = pressure (1 per vertex, [Pa]) times area vector. Throws
  /// systole::DataError if the sizes do not match the mesh.
  void apply(std::span<const double> pressure, std::span<double> force) const;

  std::size_t vertexCount() const { return areaVectors_.size() / 3; }

private:
  std::string meshName_;
  std::vector<double> areaVectors_;
};

} // namespace systole::mapping
