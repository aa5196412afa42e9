// Mesh motion for the Turek–Hron FSI flag (channel 2.5 × 0.41 m, flag 0.35 × 0.02 m behind the
// cylinder; FSI2's tip swings ±0.08 m). The flag bends as u_y(x) = A ((x − 0.6 + 0.35)/0.35)²
// (zero at its root x = 0.25, A at the tip x = 0.6).
//  (a) The harmonic extension of the scene's mesh-motion setting on the mesh of TurekHronTest
//      (6 397 vertices) at A = 0.02, 0.05, 0.08 and −0.08, stiffening χ = 0, 1 (the default),
//      1.5, 2. The extension is linear in the boundary data, so the mesh at a given A does not
//      depend on the path that led there. Measured, min volume ratio J / min mean ratio:
//
//        χ      A = 0.02     0.05         0.08         −0.08
//        0      0.40/0.62    inverted     inverted     inverted    flag-tip corner cells
//        1      0.82/0.74    0.56/0.71    0.29/0.59    0.26/0.45   tip corners; inverted at ±0.12
//        1.5    0.80/0.74    0.51/0.70    0.22/0.43    0.20/0.38   coarse cells at the walls
//        2      0.76/0.74    0.40/0.65    0.04/0.08    0.008/0.02  the same, nearly inverted
//
//      The default copes with FSI2's amplitude with a margin; stronger stiffening moves the
//      deformation into the large cells next to the channel walls above and below the tip, and
//      is worse. Held: χ = 1 above the measured values minus 0.05; χ = 1.5 and 2 valid to 0.08
//      and worse than χ = 1 at ±0.08; χ = 0 inverted at ±0.05.
//  (b) A FluidRunner driven as the coupled loop drives it (setInterfaceDisplacement on the flag
//      vertices, then step) with Navier–Stokes at FSI2's ρ = 1000, μ = 1 and its ramped inflow,
//      the flag swinging A(t) = 0.08 sin(2π t / 0.5 s) (FSI2's frequency, about 1 m/s at the tip)
//      down to −0.08: every step converges and keeps every cell positive. On a coarser mesh of
//      the same geometry; the fine mesh of (a) is the [long] case (measured: 3–5 Newton
//      iterations per step at Δt = T/40, the quality of the table at ±0.08).
//  (c) The flag as it really moves: its sections turn with the slope θ = 2 A s / L (the tip by
//      25° at A = 0.08) and its tip draws back (inextensible, u_x = -2 A² s³ / (3 L⁴)), swung
//      0 → A → -A → 0 in 40 steps, on meshes/fluid/turek-hron-fluid-coarse.geo. The extension
//      from the reference mesh squeezes the cells at the tip's corners (where the coupled FSI2
//      run on that mesh inverted one at t = 9.17 s, swinging ±81 mm); the incremental extension
//      (each step on the previous step's mesh) keeps them sound. Worst J over the swing:
//        A = 0.08: 0.206 reference, 0.388 incremental;  A = 0.12: inverted, 0.197.
//      But the incremental mesh depends on the path: after five swings it has not come back
//      (6.2 mm off, its worst mean ratio down from 0.48 to 0.36). The biharmonic extension
//      (χ = 0) depends on the flag's position only, and keeps the corners better still at 0.08 m.
#include "tests/fluid-solver/ns/SceneSettings.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "fluid-solver/ns/FluidRunner.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

using namespace systole::fluid::ns;

