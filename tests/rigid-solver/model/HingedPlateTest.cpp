// A plate hinged along one edge: torsion spring under a constant moment (equilibrium angle and
// period), a pendulum under gravity (energy and the elliptic-integral period), and stops reached
// and held.
#include "rigid-solver/model/RigidBody.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace systole::rigid;

namespace {

const double kPi = std::acos(-1.0);
const double kLength = 1.0, kThickness = 0.05, kWidth = 0.5, kMass = 2.0;

// Hinged about z through the origin; the plate spans x in [0, L].
BodyDefinition plate() {
  BodyDefinition body;
  body.name = "plate";
  body.mass = kMass;
  body.centreOfMass = Vector3(0.5 * kLength, 0.0, 0.0);
  body.inertia = Vector3(kMass * (kThickness * kThickness + kWidth * kWidth) / 12.0,
                         kMass * (kLength * kLength + kWidth * kWidth) / 12.0,
                         kMass * (kLength * kLength + kThickness * kThickness) / 12.0)
                     .asDiagonal();
  body.joint = {JointType::Hinge, Vector3::Zero(), Vector3::UnitZ()};
  return body;
}

double hingeInertia() {
  return kMass * (kLength * kLength + kThickness * kThickness) / 12.0 + kMass * 0.25 * kLength * kLength;
}

struct Trace {
  std::vector<double> angle, rate;
  std::vector<bool> onStop;
};

Trace run(RigidBody& body, double dt, long steps, const Vector3& gravity = Vector3::Zero()) {
  Trace t;
  for (long n = 0; n < steps; ++n) {
    body.step(dt, gravity);
    t.angle.push_back(body.angle());
    t.rate.push_back(body.state().hinge.rate);
    t.onStop.push_back(body.state().onStop);
  }
  return t;
}

// Mean spacing of the upward crossings of `level` (linear interpolation) [s].
double crossingPeriod(const std::vector<double>& f, double level, double dt) {
  std::vector<double> times;
  for (std::size_t n = 0; n + 1 < f.size(); ++n)
    if (f[n] < level && f[n + 1] >= level)
      times.push_back((static_cast<double>(n) + (level - f[n]) / (f[n + 1] - f[n]) + 1.0) * dt);
  REQUIRE(times.size() >= 3);
  return (times.back() - times.front()) / static_cast<double>(times.size() - 1);
}

} // namespace

TEST_CASE("hinged plate: torsion spring under a constant moment, equilibrium angle and period",
          "[rigid][hinge]") {
  const double k = 10.0, moment = 2.0, equilibrium = moment / k;
  const double omega = std::sqrt(k / hingeInertia()), period = 2.0 * kPi / omega;

  SECTION("undamped: oscillates about M/k with the period sqrt(I/k), energy conserved") {
    BodyDefinition d = plate();
    d.torsion.stiffness = k;
    d.moment = VectorSeries::constant(Vector3(0.0, 0.0, moment));
    RigidBody body(d);
    body.start(0.0, Vector3::Zero());
    const double dt = period / 200.0;
    const Trace t = run(body, dt, 2000);
    // The scheme is the trapezoidal rule here: its discrete period is 2π Δt / (2 atan(ωΔt/2)).
    const double discrete = 2.0 * kPi * dt / (2.0 * std::atan(0.5 * omega * dt));
    const double measured = crossingPeriod(t.angle, equilibrium, dt);
    double highest = 0.0;
    for (double a : t.angle) highest = std::max(highest, a);
    INFO("period " << measured << " s, analytic " << period << " s, scheme " << discrete
                   << " s; largest angle " << highest << " (2 M/k = " << 2 * equilibrium << ")");
    CHECK(measured == Approx(discrete).epsilon(1e-6));
    CHECK(measured == Approx(period).epsilon(2e-4));
    CHECK(highest == Approx(2.0 * equilibrium).epsilon(1e-3)); // sampled peak
    // Energy with the work of the constant moment: ½ I φ̇² + ½ k φ² - M φ.
    const double energy = body.kineticEnergy() + body.potentialEnergy(Vector3::Zero()) - moment * body.angle();
    CHECK(std::abs(energy) < 1e-12);
  }

  SECTION("damped: settles at the equilibrium angle M/k") {
    BodyDefinition d = plate();
    d.torsion = {k, 2.0 * 0.3 * std::sqrt(k * hingeInertia()), 0.0}; // damping ratio 0.3
    d.moment = VectorSeries::constant(Vector3(0.0, 0.0, moment));
    RigidBody body(d);
    body.start(0.0, Vector3::Zero());
    const Trace t = run(body, period / 50.0, 2500);
    INFO("final angle " << t.angle.back() << ", M/k " << equilibrium);
    CHECK(t.angle.back() == Approx(equilibrium).epsilon(1e-10));
    CHECK(std::abs(t.rate.back()) < 1e-9);
  }
}

