// Implicit coupling repeats windows: restoring a saved state and stepping again must reproduce the
// same trajectory bit for bit, including Houbolt's history (mid start-up and after).
#include "rigid-solver/model/RigidSystem.hpp"

#include <catch2/catch.hpp>

using namespace systole::rigid;

namespace {

RigidModel model() {
  RigidModel m;
  m.gravity = Vector3(0.0, -9.81, 0.0);
  BodyDefinition free;
  free.name = "free";
  free.mass = 3.0;
  free.inertia = Vector3(1.0, 2.0, 2.5).asDiagonal();
  free.spring = {Vector3(50.0, 80.0, 20.0), Vector3(1.0, 0.5, 0.2)};
  free.initial = {Vector3(0.2, 1.0, -0.3), Vector3(0.1, 0.2, 0.3), Vector3(1.0, -2.0, 0.5)};
  free.shape = BoxShape{Vector3(1.0, 0.2, 0.5), Vector3::Zero(), {2, 1, 2}};
  BodyDefinition hinged;
  hinged.name = "hinged";
  hinged.centreOfMass = Vector3(0.5, 0.0, 0.0);
  hinged.inertia = Vector3(0.1, 0.1, 0.1).asDiagonal();
  hinged.joint = {JointType::Hinge, Vector3::Zero(), Vector3::UnitZ()};
  hinged.torsion = {5.0, 0.1, 0.0};
  hinged.stops = {-0.2, 0.4, 0.0};
  hinged.shape = BoxShape{Vector3(1.0, 0.05, 0.5), Vector3(0.5, 0.0, 0.0), {2, 1, 1}};
  m.bodies = {free, hinged};
  return m;
}

std::vector<double> snapshot(const RigidSystem& system) {
  std::vector<double> out = system.displacements();
  for (const RigidBody& b : system.bodies()) {
    const Quaternion q = b.quaternion();
    out.insert(out.end(), {q.w(), q.x(), q.y(), q.z(), b.velocity().x(), b.angularVelocity().z()});
  }
  return out;
}

} // namespace

TEST_CASE("checkpoint: restore and repeat gives the same steps bit for bit", "[rigid][checkpoint]") {
  RigidSystem system(model());
  system.start(0.0, true);
  const std::size_t n = system.surface().vertices.size();
  std::vector<double> pressure(n);
  for (std::size_t i = 0; i < n; ++i) pressure[i] = 10.0 * system.surface().vertices[i].x();

  for (int saveAfter : {0, 1, 5}) { // before any history, during start-up, after it
    RigidSystem a(model());
    a.start(0.0, true);
    for (int k = 0; k < saveAfter; ++k) a.step(0.01, pressure);
    const RigidSystem::State saved = a.state();
    // A "window" with other pressures (the coupling's first iterations), then restore.
    std::vector<double> wrong(pressure);
    for (double& p : wrong) p *= -3.0;
    for (int k = 0; k < 3; ++k) a.step(0.01, wrong);
    a.setState(saved);
    for (int k = 0; k < 4; ++k) a.step(0.01, pressure);

    RigidSystem b(model());
    b.start(0.0, true);
    for (int k = 0; k < saveAfter + 4; ++k) b.step(0.01, pressure);
    INFO("saved after " << saveAfter << " steps");
    CHECK(snapshot(a) == snapshot(b));
    CHECK(a.time() == b.time());
  }
}

TEST_CASE("coupled values: sizes and finiteness are checked", "[rigid][checkpoint]") {
  RigidSystem system(model());
  system.start(0.0, true);
  std::vector<double> tooFew(3, 0.0);
  CHECK_THROWS_WITH(system.step(0.01, tooFew), Catch::Contains("expected 30"));
  std::vector<double> bad(system.surface().vertices.size(), 0.0);
  bad[7] = std::nan("");
  CHECK_THROWS_WITH(system.step(0.01, bad), Catch::Contains("surface vertex 7"));
}

TEST_CASE("displacements are rigid motions of the initial surface", "[rigid][checkpoint]") {
  RigidSystem system(model());
  system.start(0.0, false);
  const std::vector<double> x0 = system.initialCoordinates();
  for (int k = 0; k < 20; ++k) system.step(0.01);
  const std::vector<double> d = system.displacements();
  REQUIRE(d.size() == x0.size());
  // Distances between any two vertices of one body are kept.
  auto point = [&](const std::vector<double>& v, std::size_t i) { return Vector3(v[3 * i], v[3 * i + 1], v[3 * i + 2]); };
  const std::size_t firstBody = boxSurface(*model().bodies[0].shape).vertices.size();
  for (std::size_t i = 1; i < firstBody; ++i) {
    const double before = (point(x0, i) - point(x0, 0)).norm();
    const double after = (point(x0, i) + point(d, i) - point(x0, 0) - point(d, 0)).norm();
    CHECK(after == Approx(before).epsilon(1e-14));
  }
  // The hinged body's vertices turn about the z axis: distance to it and height are kept.
  const auto hingedMesh = boxSurface(*model().bodies[1].shape);
  for (std::size_t i = 0; i < hingedMesh.vertices.size(); ++i) {
    const Vector3 before = point(x0, firstBody + i), after = before + point(d, firstBody + i);
    CHECK(after.head<2>().norm() == Approx(before.head<2>().norm()).epsilon(1e-14));
    CHECK(after.z() == Approx(before.z()).margin(1e-15));
  }
  CHECK(std::abs(system.bodies()[1].angle()) > 1e-3);
}