namespace {

// The scene keys as a user writes them; `motion`: the mesh-motion map.
FluidSceneSettings fsi2Motion(const std::string& motion) {
  return test::readSettings(
      "  density: 1000\n  viscosity: 1\n  time-step: 0.02\n"
      "  boundaries:\n"
      "    inlet: {type: velocity-inlet, profile: parabolic, peak: 1.5, "
      "time: {type: ramp, duration: 2}}\n"
      "    walls: {type: wall}\n    cylinder: {type: wall}\n    bar: {type: wall}\n"
      "    outlet: {type: traction-free}\n"
      "  mesh-motion: " + motion + "\n"
      "  interface: {group: bar, write: force}\n");
}

FluidSceneSettings fsi2(double stiffening) {
  return fsi2Motion("{method: harmonic, stiffening: " + std::to_string(stiffening) + "}");
}

double bend(const Eigen::Vector3d& x, double amplitude) {
  // The flag's root lies inside the cylinder (x = 0.249): zero there, not a tiny parabola.
  const double s = std::max(0.0, x.x() - 0.25) / 0.35;
  return amplitude * s * s;
}

MeshQuality bentQuality(const FluidMesh& mesh, const MeshMotion& motion, double amplitude) {
  Eigen::Matrix3Xd boundary = Eigen::Matrix3Xd::Zero(3, mesh.vertexCount());
  for (int v : mesh.boundaryVertices("bar")) boundary(1, v) = bend(mesh.points.col(v), amplitude);
  return measureQuality(mesh, mesh.points + motion.solve(boundary, boundary));
}

// The coupled loop's part: the flag's displacement per interface vertex, then a step.
void swingFlag(FluidRunner& runner, double dt, int steps) {
  const auto& x = runner.solver().mesh().points;
  for (int k = 1; k <= steps; ++k) {
    const double a = 0.08 * std::sin(2 * M_PI * k * dt / 0.5);
    INFO("step " << k << ", A = " << a);
    std::vector<double> d;
    for (int v : runner.interfaceVertices()) d.insert(d.end(), {0.0, bend(x.col(v), a), 0.0});
    runner.setInterfaceDisplacement(d);
    StepReport report;
    REQUIRE_NOTHROW(report = runner.step(dt)); // an inverted cell or no convergence throws
    std::printf("  A %+.4f: J %.3f, mean ratio %.3f, %d Newton\n", a, runner.quality().minJacobian,
                runner.quality().minMeanRatio, report.nonlinearIterations);
    CHECK(runner.quality().minJacobian > 0.0);
    CHECK(report.nonlinearIterations <= 8);
  }
  CHECK(runner.quality().minJacobian < 0.5); // it did reach the trough
}

FluidSceneSettings fsi2Incremental() { return fsi2Motion("{method: harmonic, incremental: true}"); }

// χ = 0: with χ = 1 the swing to 0.12 m inverted a cell, with χ = 0.5 it left J = 0.05.
FluidSceneSettings fsi2Biharmonic() { return fsi2Motion("{method: biharmonic, stiffening: 0}"); }

// The flag bent with its sections turned: a point η above the centre line (y = 0.2) at
// s = x − 0.25 along it moves to the bent line's point plus η rotated by the slope θ.
Eigen::Vector3d turningBend(const Eigen::Vector3d& x, double amplitude) {
  const double length = 0.35, s = std::max(0.0, x.x() - 0.25), eta = x.y() - 0.2;
  const double theta = 2 * amplitude * s / (length * length);
  const double along = -2 * amplitude * amplitude * s * s * s / (3 * std::pow(length, 4));
  const double across = amplitude * (s / length) * (s / length);
  return {along - eta * std::sin(theta), across + eta * (std::cos(theta) - 1), 0.0};
}

// The worst min volume ratio J over a swing 0 → 0.08 → −0.08 → 0 in `steps` steps, each step
// starting from the last (as the fluid's steps do).
struct Swing {
  double worstJacobian = 1.0, worstMeanRatio = 1.0;
  Eigen::Matrix3Xd last; ///< the displacement back at A = 0
};

Swing swing(const FluidMesh& mesh, const MeshMotion& motion, int steps, double amplitude, int swings = 1) {
  Swing result;
  Eigen::Matrix3Xd previous = Eigen::Matrix3Xd::Zero(3, mesh.vertexCount());
  for (int k = 1; k <= steps * swings; ++k) {
    const double a = amplitude * std::sin(2 * M_PI * k / steps);
    Eigen::Matrix3Xd boundary = Eigen::Matrix3Xd::Zero(3, mesh.vertexCount());
    for (int v : mesh.boundaryVertices("bar")) boundary.col(v) = turningBend(mesh.points.col(v), a);
    previous = motion.solve(boundary, previous);
    const MeshQuality q = measureQuality(mesh, mesh.points + previous);
    result.worstJacobian = std::min(result.worstJacobian, q.minJacobian);
    result.worstMeanRatio = std::min(result.worstMeanRatio, q.minMeanRatio);
  }
  result.last = previous;
  return result;
}

double worstOverSwing(const FluidMesh& mesh, const MeshMotion& motion, int steps, double amplitude) {
  Eigen::Matrix3Xd previous = Eigen::Matrix3Xd::Zero(3, mesh.vertexCount());
  double worst = 1.0;
  for (int k = 1; k <= steps; ++k) {
    const double a = amplitude * std::sin(2 * M_PI * k / steps);
    Eigen::Matrix3Xd boundary = Eigen::Matrix3Xd::Zero(3, mesh.vertexCount());
    for (int v : mesh.boundaryVertices("bar")) boundary.col(v) = turningBend(mesh.points.col(v), a);
    previous = motion.solve(boundary, previous);
    worst = std::min(worst, measureQuality(mesh, mesh.points + previous).minJacobian);
  }
  return worst;
}

} // namespace

