#pragma once
// Areas attributed to vertices, for integrals of vertex data over a surface (scaled-consistent
// mapping) and for turning pressures into nodal forces. Each face gives an equal share to each of
// its corners: a third of a triangle, a quarter of a quad, half of an edge. Quad areas use the
// quad's vector area (d1 x d2) / 2 of its diagonals, exact for planar quads and the usual choice
// for warped ones.
//
// Edges (2D interfaces in the z = 0 plane) count per unit depth in z: an edge a -> b of length L
// stands for the rectangle (a, b, b + e_z, a + e_z), area L, vector area (b - a) x e_z =
// (b_y - a_y, -(b_x - a_x), 0), the right-hand rule of the triangle (a, b, a + e_z). That normal
// points to the right of a -> b seen from +z: a boundary traversed with the region on its left
// (counter-clockwise around it) gets the region's outward normal.
#include "coupler/mesh/Mesh.hpp"

#include <vector>

namespace systole::mesh {

/// Lumped area of each vertex [m^2; on edges m, i.e. m^2 per metre of depth], one per vertex;
/// they sum to the surface area (edges: their total length). Vertices on no face get 0.
/// Precondition: mesh.validate() passed.
std::vector<double> vertexAreas(const Mesh& mesh);

/// Area vector of each vertex [m^2], 3 per vertex (x y z interleaved): the same shares of each
/// adjacent face's vector area, oriented by the right-hand rule of the face's vertex order; for an
/// edge half of (b - a) x e_z (above; an edge leaving the z = 0 plane counts with its projection
/// onto it). Precondition: mesh.validate() passed.
std::vector<double> vertexAreaVectors(const Mesh& mesh);

} // namespace systole::mesh
