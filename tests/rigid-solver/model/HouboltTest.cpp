// Houbolt's scheme on the single-DOF oscillator ü + ω² u = 0: period elongation and amplitude
// decay against the roots of the scheme's characteristic equation, computed here independently of
// the integrator, and the second-order convergence of the phase error.
#include "rigid-solver/model/Houbolt.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <vector>

using namespace systole::rigid;

namespace {

const double kPi = std::acos(-1.0);

// Undamped Houbolt step: (2 + Ω²) u_{n+1} - 5 u_n + 4 u_{n-1} - u_{n-2} = 0, so the amplification
// factors λ solve (2 + Ω²) λ³ - 5 λ² + 4 λ - 1 = 0. The principal pair ρ e^{±iθ} carries the
// oscillation: numerical period 2π Δt / θ, amplitude ratio per numerical cycle ρ^{2π/θ}.
struct Principal {
  double rho = 0.0, theta = 0.0;
};

Principal principalRoots(double Omega) {
  const double lead = 2.0 + Omega * Omega;
  Eigen::Matrix3d companion;
  companion << 5.0 / lead, -4.0 / lead, 1.0 / lead, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0;
  const Eigen::EigenSolver<Eigen::Matrix3d> solver(companion);
  Principal p;
  for (int i = 0; i < 3; ++i) {
    const std::complex<double> root = solver.eigenvalues()[i];
    if (root.imag() > 0.0) p = {std::abs(root), std::arg(root)};
  }
  REQUIRE(p.theta > 0.0);
  return p;
}

std::vector<double> oscillate(double omega, double dt, long steps, double u0 = 1.0) {
  HouboltCoefficients c;
  c.mass = 1.0;
  c.stiffness = Vector3(omega * omega, 0.0, 0.0);
  const Houbolt scheme(c);
  HouboltState s = scheme.start(Vector3(u0, 0.0, 0.0), Vector3::Zero(), Vector3::Zero());
  std::vector<double> u = {s.u.x()};
  for (long n = 0; n < steps; ++n) {
    scheme.step(s, dt, Vector3::Zero());
    u.push_back(s.u.x());
  }
  return u;
}

// Measured from the trajectory: once the spurious root has died out, u_{n+1} = 2ρcosθ u_n - ρ² u_{n-1};
// least squares over [first, last) gives ρ and θ.
Principal fitRecurrence(const std::vector<double>& u, std::size_t first, std::size_t last) {
  Eigen::MatrixXd a(last - first, 2);
  Eigen::VectorXd b(last - first);
  for (std::size_t n = first; n < last; ++n) {
    a(n - first, 0) = u[n];
    a(n - first, 1) = -u[n - 1];
    b(n - first) = u[n + 1];
  }
  const Eigen::Vector2d c = a.colPivHouseholderQr().solve(b);
  const double rho = std::sqrt(c[1]);
  return {rho, std::acos(c[0] / (2.0 * rho))};
}

// Times of the downward zero crossings, by cubic interpolation through 4 samples.
std::vector<double> downCrossings(const std::vector<double>& u, double dt) {
  std::vector<double> times;
  for (std::size_t n = 1; n + 2 < u.size(); ++n) {
    if (!(u[n] > 0.0 && u[n + 1] <= 0.0)) continue;
    auto lagrange = [&](double s) { // s in steps from n - 1
      double value = 0.0;
      for (int i = 0; i < 4; ++i) {
        double w = 1.0;
        for (int j = 0; j < 4; ++j)
          if (j != i) w *= (s - j) / (i - j);
        value += w * u[n - 1 + i];
      }
      return value;
    };
    double lo = 1.0, hi = 2.0;
    for (int k = 0; k < 60; ++k) ((lagrange(0.5 * (lo + hi)) > 0.0) ? lo : hi) = 0.5 * (lo + hi);
    times.push_back((static_cast<double>(n) - 1.0 + 0.5 * (lo + hi)) * dt);
  }
  return times;
}

} // namespace

