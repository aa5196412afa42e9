// The geometric conservation law (seed § 2.6): moving the mesh must not create flow. Meshes are
// moved arbitrarily — rigid translation, rigid rotation, a non-uniform interior deformation —
// through a fluid at rest and through a uniform flow; after several BDF1/BDF2 Navier–Stokes steps
// with Newton (Taylor–Hood) or semi-implicit (stabilized P1–P1, whose SUPG/PSPG/grad-div terms
// are multiples of the strong residual and ∇·u, both zero here) the velocity must still be the
// initial one to 1e-12 (relative to the flow speed;
// roundoff of the linear solves is ~1e-15). A discretization that integrated the mesh-velocity
// divergence or the cell-volume change inconsistently would fail by orders of magnitude more.
#include "tests/fluid-solver/ns/FlowSetups.hpp"
#include "tests/fluid-solver/ns/TestMeshes.hpp"

#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

using namespace systole::fluid::ns;

namespace {

using Motion = std::function<Eigen::Matrix3Xd(const Eigen::Matrix3Xd&, double)>;

Eigen::Matrix3Xd translate(const Eigen::Matrix3Xd& x, double t) {
  Eigen::Matrix3Xd y = x;
  y.row(0).array() += 0.3 * std::sin(2.0 * t);
  y.row(1).array() += 0.1 * t;
  return y;
}

Eigen::Matrix3Xd rotateInPlane(const Eigen::Matrix3Xd& x, double t) {
  return Eigen::AngleAxisd(0.7 * t, Eigen::Vector3d::UnitZ()).toRotationMatrix() * x;
}

Eigen::Matrix3Xd rotateInSpace(const Eigen::Matrix3Xd& x, double t) {
  return Eigen::AngleAxisd(0.7 * t, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix() * x;
}

// Interior vertices move, boundary ones stay: a non-uniform, non-affine deformation.
Motion deform(const FluidMesh& mesh) {
  std::vector<bool> onBoundary(mesh.vertexCount(), false);
  for (const auto& [name, facets] : mesh.boundaries)
    for (const auto& facet : facets)
      for (int k = 0; k < mesh.dim; ++k) onBoundary[facet[k]] = true;
  return [onBoundary, dim = mesh.dim](const Eigen::Matrix3Xd& x, double t) {
    Eigen::Matrix3Xd y = x;
    for (int v = 0; v < x.cols(); ++v) {
      if (onBoundary[v]) continue;
      double bump = std::sin(M_PI * x(0, v)) * std::sin(M_PI * x(1, v));
      if (dim == 3) bump *= std::sin(M_PI * x(2, v));
      y(0, v) += 0.08 * bump * std::sin(3.0 * t);
      y(1, v) += 0.05 * bump * std::sin(5.0 * t + x(0, v));
    }
    return y;
  };
}

// Runs four steps with the mesh at motion(X, t) and returns max |u − U| / max(|U|, 1).
double driftAfterSteps(FlowElement element, int dim, TimeScheme scheme, const Motion& motion,
                       const Eigen::Vector3d& U, bool deformOnly) {
  FluidMesh mesh = test::box(dim, dim == 2 ? 0.25 : 0.5);
  NavierStokesSettings settings;
  settings.scheme = scheme;
  settings.density = 1000.0;
  settings.viscosity = 0.004;
  settings.element = element;
  if (element == FlowElement::StabilizedP1) settings.linearization = Linearization::SemiImplicit;
  // The boundary holds the ambient flow U (Dirichlet), independent of the mesh motion.
  BoundaryCondition boundary = test::inlet("wall", U.norm(), BoundaryCondition::Profile::Uniform);
  boundary.direction = U.norm() > 0 ? Eigen::Vector3d(U.normalized()) : Eigen::Vector3d::UnitX();
  settings.boundaries = {boundary};
  const Motion move = deformOnly ? deform(mesh) : motion;
  const Eigen::Matrix3Xd reference = mesh.points;
  NavierStokesSolver solver(std::move(mesh), settings);
  FlowState state = solver.state();
  for (int node = 0; node < state.velocity.cols(); ++node) state.velocity.col(node) = U;
  state.previousVelocity = state.velocity;
  solver.setState(state);
  const double dt = 0.05;
  for (int n = 1; n <= 4; ++n) solver.step(dt, move(reference, n * dt));
  const Eigen::Matrix3Xd error = solver.state().velocity.colwise() - U;
  return error.cwiseAbs().maxCoeff() / std::max(U.norm(), 1.0);
}

const char* name(FlowElement element) {
  return element == FlowElement::TaylorHood ? "taylor-hood" : "p1p1";
}

} // namespace

TEST_CASE("GCL: a resting fluid stays at rest under rigid and deforming mesh motion") {
  const Eigen::Vector3d rest = Eigen::Vector3d::Zero();
  for (FlowElement element : {FlowElement::TaylorHood, FlowElement::StabilizedP1})
  for (int dim : {2, 3}) {
    for (TimeScheme scheme : {TimeScheme::Bdf1, TimeScheme::Bdf2}) {
      if (dim == 3 && scheme == TimeScheme::Bdf1) continue; // BDF1 in 2D only: keeps CI fast
      INFO(name(element) << ", dim " << dim << ", scheme " << (scheme == TimeScheme::Bdf1 ? "BDF1" : "BDF2"));
      CHECK(driftAfterSteps(element, dim, scheme, translate, rest, false) <= 1e-12);
      CHECK(driftAfterSteps(element, dim, scheme, dim == 2 ? rotateInPlane : rotateInSpace, rest,
                            false) <= 1e-12);
      CHECK(driftAfterSteps(element, dim, scheme, {}, rest, true) <= 1e-12);
    }
  }
}

TEST_CASE("GCL: a uniform flow is preserved on a moving mesh") {
  for (FlowElement element : {FlowElement::TaylorHood, FlowElement::StabilizedP1})
  for (int dim : {2, 3}) {
    const Eigen::Vector3d U = dim == 2 ? Eigen::Vector3d(0.4, -0.3, 0) : Eigen::Vector3d(0.4, -0.3, 0.2);
    for (TimeScheme scheme : {TimeScheme::Bdf1, TimeScheme::Bdf2}) {
      if (dim == 3 && scheme == TimeScheme::Bdf1) continue;
      INFO(name(element) << ", dim " << dim << ", scheme " << (scheme == TimeScheme::Bdf1 ? "BDF1" : "BDF2"));
      CHECK(driftAfterSteps(element, dim, scheme, translate, U, false) <= 1e-12);
      if (dim == 2)
        CHECK(driftAfterSteps(element, dim, scheme, rotateInPlane, U, false) <= 1e-12);
      CHECK(driftAfterSteps(element, dim, scheme, {}, U, true) <= 1e-12);
    }
  }
}
