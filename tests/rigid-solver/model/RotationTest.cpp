// The exponential map and its companions.
#include "rigid-solver/model/Rotation.hpp"

#include <catch2/catch.hpp>

using namespace systole::rigid;

TEST_CASE("exp and log of rotation vectors are inverse, matrix and quaternion agree", "[rigid]") {
  for (const Vector3& theta : {Vector3(0.3, -1.2, 2.0), Vector3(1e-9, 2e-9, -1e-9),
                               Vector3(0.0, 0.0, 3.1), Vector3(1e-5, 0.0, 0.0)}) {
    const Quaternion q = expQuaternion(theta);
    CHECK(std::abs(q.norm() - 1.0) < 1e-15);
    CHECK((q.toRotationMatrix() - expMatrix(theta)).norm() < 1e-15);
    CHECK((logQuaternion(q) - theta).norm() < 1e-14 * (1.0 + theta.norm()));
    const Matrix3 r = expMatrix(theta);
    CHECK((r.transpose() * r - Matrix3::Identity()).norm() < 1e-15);
  }
}

TEST_CASE("the right Jacobian is the derivative of the exponential map", "[rigid]") {
  const Vector3 theta(0.4, -0.7, 1.1), delta(1e-7, -2e-7, 1.5e-7);
  // exp(θ)ᵀ exp(θ + δ) = exp(hat(T δ)) + O(δ²)
  const Matrix3 relative = expMatrix(theta).transpose() * expMatrix(theta + delta);
  const Vector3 measured = logQuaternion(Quaternion(relative));
  CHECK((measured - rightJacobian(theta) * delta).norm() < 1e-13);
}

TEST_CASE("the Cayley factor turns the rotation vector into a midpoint identity", "[rigid]") {
  const Vector3 theta(0.5, 0.2, -0.9), x0(0.3, -1.0, 2.0);
  const Vector3 x1 = expMatrix(theta) * x0;
  const Vector3 w = cayleyFactor(theta.norm()) * theta;
  CHECK((x1 - x0 - w.cross(0.5 * (x0 + x1))).norm() < 1e-15);
}
