// How a body's definition constrains its motion: linear springs and dampers on a free body with a
// fixed axis, a pivot, all rotations fixed, and the arm of a force on a hinged body.
#include "rigid-solver/model/RigidBody.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace systole::rigid;

namespace {

BodyDefinition box() {
  BodyDefinition body;
  body.name = "box";
  body.mass = 2.0;
  body.centreOfMass = Vector3(1.0, 2.0, 3.0);
  body.inertia = Vector3(0.5, 0.4, 0.3).asDiagonal();
  return body;
}

} // namespace

TEST_CASE("free body: linear spring-damper settles at F/k, a fixed axis stays put", "[rigid][constraints]") {
  BodyDefinition d = box();
  d.spring = {Vector3(40.0, 0.0, 10.0), Vector3(18.0, 0.0, 9.0)}; // about critical
  d.fixed[Y] = true;
  d.force = VectorSeries::constant(Vector3(4.0, 7.0, -2.0));
  d.initial.angularVelocity = Vector3(0.1, 0.2, 0.3);
  RigidBody body(d);
  const Vector3 g(0.0, -9.81, 0.0);
  body.start(0.0, g);
  for (int n = 0; n < 2000; ++n) {
    body.step(0.01, g);
    REQUIRE(body.position().y() == 2.0);
  }
  CHECK((body.position() - d.centreOfMass - Vector3(0.1, 0.0, -0.2)).norm() < 1e-10);
  // The potential includes the springs: ½ k u² per axis.
  const double springs = 0.5 * 40.0 * 0.01 + 0.5 * 10.0 * 0.04;
  CHECK(body.potentialEnergy(Vector3::Zero()) == Approx(springs).epsilon(1e-9));
  // Force at the centre of mass of a free body: no moment, the spin is untouched.
  CHECK(body.angularMomentum().norm() == Approx((body.geometry().inertia * Vector3(0.1, 0.2, 0.3)).norm()).epsilon(1e-12));
}

TEST_CASE("pivot: the pivot stays, the centre of mass moves on a sphere", "[rigid][constraints]") {
  BodyDefinition d = box();
  d.joint = {JointType::Pivot, Vector3::Zero(), Vector3::UnitZ()};
  d.initial.angularVelocity = Vector3(1.0, -0.5, 2.0);
  RigidBody body(d);
  const Vector3 g(0.0, 0.0, -9.81);
  body.start(0.0, g);
  const double radius = d.centreOfMass.norm();
  for (int n = 0; n < 500; ++n) {
    body.step(0.005, g);
    REQUIRE(body.position() == Vector3::Zero());
    CHECK(body.centreOfMass().norm() == Approx(radius).epsilon(1e-13));
  }
  // Parallel-axis theorem: the inertia about the pivot.
  const Vector3 c = d.centreOfMass;
  const Matrix3 expected = d.inertia + d.mass * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
  CHECK((body.geometry().inertia - expected).norm() < 1e-14);
}

TEST_CASE("all rotations fixed: a moment does not turn the body", "[rigid][constraints]") {
  BodyDefinition d = box();
  d.fixed[RX] = d.fixed[RY] = d.fixed[RZ] = true;
  d.moment = VectorSeries::constant(Vector3(1.0, 2.0, 3.0));
  d.initial.velocity = Vector3(1.0, 0.0, 0.0);
  RigidBody body(d);
  body.start(0.0, Vector3::Zero());
  for (int n = 0; n < 100; ++n) body.step(0.01, Vector3::Zero());
  CHECK(body.quaternion().coeffs() == Quaternion::Identity().coeffs());
  CHECK(body.position().x() == Approx(2.0).epsilon(1e-12));
}

TEST_CASE("hinged body: a force at the centre of mass acts through its arm", "[rigid][constraints]") {
  // A rod along x hinged about z at the origin, pushed along y at its centre: M = (L/2) F.
  BodyDefinition d;
  d.name = "rod";
  d.mass = 1.0;
  d.centreOfMass = Vector3(0.5, 0.0, 0.0);
  d.inertia = Vector3(1e-4, 1.0 / 12.0, 1.0 / 12.0).asDiagonal();
  d.joint = {JointType::Hinge, Vector3::Zero(), Vector3::UnitZ()};
  d.torsion = {5.0, 3.0, 0.0};
  d.force = VectorSeries::constant(Vector3(0.0, 2.0, 0.0));
  RigidBody body(d);
  body.start(0.0, Vector3::Zero());
  for (int n = 0; n < 4000; ++n) body.step(0.005, Vector3::Zero());
  // Equilibrium k φ = (L/2) F cos φ, the arm turning with the rod.
  double phi = 0.2;
  for (int i = 0; i < 50; ++i) phi -= (5.0 * phi - std::cos(phi)) / (5.0 + std::sin(phi));
  CHECK(body.angle() == Approx(phi).epsilon(1e-9));
}
