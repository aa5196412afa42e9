#include "coupler/mesh/VertexAreas.hpp"

#include <array>
#include <cmath>

namespace systole::mesh {
namespace {

using Vec3 = std::array<double, 3>;

Vec3 minus(const double* a, const double* b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// Calls add(vertex id, share of the face's vector area, share of its area) for every corner of
// every face and both ends of every edge.
template <class Add> void forEachCornerShare(const Mesh& mesh, Add add) {
  const auto v = [&](std::int32_t id) { return mesh.vertex(static_cast<std::size_t>(id)); };
  for (std::size_t f = 0; f < mesh.triangles.size() / 3; ++f) {
    const std::int32_t* ids = &mesh.triangles[3 * f];
    Vec3 n = cross(minus(v(ids[1]), v(ids[0])), minus(v(ids[2]), v(ids[0])));
    for (double& x : n) x /= 6.0; // half the cross product, a third per corner
    for (int k = 0; k < 3; ++k) add(ids[k], n, norm(n));
  }
  for (std::size_t f = 0; f < mesh.quads.size() / 4; ++f) {
    const std::int32_t* ids = &mesh.quads[4 * f];
    Vec3 n = cross(minus(v(ids[2]), v(ids[0])), minus(v(ids[3]), v(ids[1])));
    for (double& x : n) x /= 8.0; // half the cross product, a quarter per corner
    for (int k = 0; k < 4; ++k) add(ids[k], n, norm(n));
  }
  // Per unit depth: the edge a -> b stands for the rectangle (a, b, b + e_z, a + e_z).
  for (std::size_t e = 0; e < mesh.edges.size() / 2; ++e) {
    const std::int32_t* ids = &mesh.edges[2 * e];
    const Vec3 d = minus(v(ids[1]), v(ids[0]));
    const Vec3 n = {0.5 * d[1], -0.5 * d[0], 0.0}; // (b - a) x e_z, half per end
    for (int k = 0; k < 2; ++k) add(ids[k], n, 0.5 * norm(d));
  }
}

} // namespace

std::vector<double> vertexAreas(const Mesh& mesh) {
  std::vector<double> areas(mesh.vertexCount(), 0.0);
  forEachCornerShare(mesh, [&](std::int32_t id, const Vec3&, double area) {
    areas[static_cast<std::size_t>(id)] += area;
  });
  return areas;
}

std::vector<double> vertexAreaVectors(const Mesh& mesh) {
  std::vector<double> vectors(3 * mesh.vertexCount(), 0.0);
  forEachCornerShare(mesh, [&](std::int32_t id, const Vec3& n, double) {
    for (int d = 0; d < 3; ++d) vectors[3 * static_cast<std::size_t>(id) + d] += n[d];
  });
  return vectors;
}

} // namespace systole::mesh