TEST_CASE("Flag motion: the incremental extension keeps the turning tip's cells sound") {
  FluidMesh mesh = readGmshFile(std::string(SYSTOLE_SOURCE_DIR) + "/meshes/fluid/turek-hron-fluid-coarse.geo");
  mesh.boundaries["bar"] = mesh.boundary("flag"); // the name fsi2() couples
  std::map<double, std::pair<double, double>> worst; // amplitude → (reference, incremental)
  for (const double amplitude : {0.08, 0.12}) {
    worst[amplitude] = {worstOverSwing(mesh, MeshMotion(mesh, fsi2(1.0).motion), 40, amplitude),
                        worstOverSwing(mesh, MeshMotion(mesh, fsi2Incremental().motion), 40, amplitude)};
    std::printf("turning flag to %.2f m, coarse scene mesh: worst J %.3f from the reference mesh, %.3f incremental\n",
                amplitude, worst[amplitude].first, worst[amplitude].second);
  }
  // Measured: 0.206 / 0.388 at 0.08 m; -0.209 (inverted) / 0.197 at 0.12 m.
  CHECK(worst[0.08].second > 0.35);
  CHECK(worst[0.08].first < 0.25);
  CHECK(worst[0.12].first < 0.0);
  CHECK(worst[0.12].second > 0.15);
}

