// Generalized-α (Chung & Hulbert 1993) on the Turek–Hron bar and flag.
//  - CSM3 (the bar released under gravity 2 m/s², h = 10 mm Tri6, Δt = 5 ms, about 2.7 periods)
//    runs for ρ∞ = 0, 0.5, 0.8, 1 and keeps the first mode: the frequency within 1 % of
//    Newmark's; ρ∞ < 1 damps only the high frequencies.
//  - Energy: with ρ∞ = 1 the total energy ½ vᵀMv + W(u) - f_g·u stays within 1e-4 of the
//    largest kinetic energy over 1 s, like Newmark's (measured 4.4e-5 and 4.8e-5); ρ∞ = 0.5 loses
//    more than 2e-4 of it (measured 3.8e-4).
//  - Order: the displacement at t = 0.2 s converges as Δt² for ρ∞ = 0.8 (observed order from
//    Δt = 20, 10, 5, 2.5 ms asserted ≥ 1.8).
//  - The flag (the bar's free boundary, group `interface`) under a sudden uniform follower
//    pressure of 5 and 30 Pa, Δt = 20 ms: every ρ∞ runs (before the predictor fix, ρ∞ < 1 made
//    the tangent indefinite within 4 steps) and the tip's axial displacement stays within the
//    bound of a suddenly applied load, 0 to 2 × the static one (dissipation only lowers it).
#include "tests/solid-solver/fe/TurekHronCsm3.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <map>

using namespace systole;
using namespace systole::solid;

namespace {

const fem::Mesh& barMesh(double h) {
  static std::map<double, fem::Mesh> meshes;
  auto it = meshes.find(h);
  if (it == meshes.end())
    it = meshes.emplace(h, fem::generateGmshMesh(SYSTOLE_SOURCE_DIR "/meshes/solid/turek-hron-csm.geo", 2, h)).first;
  return it->second;
}

// The CSM bar (μ = 0.5e6, ν = 0.4, ρ = 1000), clamped on its arc.
SolidModel barModel(double h) {
  const double mu = 0.5e6, nu = 0.4;
  SolidModel model(barMesh(h), {MaterialLaw::StVenantKirchhoff, 2 * mu * (1 + nu), nu, 1000});
  model.fixGroup("clamp", 0, 0.0);
  model.fixGroup("clamp", 1, 0.0);
  return model;
}

IntegratorSettings schemeOf(double rho) {
  IntegratorSettings settings;
  settings.scheme = rho < 0 ? TimeScheme::Newmark : TimeScheme::GeneralizedAlpha;
  settings.spectralRadius = std::max(rho, 0.0);
  return settings;
}

const char* nameOf(double rho) { return rho < 0 ? "Newmark" : "generalized-alpha"; }

struct EnergyHistory {
  double largestKinetic = 0, largestDrift = 0, finalDrift = 0;
};

// CSM3 to `end`; energy relative to its start (0: at rest, undeformed). rho < 0: Newmark.
EnergyHistory csm3Energy(double rho, double dt, double end) {
  SolidModel model = barModel(0.01);
  model.setGravity(Eigen::Vector2d(0, -2.0));
  TimeIntegrator integrator(model, schemeOf(rho));
  fem::SparseMatrix M(model.pattern());
  model.massMatrix(M);
  Eigen::VectorXd Mv, fg;
  EnergyHistory history;
  const int steps = static_cast<int>(std::lround(end / dt));
  for (int n = 0; n < steps; ++n) {
    integrator.step(dt);
    const auto& s = integrator.state();
    M.multiply(s.v, Mv);
    model.externalForce(s.u, 1.0, fg); // gravity: a dead load, potential -f_g·u
    const double kinetic = 0.5 * s.v.dot(Mv);
    const double total = kinetic + model.strainEnergy(s.u) - fg.dot(s.u);
    history.largestKinetic = std::max(history.largestKinetic, kinetic);
    history.largestDrift = std::max(history.largestDrift, std::abs(total));
    history.finalDrift = total;
  }
  std::cout << "CSM3 energy, " << nameOf(rho) << " rho " << rho << ", dt " << dt << " to " << end
            << " s: largest |E - E0| / largest kinetic " << history.largestDrift / history.largestKinetic
            << ", final " << history.finalDrift / history.largestKinetic << "\n";
  return history;
}

Eigen::VectorXd csm3Displacement(double rho, double dt, double end) {
  SolidModel model = barModel(0.01);
  model.setGravity(Eigen::Vector2d(0, -2.0));
  TimeIntegrator integrator(model, schemeOf(rho));
  const int steps = static_cast<int>(std::lround(end / dt));
  for (int n = 0; n < steps; ++n) integrator.step(dt);
  return integrator.state().u;
}

} // namespace

