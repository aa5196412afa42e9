// Mesh motion (seed § 2.5): a channel's top wall is pushed in by a sine bump of amplitude A; both
// methods must keep every cell volume positive up to the documented limit (harmonic with
// stiffening: A = 0.6 H; distance-weighted Laplacian smoothing: A = 0.4 H, see
// fluid-solver/ns/MeshMotion.hpp), a wall pushed through the opposite one must be reported as an
// inverted cell, and the smoothing must stop exactly when its sweep increment first falls below
// tolerance × smallest edge.
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "common/Error.hpp"
#include "fluid-solver/ns/MeshMotion.hpp"
#include "fluid-solver/ns/MeshQuality.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

using namespace systole::fluid::ns;

namespace {

constexpr double kLength = 2.0, kHeight = 0.5;

Eigen::Matrix3Xd bump(const FluidMesh& mesh, double amplitude) {
  Eigen::Matrix3Xd d = Eigen::Matrix3Xd::Zero(3, mesh.vertexCount());
  for (int v : mesh.boundaryVertices("top"))
    d(1, v) = -amplitude * std::sin(M_PI * mesh.points(0, v) / kLength);
  return d;
}

MeshQuality movedQuality(const FluidMesh& mesh, MeshMotionMethod method, double amplitude) {
  MeshMotionSettings settings;
  settings.method = method;
  const MeshMotion motion(mesh, settings);
  const Eigen::Matrix3Xd zero = Eigen::Matrix3Xd::Zero(3, mesh.vertexCount());
  const Eigen::Matrix3Xd d = motion.solve(bump(mesh, amplitude), zero);
  return measureQuality(mesh, mesh.points + d);
}

} // namespace

TEST_CASE("Mesh motion: volumes stay positive up to the documented wall displacement") {
  const FluidMesh mesh = test::channel2d(kLength, kHeight, 0.05);
  for (double fraction : {0.2, 0.4, 0.6}) {
    const MeshQuality q = movedQuality(mesh, MeshMotionMethod::Harmonic, fraction * kHeight);
    std::printf("harmonic A = %.1f H: min Jacobian %.3f, min mean ratio %.3f\n", fraction,
                q.minJacobian, q.minMeanRatio);
    CHECK(q.minJacobian > 0.0);
  }
  for (double fraction : {0.2, 0.4}) {
    const MeshQuality q = movedQuality(mesh, MeshMotionMethod::LaplacianSmoothing, fraction * kHeight);
    std::printf("smoothing A = %.1f H: min Jacobian %.3f, min mean ratio %.3f\n", fraction,
                q.minJacobian, q.minMeanRatio);
    CHECK(q.minJacobian > 0.0);
  }
}

TEST_CASE("Mesh motion: a wall pushed through the channel is reported as an inverted cell") {
  const FluidMesh mesh = test::channel2d(kLength, kHeight, 0.05);
  for (MeshMotionMethod method : {MeshMotionMethod::Harmonic, MeshMotionMethod::LaplacianSmoothing}) {
    const MeshQuality q = movedQuality(mesh, method, 1.3 * kHeight);
    CHECK(q.minJacobian < 0.0);
    CHECK_THROWS_WITH(requirePositiveVolumes(q, "at step 7 (t = 0.07 s)"),
                      Catch::Contains("at step 7") && Catch::Contains("cell " +
                                                                      std::to_string(q.worstCell)) &&
                          Catch::Contains("inverted"));
  }
}

TEST_CASE("Mesh motion: the smoothing stops at the first sweep below tolerance x smallest edge") {
  const FluidMesh mesh = test::channel2d(kLength, kHeight, 0.1);
  const Eigen::Matrix3Xd zero = Eigen::Matrix3Xd::Zero(3, mesh.vertexCount());
  MeshMotionSettings settings;
  settings.method = MeshMotionMethod::LaplacianSmoothing;
  settings.tolerance = 1e-3;
  MeshMotionReport report;
  const Eigen::Matrix3Xd d = MeshMotion(mesh, settings).solve(bump(mesh, 0.1), zero, &report);
  const MeshMotion probe(mesh, settings);
  CHECK(report.threshold == Approx(1e-3 * probe.smallestEdge()));
  CHECK(report.lastIncrement < report.threshold);
  REQUIRE(report.sweeps > 1);
  // One sweep fewer has not yet met the rule: the run must refuse to stop there.
  settings.maxSweeps = report.sweeps - 1;
  CHECK_THROWS_AS(MeshMotion(mesh, settings).solve(bump(mesh, 0.1), zero), systole::DataError);
  // A tighter tolerance takes more sweeps and moves the result by less than the looser threshold
  // allows to accumulate (the Jacobi iteration contracts, so the remaining change is bounded by
  // increment / (1 − ρ)); here simply: the tighter field differs from the looser one but little.
  settings.maxSweeps = 1000000;
  settings.tolerance = 1e-6;
  MeshMotionReport tight;
  const Eigen::Matrix3Xd dTight = MeshMotion(mesh, settings).solve(bump(mesh, 0.1), zero, &tight);
  CHECK(tight.sweeps > report.sweeps);
  CHECK((dTight - d).cwiseAbs().maxCoeff() < 0.1 * 0.1); // < 10 % of the wall amplitude
  // Starting from the previous step's field (seed eq. 4: S⁰ = Sᵐ) needs no sweeps beyond one.
  MeshMotionReport restart;
  MeshMotion(mesh, settings).solve(bump(mesh, 0.1), dTight, &restart);
  CHECK(restart.sweeps == 1);
}
