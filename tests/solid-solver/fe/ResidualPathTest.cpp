// SolidModel::internalForce has two paths: with the tangent (f = Bᵀ S per point) and without
// (f_a = F S ∇N_a, no B: what Newton's line search evaluates). They must agree to round-off for
// every law, on the Turek-Hron flag moved by a smooth displacement of 2 % strain.
#include "common/fem/GmshMesh.hpp"
#include "solid-solver/fe/SolidModel.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace systole;
using namespace systole::solid;

TEST_CASE("internal force without the tangent equals the one assembled with it") {
  const fem::Mesh mesh = fem::generateGmshMesh(SYSTOLE_SOURCE_DIR "/meshes/solid/turek-hron-csm.geo", 2, 0.01);
  for (MaterialLaw law : {MaterialLaw::LinearElastic, MaterialLaw::StVenantKirchhoff, MaterialLaw::NeoHookean}) {
    SolidModel model(mesh, {law, 1.4e6, 0.4, 1000});
    Eigen::VectorXd u(model.dofCount()), with, without;
    for (int n = 0; n < mesh.nodeCount(); ++n) {
      const Eigen::Vector3d x = mesh.point(n);
      u[2 * n] = 0.02 * (x.x() - 0.25) + 0.001 * std::sin(30 * x.y());
      u[2 * n + 1] = 0.05 * std::pow(x.x() - 0.25, 2) - 0.01 * (x.y() - 0.2);
    }
    fem::SparseMatrix K(model.pattern());
    model.internalForce(u, with, &K);
    model.internalForce(u, without, nullptr);
    INFO(nameOf(law));
    CHECK((with - without).norm() <= 1e-13 * with.norm());
  }
}
