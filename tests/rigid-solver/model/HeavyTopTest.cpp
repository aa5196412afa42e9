// The heavy symmetric top of Simo & Wong (1991): inertia diag(5, 5, 1) about the fixed point,
// M g l = 20, tilted 0.05 rad, spinning at 50 rad/s about its symmetry axis. Energy and the vertical
// angular momentum are conserved by the scheme (gravity enters as a discrete gradient); the
// nutation bounds and period are compared with the analytic solution of the Lagrange top, computed
// here from the effective potential (no integrator involved).
#include "rigid-solver/model/RigidBody.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace systole::rigid;

namespace {

const double kI1 = 5.0, kI3 = 1.0, kMgl = 20.0, kTilt = 0.05, kSpin = 50.0;

// A physically realisable top with those values about the pivot: l = 0.1 m, M = 1 kg, g = 200 m/s²
// (inertia about the centre of mass diag(4.99, 4.99, 1)).
const double kMass = 1.0, kArm = 0.1;
const Vector3 kGravity(0.0, 0.0, -kMgl / (kMass * kArm));

BodyDefinition top() {
  BodyDefinition body;
  body.name = "top";
  body.mass = kMass;
  body.centreOfMass = Vector3(0.0, 0.0, kArm);
  body.inertia = Vector3(kI1 - kMass * kArm * kArm, kI1 - kMass * kArm * kArm, kI3).asDiagonal();
  body.joint.type = JointType::Pivot;
  body.initial.rotation = Vector3(kTilt, 0.0, 0.0);
  body.initial.angularVelocity = expMatrix(body.initial.rotation) * Vector3(0.0, 0.0, kSpin);
  return body;
}

// Lagrange top, u = cos θ: with p_ψ = I3 ω3 and p_φ = p_ψ u0 (no initial precession),
//   u̇² = f(u) = (2/I1)(E' - Mgl u)(1 - u²) - (p_φ - p_ψ u)² / I1²,   E' = Mgl u0,
// a cubic with f(u0) = 0; its other roots u1 < u0 < 1 < u3 bound the nutation, whose period is
// T = 4 K(m) / sqrt(A (u3 - u1)), m = (u0 - u1)/(u3 - u1), A = 2 Mgl / I1.
struct Nutation {
  double thetaMin = 0.0, thetaMax = 0.0, period = 0.0;
};

Nutation analyticNutation() {
  using real = long double;
  const real u0 = std::cos(static_cast<real>(kTilt));
  const real a = kI3 * kSpin, b = a * u0, e = kMgl * u0;
  // f(u) = c3 u³ + c2 u² + c1 u + c0
  const real c3 = 2.0L * kMgl / kI1;
  const real c2 = -(2.0L * e / kI1 + a * a / (kI1 * kI1));
  const real c1 = -2.0L * kMgl / kI1 + 2.0L * a * b / (kI1 * kI1);
  // Deflate by (u - u0): f(u) = (u - u0)(c3 u² + q1 u + q0).
  const real q1 = c2 + c3 * u0, q0 = c1 + q1 * u0;
  const real disc = std::sqrt(q1 * q1 - 4.0L * c3 * q0);
  const real u1 = (-q1 - disc) / (2.0L * c3), u3 = (-q1 + disc) / (2.0L * c3);
  const real m = (u0 - u1) / (u3 - u1);
  // K(m) = π / (2 AGM(1, sqrt(1 - m))).
  real x = 1.0L, y = std::sqrt(1.0L - m);
  for (int i = 0; i < 10; ++i) {
    const real mean = 0.5L * (x + y);
    y = std::sqrt(x * y);
    x = mean;
  }
  const real k = std::acos(-1.0L) / (2.0L * x);
  Nutation n;
  n.thetaMin = kTilt;
  n.thetaMax = static_cast<double>(std::acos(u1));
  n.period = static_cast<double>(4.0L * k / std::sqrt(c3 * (u3 - u1)));
  REQUIRE(u3 > 1.0L);
  return n;
}

struct Extremum {
  double time = 0.0, value = 0.0;
};

// Discrete local extrema of a sampled signal, refined by the parabola through three samples.
std::vector<Extremum> extrema(const std::vector<double>& f, double dt, bool maxima) {
  std::vector<Extremum> out;
  for (std::size_t n = 1; n + 1 < f.size(); ++n) {
    const double s = maxima ? 1.0 : -1.0;
    if (!(s * f[n] > s * f[n - 1] && s * f[n] >= s * f[n + 1])) continue;
    const double curvature = f[n - 1] - 2.0 * f[n] + f[n + 1];
    const double offset = 0.5 * (f[n - 1] - f[n + 1]) / curvature;
    out.push_back({(static_cast<double>(n) + offset) * dt,
                   f[n] - 0.25 * (f[n - 1] - f[n + 1]) * offset});
  }
  return out;
}

struct TopRun {
  double energyError = 0.0, momentumError = 0.0; ///< max relative drift over the run
  double highest = 0.0, lowest = 1.0, period = 0.0;
};

// Simulates 2 s (about 3 nutation periods) and measures the nutation from θ(t) = acos(e3·Λ E3).
TopRun simulate(double dt) {
  RigidBody body(top());
  body.start(0.0, kGravity);
  auto energy = [&] { return body.kineticEnergy() + body.potentialEnergy(kGravity); };
  const double e0 = energy(), lz0 = body.angularMomentum().z();
  CHECK(e0 == Approx(0.5 * kI3 * kSpin * kSpin + kMgl * std::cos(kTilt)).epsilon(1e-14));
  TopRun run;
  std::vector<double> theta = {kTilt};
  for (long n = 0; n < std::lround(2.0 / dt); ++n) {
    body.step(dt, kGravity);
    theta.push_back(std::acos(std::min(1.0, body.orientation()(2, 2))));
    run.energyError = std::max(run.energyError, std::abs(energy() - e0) / e0);
    run.momentumError =
        std::max(run.momentumError, std::abs(body.angularMomentum().z() - lz0) / std::abs(lz0));
  }
  const auto maxima = extrema(theta, dt, true), minima = extrema(theta, dt, false);
  REQUIRE(maxima.size() >= 3);
  REQUIRE(minima.size() >= 2);
  for (const auto& e : maxima) run.highest = std::max(run.highest, e.value);
  for (const auto& e : minima) run.lowest = std::min(run.lowest, e.value);
  run.period = (maxima.back().time - maxima.front().time) / static_cast<double>(maxima.size() - 1);
  return run;
}

} // namespace

