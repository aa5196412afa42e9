// Force and moment of pressure and traction on a generated box surface, against the divergence
// theorem: -∮ p n dA = -∫ ∇p dV and -∮ (x - c) × p n dA = -∫ (x - c) × ∇p dV for a linear p.
#include "rigid-solver/model/SurfaceLoads.hpp"

#include <catch2/catch.hpp>

using namespace systole::rigid;

namespace {

BoxShape plateBox() {
  BoxShape box;
  box.size = Vector3(1.0, 0.05, 0.5);
  box.centre = Vector3(0.5, 0.0, 0.0);
  box.cells = {4, 1, 3};
  return box;
}

SurfaceMesh triangulated(const SurfaceMesh& quads) {
  SurfaceMesh mesh;
  mesh.vertices = quads.vertices;
  for (const auto& q : quads.quads) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

} // namespace

TEST_CASE("box surface: watertight, outward, one vertex per lattice point", "[rigid][surface]") {
  const SurfaceMesh mesh = boxSurface(plateBox());
  // Boundary points of a 5 × 2 × 4 lattice: all minus the 3 × 0 × 2 interior.
  CHECK(mesh.vertices.size() == 5u * 2u * 4u);
  CHECK(mesh.quads.size() == 2u * (4 * 1 + 1 * 3 + 4 * 3));
  // ∮ n dA = 0 and ∮ x·n dA = 3 V: closed and outward.
  const std::vector<double> ones(mesh.vertices.size(), 1.0);
  const Wrench w = pressureWrench(mesh, mesh.vertices, ones, Vector3::Zero());
  CHECK(w.force.norm() < 1e-15);
  CHECK(w.moment.norm() < 1e-15);
  double flux = 0.0;
  for (const auto& q : mesh.quads) {
    const Vector3& a = mesh.vertices[q[0]];
    const Vector3 area = 0.5 * (mesh.vertices[q[2]] - a).cross(mesh.vertices[q[3]] - mesh.vertices[q[1]]);
    flux += (0.25 * (a + mesh.vertices[q[1]] + mesh.vertices[q[2]] + mesh.vertices[q[3]])).dot(area);
  }
  CHECK(flux == Approx(3.0 * 1.0 * 0.05 * 0.5).epsilon(1e-14));
}

TEST_CASE("pressure linear across a plate: the divergence-theorem force and moment, rotated too",
          "[rigid][surface]") {
  const BoxShape box = plateBox();
  const SurfaceMesh mesh = boxSurface(box);
  const double p0 = 7.0, t = box.size.y();
  // p = P (1/2 - y/t): P on the face at y = -t/2, 0 on the face at y = +t/2; ∇p = -(P/t) ŷ.
  std::vector<double> p;
  for (const Vector3& x : mesh.vertices) p.push_back(p0 * (0.5 - x.y() / t));
  const double area = box.size.x() * box.size.z();
  const Vector3 hinge = Vector3::Zero();
  const Vector3 force(0.0, p0 * area, 0.0);
  const Vector3 moment = (box.centre - hinge).cross(force); // (P/t) V (c - r) × ŷ
  for (const auto& surface : {mesh, triangulated(mesh)}) {
    const Wrench w = pressureWrench(surface, surface.vertices, p, hinge);
    CHECK((w.force - force).norm() < 1e-13);
    CHECK((w.moment - moment).norm() < 1e-13);
    // The field moves with the body: a rotated surface gets the rotated resultant.
    const Matrix3 r = expMatrix(Vector3(0.3, -0.5, 1.1));
    std::vector<Vector3> moved;
    for (const Vector3& x : surface.vertices) moved.push_back(r * x);
    const Wrench rotated = pressureWrench(surface, moved, p, hinge);
    CHECK((rotated.force - r * force).norm() < 1e-13);
    CHECK((rotated.moment - r * moment).norm() < 1e-13);
  }
}

TEST_CASE("traction: a uniform shear on the surface sums to traction × area", "[rigid][surface]") {
  const BoxShape box = plateBox();
  const SurfaceMesh mesh = boxSurface(box);
  const Vector3 shear(0.0, 0.0, 3.0);
  const std::vector<Vector3> traction(mesh.vertices.size(), shear);
  const double area = 2.0 * (1.0 * 0.05 + 0.05 * 0.5 + 1.0 * 0.5);
  const Wrench w = tractionWrench(mesh, mesh.vertices, traction, box.centre);
  CHECK((w.force - area * shear).norm() < 1e-13);
  CHECK(w.moment.norm() < 1e-13); // symmetric about the centre
}