TEST_CASE("generalized-alpha CSM3: every spectral radius keeps the first mode's frequency") {
  const auto newmark = test::runCsm3(0.01, 0.005, 2.5, TimeScheme::Newmark, 1.0);
  for (double rho : {0.0, 0.5, 0.8, 1.0}) {
    INFO("rho = " << rho);
    const auto alpha = test::runCsm3(0.01, 0.005, 2.5, TimeScheme::GeneralizedAlpha, rho);
    CHECK(alpha.frequency == Approx(newmark.frequency).epsilon(0.01));
    CHECK(alpha.amplitude == Approx(newmark.amplitude).epsilon(0.02));
  }
}

TEST_CASE("generalized-alpha CSM3: rho = 1 conserves energy like Newmark, rho < 1 dissipates") {
  const EnergyHistory newmark = csm3Energy(-1, 0.005, 1.0);
  const EnergyHistory one = csm3Energy(1.0, 0.005, 1.0);
  const EnergyHistory half = csm3Energy(0.5, 0.005, 1.0);
  CHECK(newmark.largestDrift < 1e-4 * newmark.largestKinetic);
  CHECK(one.largestDrift < 1e-4 * one.largestKinetic);
  // What ρ∞ = 0.5 takes out is the high modes' share (the first mode keeps its amplitude, see
  // above): small, but several times the conserving schemes' fluctuation.
  CHECK(half.finalDrift < -2e-4 * half.largestKinetic);
}

TEST_CASE("generalized-alpha rho = 0.8 converges at second order in the time step") {
  const double end = 0.2;
  std::vector<Eigen::VectorXd> u;
  for (double dt : {0.02, 0.01, 0.005, 0.0025}) u.push_back(csm3Displacement(0.8, dt, end));
  const double e1 = (u[0] - u[1]).norm(), e2 = (u[1] - u[2]).norm(), e3 = (u[2] - u[3]).norm();
  const double order1 = std::log2(e1 / e2), order2 = std::log2(e2 / e3);
  std::cout << "generalized-alpha rho 0.8, |u(dt) - u(dt/2)| at t = " << end << ": " << e1 << " " << e2
            << " " << e3 << ", orders " << order1 << " " << order2 << "\n";
  CHECK(order2 >= 1.8);
  CHECK(order2 <= 2.3);
}

TEST_CASE("generalized-alpha: the flag under a sudden uniform follower pressure runs for every rho") {
  for (double p : {5.0, 30.0}) {
    // The static answer: the tip's axial shortening under the pressure on its end.
    SolidModel reference = barModel(0.005);
    reference.addSurfaceLoad("interface", SurfaceLoadKind::Pressure, true, {p});
    TimeIntegrator statics(reference, {});
    statics.solveStatic(1.0);
    const int tip = fem::nearestNode(reference.mesh(), {0.6, 0.2, 0});
    const double ux = statics.state().u[2 * tip];
    REQUIRE(ux < 0);
    for (double rho : {0.0, 0.5, 0.8, 0.9, 1.0}) {
      INFO("p = " << p << " Pa, rho = " << rho);
      SolidModel model = barModel(0.005);
      model.addSurfaceLoad("interface", SurfaceLoadKind::Pressure, true, {p});
      TimeIntegrator integrator(model, schemeOf(rho));
      double lo = 0, hi = 0;
      for (int n = 0; n < 10; ++n) {
        REQUIRE_NOTHROW(integrator.step(0.02));
        const double x = integrator.state().u[2 * tip] / ux;
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
      std::cout << "flag, p = " << p << " Pa, rho " << rho << ": tip ux / static in [" << lo << ", " << hi
                << "] over 10 steps, last " << integrator.state().u[2 * tip] / ux << "\n";
      CHECK(lo > -0.05);
      CHECK(hi < 2.05);
    }
  }
}