TEST_CASE("Flag motion: biharmonic keeps the turning tip's cells and does not drift over swings") {
  FluidMesh mesh = readGmshFile(std::string(SYSTOLE_SOURCE_DIR) + "/meshes/fluid/turek-hron-fluid-coarse.geo");
  mesh.boundaries["bar"] = mesh.boundary("flag");
  const MeshMotion incremental(mesh, fsi2Incremental().motion), biharmonic(mesh, fsi2Biharmonic().motion);
  std::map<double, Swing> b, i;
  for (const double amplitude : {0.08, 0.12}) {
    b[amplitude] = swing(mesh, biharmonic, 40, amplitude);
    i[amplitude] = swing(mesh, incremental, 40, amplitude);
    std::printf("turning flag to %.2f m: biharmonic worst J %.3f, mean ratio %.3f; incremental harmonic %.3f, %.3f\n",
                amplitude, b[amplitude].worstJacobian, b[amplitude].worstMeanRatio, i[amplitude].worstJacobian,
                i[amplitude].worstMeanRatio);
  }
  // Measured: biharmonic 0.420 / 0.571 at 0.08 m, 0.133 / 0.213 at 0.12 m (incremental 0.388 /
  // 0.483 and 0.197 / 0.254).
  CHECK(b[0.08].worstJacobian > 0.38);
  CHECK(b[0.08].worstMeanRatio > 0.5);
  CHECK(b[0.12].worstJacobian > 0.1);
  // Back at rest after five swings: the biharmonic mesh is the reference one, the incremental one
  // has drifted (measured 1e-16 and 6.2 mm; its worst mean ratio fell from 0.483 to 0.358).
  const Swing b5 = swing(mesh, biharmonic, 40, 0.08, 5), i5 = swing(mesh, incremental, 40, 0.08, 5);
  std::printf("five swings to 0.08 m: biharmonic worst mean ratio %.3f, back at rest max |d| %.2e; incremental "
              "%.3f, %.2e\n", b5.worstMeanRatio, b5.last.cwiseAbs().maxCoeff(), i5.worstMeanRatio,
              i5.last.cwiseAbs().maxCoeff());
  CHECK(b5.last.cwiseAbs().maxCoeff() < 1e-12);
  CHECK(b5.worstMeanRatio == Approx(b[0.08].worstMeanRatio).epsilon(1e-9));
  CHECK(i5.last.cwiseAbs().maxCoeff() > 1e-3);
  CHECK(i5.worstMeanRatio < i[0.08].worstMeanRatio - 0.05);
}

TEST_CASE("Flag motion: harmonic extension quality at FSI2's amplitude, by stiffening") {
  const FluidMesh mesh = test::turekHronChannel(0.02, 0.003);
  const std::vector<double> amplitudes{0.02, 0.05, 0.08, -0.08};
  std::map<double, std::vector<MeshQuality>> measured;
  for (const double chi : {0.0, 1.0, 1.5, 2.0}) {
    const MeshMotion motion(mesh, fsi2(chi).motion);
    std::printf("stiffening %.1f:", chi);
    for (const double a : amplitudes) {
      measured[chi].push_back(bentQuality(mesh, motion, a));
      std::printf("  A %+.2f: J %.3f, mean ratio %.3f;", a, measured[chi].back().minJacobian,
                  measured[chi].back().minMeanRatio);
    }
    std::printf("\n");
  }
  CHECK(measured[0.0][0].minJacobian > 0.0);
  CHECK(measured[0.0][1].minJacobian < 0.0);
  CHECK(bentQuality(mesh, MeshMotion(mesh, fsi2(0.0).motion), -0.05).minJacobian < 0.0);
  const std::vector<double> floorJ{0.82, 0.56, 0.29, 0.26}, floorRatio{0.74, 0.71, 0.59, 0.45};
  for (std::size_t k = 0; k < amplitudes.size(); ++k) {
    INFO("A = " << amplitudes[k]);
    CHECK(measured[1.0][k].minJacobian > floorJ[k] - 0.05);
    CHECK(measured[1.0][k].minMeanRatio > floorRatio[k] - 0.05);
    CHECK(measured[1.5][k].minJacobian > 0.0);
    CHECK(measured[2.0][k].minJacobian > 0.0);
  }
  for (const double chi : {1.5, 2.0})
    for (std::size_t k : {2, 3}) CHECK(measured[chi][k].minJacobian < measured[1.0][k].minJacobian);
}

TEST_CASE("Flag motion: navier-stokes steps with the flag swinging to -0.08 m (coarse mesh)") {
  FluidRunner runner(fsi2(1.0), test::turekHronChannel(0.04, 0.008));
  std::printf("coarse Turek-Hron mesh: %d vertices\n", runner.solver().mesh().vertexCount());
  swingFlag(runner, 0.025, 15);
}

TEST_CASE("Flag motion: navier-stokes steps with the flag swinging to -0.08 m", "[.long]") {
  FluidRunner runner(fsi2(1.0), test::turekHronChannel(0.02, 0.003));
  swingFlag(runner, 0.0125, 30);
}
