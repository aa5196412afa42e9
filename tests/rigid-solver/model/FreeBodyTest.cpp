// Simo–Wong on the torque-free rigid body: energy and spatial angular momentum conserved to
// round-off over 10^4 steps, and second-order accuracy against an RK4 reference.
#include "rigid-solver/model/SimoWong.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace systole::rigid;

namespace {

// An asymmetric body spinning close to its unstable intermediate axis: it tumbles, the hardest
// free motion to integrate.
Matrix3 inertia() {
  Matrix3 j;
  j << 3.0, 0.2, 0.1, 0.2, 2.0, 0.3, 0.1, 0.3, 1.0;
  return j;
}

const MidpointTorque kNoTorque = [](const Matrix3&, const Vector3&) { return Vector3::Zero(); };

// The reference: q̇ = ½ q ⊗ (0, W), J Ẇ = -W × J W by classical RK4 on the quaternion (an independent
// formulation: no exponential map, no Newton iteration), renormalised each step.
RotationState rk4(RotationState s, const Matrix3& j, double dt, long steps) {
  const Matrix3 inverse = j.inverse();
  auto derivative = [&](const Eigen::Vector4d& q, const Vector3& w, Eigen::Vector4d& dq, Vector3& dw) {
    const Quaternion qq(q[0], q[1], q[2], q[3]), omega(0.0, w.x(), w.y(), w.z());
    const Quaternion product = qq * omega;
    dq << 0.5 * product.w(), 0.5 * product.x(), 0.5 * product.y(), 0.5 * product.z();
    dw = -inverse * w.cross(j * w);
  };
  Eigen::Vector4d q(s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z());
  Vector3 w = s.bodyAngularVelocity;
  for (long n = 0; n < steps; ++n) {
    Eigen::Vector4d k1q, k2q, k3q, k4q;
    Vector3 k1w, k2w, k3w, k4w;
    derivative(q, w, k1q, k1w);
    derivative(q + 0.5 * dt * k1q, w + 0.5 * dt * k1w, k2q, k2w);
    derivative(q + 0.5 * dt * k2q, w + 0.5 * dt * k2w, k3q, k3w);
    derivative(q + dt * k3q, w + dt * k3w, k4q, k4w);
    q += dt / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
    w += dt / 6.0 * (k1w + 2.0 * k2w + 2.0 * k3w + k4w);
    q.normalize();
  }
  s.orientation = Quaternion(q[0], q[1], q[2], q[3]);
  s.bodyAngularVelocity = w;
  return s;
}

RotationState initial() {
  RotationState s;
  s.orientation = expQuaternion(Vector3(0.3, -0.2, 0.5));
  s.bodyAngularVelocity = Vector3(0.05, 2.0, 0.1);
  return s;
}

} // namespace

TEST_CASE("Simo-Wong: a free body conserves energy and angular momentum over 1e4 steps",
          "[rigid][simo-wong]") {
  const Matrix3 j = inertia();
  RotationState s = initial();
  auto energy = [&](const RotationState& r) {
    return 0.5 * r.bodyAngularVelocity.dot(j * r.bodyAngularVelocity);
  };
  auto momentum = [&](const RotationState& r) {
    return Vector3(r.orientation.toRotationMatrix() * (j * r.bodyAngularVelocity));
  };
  const double e0 = energy(s);
  const Vector3 pi0 = momentum(s);
  double worstEnergy = 0.0, worstMomentum = 0.0;
  int maxIterations = 0;
  double widestTurn = 0.0; // largest angle between W(t) and W(0) [rad]
  const Vector3 w0 = s.bodyAngularVelocity;
  const double dt = 0.01; // 0.02 rad per step; t = 100 s covers several tumbles
  for (int n = 0; n < 10000; ++n) {
    maxIterations = std::max(maxIterations, simoWongStep(s, dt, j, kNoTorque));
    worstEnergy = std::max(worstEnergy, std::abs(energy(s) - e0) / e0);
    worstMomentum = std::max(worstMomentum, (momentum(s) - pi0).norm() / pi0.norm());
    const Vector3 w = s.bodyAngularVelocity;
    widestTurn = std::max(widestTurn, std::atan2(w.cross(w0).norm(), w.dot(w0)));
  }
  INFO("max relative energy error " << worstEnergy << ", momentum error " << worstMomentum
                                    << ", Newton iterations <= " << maxIterations
                                    << ", widest turn of W " << widestTurn << " rad");
  CHECK(worstEnergy < 1e-12);
  CHECK(worstMomentum < 1e-12);
  CHECK(std::abs(s.orientation.norm() - 1.0) < 1e-15);
  CHECK(maxIterations <= 6); // quadratic convergence from the explicit guess
  // It did tumble: in body axes the spin flipped over (W turned by more than 90°).
  CHECK(widestTurn > 2.0);
}

TEST_CASE("Simo-Wong: second-order accurate against an RK4 reference", "[rigid][simo-wong]") {
  const Matrix3 j = inertia();
  const double end = 2.0;
  const RotationState reference = rk4(initial(), j, 1e-4, 20000);
  std::vector<double> errors;
  for (double dt : {0.04, 0.02, 0.01, 0.005}) {
    RotationState s = initial();
    for (long n = 0; n < std::lround(end / dt); ++n) simoWongStep(s, dt, j, kNoTorque);
    const Quaternion relative = reference.orientation.conjugate() * s.orientation;
    errors.push_back(logQuaternion(relative).norm() +
                     (s.bodyAngularVelocity - reference.bodyAngularVelocity).norm());
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    INFO("error " << errors[i - 1] << " -> " << errors[i] << ", order " << order);
    CHECK(order == Approx(2.0).margin(0.1));
  }
}