TEST_CASE("heavy top (Simo & Wong 1991): conservation and nutation against the analytic solution",
          "[rigid][simo-wong][top]") {
  const Nutation exact = analyticNutation();
  const double amplitude = exact.thetaMax - exact.thetaMin;
  const TopRun coarse = simulate(0.001), fine = simulate(0.0005); // 0.05 and 0.025 rad of spin a step
  for (const TopRun& run : {coarse, fine}) {
    INFO("energy error " << run.energyError << ", vertical momentum error " << run.momentumError);
    INFO("theta max " << run.highest << " (analytic " << exact.thetaMax << "), min " << run.lowest
                      << " (analytic " << exact.thetaMin << "), period " << run.period
                      << " s (analytic " << exact.period << " s)");
    CHECK(run.energyError < 1e-12);
    CHECK(run.momentumError < 1e-12);
    CHECK(std::abs(run.highest - exact.thetaMax) < 1e-3 * amplitude);
    CHECK(std::abs(run.lowest - exact.thetaMin) < 1e-3 * amplitude);
    CHECK(run.period == Approx(exact.period).epsilon(1e-3));
  }
  // The remaining period error is the scheme's, second order in Δt.
  const double order = std::log2(std::abs(coarse.period - exact.period) / std::abs(fine.period - exact.period));
  INFO("period error " << coarse.period - exact.period << " -> " << fine.period - exact.period
                       << ", order " << order);
  CHECK(order == Approx(2.0).margin(0.25));
}
