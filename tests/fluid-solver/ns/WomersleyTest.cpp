// Womersley flow: pulsatile flow driven by an oscillating pressure drop Δp cos(ωt) between
// parallel plates (half-width a, rigid walls), against the analytic solution
//   u(y, t) = Re{ G/(iωρ) [1 − cosh(k (y − a)) / cosh(k a)] e^{iωt} },  k² = iω/ν,  G = Δp/L,
// here at Womersley number α = a √(ω/ν) = 4, in the range of arterial flow. The flow starts from the
// analytic field at t = 0 and runs one period with BDF2 (pressure inlet and outlet, Navier–Stokes
// with Newton; convection vanishes for this flow), BDF2 from the first step (the exact field one
// step back). Asserted: the error after one period is below 1 % of the peak velocity, and it falls
// with Δt at an order ≥ 1.5. Measured (h = 0.05): 4.53e-3, 1.53e-3, 4.97e-4 at T/20, T/40, T/80,
// ratios 2.97 and 3.07, i.e. order 1.6 rising toward BDF2's 2: at ω Δt = 0.16 the next (Δt³) term
// of the BDF2 phase error is still a third of the leading one. The spatial part (P2, h = 0.05) is
// ~4e-5, below these. Asserting 2.0 would need ~300 steps per run, too slow for CI.
// Planar rather than the circular tube: the same physics with an exact 2D solution; the
// tube version needs Bessel functions of complex argument and a 3D mesh too slow for CI.
#include "tests/fluid-solver/ns/FlowSetups.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <catch2/catch.hpp>

#include <complex>
#include <cstdio>

using namespace systole::fluid::ns;
using Kind = BoundaryCondition::Kind;

namespace {

constexpr double kHalfWidth = 0.5, kLength = 1.0, kDensity = 1.0, kOmega = 2 * M_PI,
                 kAmplitude = 1.0; // Δp [Pa]
const double kNu = kHalfWidth * kHalfWidth * kOmega / 16.0; // α = 4

double exact(double y, double t) {
  using C = std::complex<double>;
  const C i(0, 1);
  const C k = std::sqrt(i * kOmega / kNu);
  const double G = kAmplitude / kLength;
  const C profile = G / (i * kOmega * kDensity) *
                    (1.0 - std::cosh(k * (y - kHalfWidth)) / std::cosh(k * kHalfWidth));
  return (profile * std::exp(i * kOmega * t)).real();
}

// Max nodal error after one period, relative to the peak velocity of the exact solution.
double periodError(int steps, double h) {
  NavierStokesSettings settings;
  settings.scheme = TimeScheme::Bdf2;
  settings.density = kDensity;
  settings.viscosity = kNu * kDensity;
  BoundaryCondition in = test::condition("inlet", Kind::PressureInlet);
  in.time.kind = TimeFunction::Kind::Sine;
  in.time.value = 0.0;
  in.time.amplitude = kAmplitude;
  in.time.period = 2 * M_PI / kOmega;
  in.time.phase = M_PI / 2; // cos
  settings.boundaries = {in, test::condition("outlet", Kind::TractionFree),
                         test::condition("top", Kind::Wall), test::condition("bottom", Kind::Wall)};
  NavierStokesSolver solver(test::channel2d(kLength, 2 * kHalfWidth, h), settings);
  FlowState state = solver.state();
  const Eigen::Matrix3Xd x = solver.space().nodePositions(state.vertices);
  for (int node = 0; node < x.cols(); ++node) state.velocity(0, node) = exact(x(1, node), 0.0);
  // BDF2 from the first step, with the exact field one step back: no first-order start-up.
  const double dt = 1.0 / steps;
  state.previousVelocity = state.velocity;
  for (int node = 0; node < x.cols(); ++node) state.previousVelocity(0, node) = exact(x(1, node), -dt);
  state.previousDt = dt;
  solver.setState(state);
  for (int n = 0; n < steps; ++n) solver.step(dt);
  double error = 0.0, peak = 0.0;
  for (int node = 0; node < x.cols(); ++node) {
    const double u = exact(x(1, node), solver.state().time);
    error = std::max(error, std::abs(solver.state().velocity(0, node) - u));
    error = std::max(error, std::abs(solver.state().velocity(1, node)));
  }
  for (int k = 0; k <= 100; ++k)
    for (int j = 0; j < 20; ++j) peak = std::max(peak, std::abs(exact(k * 0.01, j * 0.05)));
  return error / peak;
}

} // namespace

TEST_CASE("Womersley: pulsatile flow matches the analytic solution and converges in time") {
  const double coarse = periodError(40, 0.05), fine = periodError(80, 0.05);
  const double order = std::log2(coarse / fine);
  std::printf("Womersley alpha 4: relative error %.3e (dt T/40), %.3e (T/80), order %.2f\n", coarse,
              fine, order);
  CHECK(fine < 0.01);
  CHECK(order >= 1.5);
}