TEST_CASE("hinged plate: a pendulum under gravity keeps its energy and the elliptic period",
          "[rigid][hinge]") {
  // Released horizontal: swings ±90° about the bottom. T = 4 sqrt(I / (m g d)) K(sin²(π/4)).
  const Vector3 g(0.0, -9.81, 0.0);
  RigidBody body(plate());
  body.start(0.0, g);
  const double e0 = body.kineticEnergy() + body.potentialEnergy(g);
  const double dt = 0.002;
  const Trace t = run(body, dt, 3000, g);
  const double e1 = body.kineticEnergy() + body.potentialEnergy(g);
  double x = 1.0, y = std::sqrt(0.5); // AGM for K(m = 1/2)
  for (int i = 0; i < 10; ++i) {
    const double mean = 0.5 * (x + y);
    y = std::sqrt(x * y);
    x = mean;
  }
  const double period = 4.0 * std::sqrt(hingeInertia() / (kMass * 9.81 * 0.5 * kLength)) * kPi / (2.0 * x);
  const double measured = crossingPeriod(t.angle, -0.5 * kPi, dt);
  const double scale = kMass * 9.81 * 0.5 * kLength; // the swing's potential energy range
  INFO("energy drift " << (e1 - e0) / scale << " of m g d, period " << measured << " s, analytic "
                       << period << " s");
  CHECK(std::abs(e1 - e0) < 1e-12 * scale);
  CHECK(measured == Approx(period).epsilon(1e-4));
}

TEST_CASE("hinged plate: stops are reached and held, and released when the moment reverses",
          "[rigid][hinge][stops]") {
  const double k = 10.0;
  BodyDefinition d = plate();
  d.torsion.stiffness = k;
  d.stops = {-0.05, 0.1, 0.0};
  // Pushes open (equilibrium 0.2, beyond the stop) until t = 1, then closed (equilibrium -0.2).
  d.moment = VectorSeries::table({0.0, 1.0, 1.05}, {Vector3(0, 0, 2), Vector3(0, 0, 2), Vector3(0, 0, -2)});
  RigidBody body(d);
  body.start(0.0, Vector3::Zero());
  const double dt = 0.002;
  const Trace t = run(body, dt, 1000);
  long firstOpen = -1, firstClosed = -1;
  for (long n = 0; n < 1000; ++n) {
    REQUIRE(std::isfinite(t.angle[n]));
    CHECK(t.angle[n] <= 0.1);
    CHECK(t.angle[n] >= -0.05);
    if (firstOpen < 0 && t.angle[n] == 0.1) firstOpen = n;
    if (firstClosed < 0 && t.angle[n] == -0.05) firstClosed = n;
  }
  INFO("open stop at step " << firstOpen << ", closed stop at step " << firstClosed);
  REQUIRE(firstOpen > 0);
  REQUIRE(firstClosed > 0);
  // Held on the open stop until the moment falls below the spring torque k·0.1 = 1 (t ≈ 1.0125 s).
  for (long n = firstOpen; n < 500; ++n) {
    CHECK(t.angle[n] == 0.1);
    CHECK(t.rate[n] == 0.0);
    CHECK(t.onStop[n]);
  }
  CHECK(firstClosed * dt > 1.0125);
  for (long n = firstClosed; n < 1000; ++n) {
    CHECK(t.angle[n] == -0.05);
    CHECK(t.rate[n] == 0.0);
  }
}

TEST_CASE("hinged plate: a bouncing stop (restitution 0.5) stays bounded and comes to rest",
          "[rigid][hinge][stops]") {
  BodyDefinition d = plate();
  d.stops = {-1.0, 0.3, 0.5};
  d.moment = VectorSeries::constant(Vector3(0.0, 0.0, 2.0));
  RigidBody body(d);
  body.start(0.0, Vector3::Zero());
  const double dt = 0.001;
  const Trace t = run(body, dt, 3000);
  long impact = -1;
  double before = 0.0;
  for (long n = 0; n < 3000 && impact < 0; ++n) {
    if (t.onStop[n]) impact = n;
    else before = t.rate[n];
  }
  REQUIRE(impact > 0);
  INFO("rate before impact " << before << ", after " << t.rate[impact]);
  CHECK(t.rate[impact] < 0.0);
  CHECK(std::abs(t.rate[impact]) == Approx(0.5 * before).epsilon(0.05));
  for (double a : t.angle) CHECK(a <= 0.3);
  // Each bounce loses 3/4 of its energy: after 3 s it rests on the stop to within what one step
  // of the pressing moment adds (rate Δt M / I, a bounce of e times that).
  const double oneStep = dt * 2.0 / hingeInertia();
  CHECK(t.angle.back() > 0.3 - oneStep * dt);
  CHECK(std::abs(t.rate.back()) < oneStep);
}

TEST_CASE("two fixed rotations make a hinge through the centre of mass; free fall is exact",
          "[rigid][hinge]") {
  BodyDefinition d = plate();
  d.joint = {};
  d.fixed[RX] = d.fixed[RY] = true;
  d.initial.angularVelocity = Vector3(0.0, 0.0, 3.0);
  d.initial.velocity = Vector3(1.0, 2.0, 0.0);
  RigidBody body(d);
  const Vector3 g(0.0, -9.81, 0.0);
  body.start(0.0, g);
  const Trace t = run(body, 0.01, 100, g);
  const double time = 1.0;
  const Vector3 expected = d.centreOfMass + d.initial.velocity * time + 0.5 * g * time * time;
  CHECK((body.position() - expected).norm() < 1e-12);
  CHECK(body.angle() == Approx(3.0 * time).epsilon(1e-12));
  CHECK((body.angularVelocity() - Vector3(0.0, 0.0, 3.0)).norm() < 1e-12);
}