TEST_CASE("Houbolt: period elongation and amplitude decay match the characteristic roots",
          "[rigid][houbolt]") {
  for (double ratio : {0.05, 0.1}) {
    const double period = 1.0, omega = 2.0 * kPi / period, dt = ratio * period;
    const Principal theory = principalRoots(omega * dt);
    const double elongation = omega * dt / theory.theta - 1.0;
    const double decay = 1.0 - std::pow(theory.rho, 2.0 * kPi / theory.theta);

    const long steps = 400;
    const std::vector<double> u = oscillate(omega, dt, steps);
    const Principal measured = fitRecurrence(u, 100, steps - 1);
    const double measuredElongation = omega * dt / measured.theta - 1.0;
    const double measuredDecay = 1.0 - std::pow(measured.rho, 2.0 * kPi / measured.theta);
    // The period again, from zero crossings (no model of the signal at all).
    const std::vector<double> crossings = downCrossings(u, dt);
    REQUIRE(crossings.size() >= 10);
    const double crossingPeriod =
        (crossings.back() - crossings[2]) / static_cast<double>(crossings.size() - 3);

    INFO("Δt/T " << ratio << ": PE theory " << elongation << " measured " << measuredElongation
                 << " (zero crossings " << crossingPeriod / period - 1.0 << "); AD per cycle theory "
                 << decay << " measured " << measuredDecay);
    CHECK(measuredElongation == Approx(elongation).epsilon(1e-8));
    CHECK(measuredDecay == Approx(decay).epsilon(1e-8));
    CHECK(crossingPeriod / period - 1.0 == Approx(elongation).epsilon(2e-3));
    // Houbolt's signature: a few % longer period and strong damping already at 10 steps a cycle.
    CHECK(elongation > 0.0);
    CHECK(decay > 0.0);
  }
}

TEST_CASE("Houbolt: the characteristic roots have the published small-step asymptotics",
          "[rigid][houbolt]") {
  // Houbolt's leading error terms as Ω = ωΔt -> 0, period elongation 11 Ω²/24 and algorithmic
  // damping ratio Ω³/2 (as tabulated in Hughes, The Finite Element Method, 1987, ch. 9): ties the
  // characteristic equation above to the published analysis of the scheme.
  const double Omega = 0.01;
  const Principal p = principalRoots(Omega);
  CHECK((Omega / p.theta - 1.0) / (Omega * Omega) == Approx(11.0 / 24.0).epsilon(1e-3));
  CHECK(-std::log(p.rho) / p.theta / std::pow(Omega, 3) == Approx(0.5).epsilon(1e-3));
}

TEST_CASE("Houbolt: the phase error converges at second order", "[rigid][houbolt]") {
  // u = cos(ωt): the crossing near t = 4.25 T, compared with the exact one.
  const double omega = 2.0 * kPi;
  std::vector<double> errors;
  for (double dt : {0.02, 0.01, 0.005, 0.0025}) {
    const long steps = std::lround(4.5 / dt);
    const std::vector<double> crossings = downCrossings(oscillate(omega, dt, steps), dt);
    REQUIRE(crossings.size() >= 5);
    errors.push_back(omega * std::abs(crossings[4] - 4.25)); // phase error [rad]
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    INFO("phase error " << errors[i - 1] << " -> " << errors[i] << ", order " << order);
    CHECK(order == Approx(2.0).margin(0.05));
  }
}

TEST_CASE("Houbolt: consistent start-up, exact for uniform acceleration, also after a step change",
          "[rigid][houbolt]") {
  HouboltCoefficients c;
  c.mass = 2.0;
  c.fixed = {false, false, true};
  const Houbolt scheme(c);
  // Constant force from rest at velocity v0: u = v0 t + F t² / (2m), a quadratic: exact.
  const Vector3 force(3.0, -1.0, 5.0), v0(0.5, 2.0, 0.0);
  HouboltState s = scheme.start(Vector3::Zero(), v0, force);
  const double dt = 0.1;
  for (int n = 1; n <= 50; ++n) {
    scheme.step(s, dt, force);
    const double t = n * dt;
    for (int i = 0; i < 2; ++i) {
      CHECK(s.u[i] == Approx(v0[i] * t + force[i] * t * t / 4.0).epsilon(1e-12));
      CHECK(s.velocity[i] == Approx(v0[i] + force[i] * t / 2.0).margin(1e-11));
    }
    CHECK(s.u.z() == 0.0); // fixed axis
  }
  // A changed step rebuilds the history from (u, u̇, ü): still exact for the quadratic.
  const double t0 = 5.0;
  for (int n = 1; n <= 10; ++n) {
    scheme.step(s, 0.03, force);
    const double t = t0 + n * 0.03;
    CHECK(s.u.x() == Approx(v0.x() * t + force.x() * t * t / 4.0).epsilon(1e-12));
  }
}

TEST_CASE("Houbolt: a damped spring under constant force settles at F/K", "[rigid][houbolt]") {
  HouboltCoefficients c;
  c.mass = 1.0;
  c.stiffness = Vector3(100.0, 100.0, 100.0);
  c.damping = Vector3(20.0, 20.0, 20.0); // critical
  const Houbolt scheme(c);
  HouboltState s = scheme.start(Vector3::Zero(), Vector3::Zero(), Vector3::Zero());
  const Vector3 force(1.0, -2.0, 0.5);
  for (int n = 0; n < 2000; ++n) scheme.step(s, 0.01, force);
  CHECK((s.u - force / 100.0).norm() < 1e-12);
  CHECK(s.velocity.norm() < 1e-10);
}
