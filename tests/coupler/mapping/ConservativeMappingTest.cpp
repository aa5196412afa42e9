// Conservative mappings keep totals (to 1e-12 relative), scaled-consistent keeps integrals, and
// pressures become nodal forces by face areas.
#include "common/Error.hpp"
#include "coupler/mapping/MappingFactory.hpp"
#include "coupler/mapping/PressureToForce.hpp"
#include "coupler/mesh/VertexAreas.hpp"
#include "tests/coupler/support/Fields.hpp"
#include "tests/coupler/support/GmshMeshes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace systole;
using config::MappingConstraint;
using config::MappingMethod;

namespace {
config::MappingSettings with(MappingConstraint constraint) {
  config::MappingSettings s;
  s.constraint = constraint;
  return s;
}
} // namespace

TEST_CASE("conservative mappings keep the total of scalar and vector data", "[mapping][conservative]") {
  const mesh::Mesh coarse = test::cylinderQuads("Fluid-Wall", 1.0, 2.0, 24, 8);
  const mesh::Mesh fine = test::cylinderTriangles("Solid-Wall", 1.0, 2.0, 0.12);
  config::MappingSettings wendland = with(MappingConstraint::Conservative);
  wendland.basis = config::RbfBasis::WendlandC2;
  wendland.supportRadius = 0.7;
  wendland.polynomial = config::RbfPolynomial::None; // constants not reproduced: the defect is fixed
  struct Case {
    MappingMethod method;
    config::MappingSettings settings;
  };
  const std::vector<Case> cases = {
      {MappingMethod::NearestNeighbor, with(MappingConstraint::Conservative)},
      {MappingMethod::NearestProjection, with(MappingConstraint::Conservative)},
      {MappingMethod::RbfGlobal, with(MappingConstraint::Conservative)},
      {MappingMethod::RbfPum, with(MappingConstraint::Conservative)},
      {MappingMethod::RbfGlobal, wendland},
      {MappingMethod::RbfPum, wendland},
  };
  // A force-like field with a large net part and large cancelling parts.
  const auto force = [](double x, double y, double z) { return 1e3 * (0.3 + std::sin(3 * x + y) + z * z); };
  for (const Case& c : cases) {
    for (const auto* pair : {&coarse, &fine}) {
      const mesh::Mesh& source = *pair;
      const mesh::Mesh& target = pair == &coarse ? fine : coarse;
      auto mapping = mapping::makeMapping(c.method, c.settings);
      INFO(mapping->name() << ' ' << source.name << " -> " << target.name);
      mapping->compute(source, target);
      for (int dimension : {1, 3}) {
        const std::vector<double> in = test::sample(source, force, dimension);
        std::vector<double> out(dimension * target.vertexCount(), 1e9);
        mapping->map(in, out, dimension);
        for (int k = 0; k < dimension; ++k) {
          const double expected = test::sumOf(in, dimension, k);
          CHECK(std::abs(test::sumOf(out, dimension, k) - expected) <= 1e-12 * std::abs(expected));
        }
      }
    }
  }
}

TEST_CASE("scaled-consistent keeps the surface integral", "[mapping][conservative]") {
  const mesh::Mesh source = test::cylinderQuads("Fluid-Wall", 1.0, 2.0, 24, 8);
  const mesh::Mesh target = test::cylinderTriangles("Solid-Wall", 1.0, 2.0, 0.15);
  const std::vector<double> as = mesh::vertexAreas(source), at = mesh::vertexAreas(target);
  auto mapping = mapping::makeMapping(MappingMethod::NearestProjection,
                                      with(MappingConstraint::ScaledConsistent));
  mapping->compute(source, target);
  const std::vector<double> in = test::sample(source, test::smooth);
  std::vector<double> out(target.vertexCount());
  mapping->map(in, out, 1);
  double is = 0, it = 0;
  for (std::size_t i = 0; i < in.size(); ++i) is += as[i] * in[i];
  for (std::size_t i = 0; i < out.size(); ++i) it += at[i] * out[i];
  CHECK(it == Approx(is).epsilon(1e-12));
  // Still close to the field itself (the scale factor is near 1).
  CHECK(test::maxDifference(out, test::sample(target, test::smooth)) < 0.05);

  mesh::Mesh cloud;
  cloud.name = "Solid-Nodes";
  cloud.coordinates = {1, 0, 0.5, 0, 1, 0.5};
  CHECK_THROWS_WITH(mapping->compute(source, cloud),
                    Catch::Matchers::Contains("Solid-Nodes has no faces") &&
                        Catch::Matchers::Contains("scaled-consistent"));
}

TEST_CASE("pressure to force: area vectors, then a conservative mapping", "[mapping][conservative]") {
  // A closed sphere under uniform pressure: zero net force, and each nodal force points along
  // the outward normal (gmsh orients the sphere's faces outwards) with |F| = p A.
  const mesh::Mesh sphere = test::sphereTriangles("Fluid-Wall", 1.0, 0.2);
  const mapping::PressureToForce convert(sphere);
  const std::vector<double> p(sphere.vertexCount(), 2.0e4);
  std::vector<double> f(3 * sphere.vertexCount());
  convert.apply(p, f);
  const std::vector<double> areas = mesh::vertexAreas(sphere);
  double total = 0;
  for (double a : areas) total += a;
  for (int k = 0; k < 3; ++k) CHECK(std::abs(test::sumOf(f, 3, k)) < 1e-10 * 2e4 * total);
  for (std::size_t i = 0; i < sphere.vertexCount(); ++i) {
    const double* x = sphere.vertex(i);
    const double radial = f[3 * i] * x[0] + f[3 * i + 1] * x[1] + f[3 * i + 2] * x[2];
    CHECK(radial == Approx(2e4 * areas[i]).epsilon(0.05));
  }

  // Half a cylinder wall (x > 0) under p = 1 + z: the x force is the integral of p n_x, which
  // the conservative mapping delivers unchanged to the solid's mesh.
  const mesh::Mesh fluid = test::cylinderQuads("Fluid-Wall", 1.0, 2.0, 48, 16);
  const mesh::Mesh solid = test::cylinderTriangles("Solid-Wall", 1.0, 2.0, 0.1);
  std::vector<double> pressure(fluid.vertexCount());
  for (std::size_t i = 0; i < fluid.vertexCount(); ++i)
    pressure[i] = fluid.vertex(i)[0] > 0 ? 1 + fluid.vertex(i)[2] : 0.0;
  std::vector<double> nodal(3 * fluid.vertexCount());
  mapping::PressureToForce(fluid).apply(pressure, nodal);
  auto mapping = mapping::makeMapping(MappingMethod::NearestProjection,
                                      with(MappingConstraint::Conservative));
  mapping->compute(fluid, solid);
  std::vector<double> onSolid(3 * solid.vertexCount());
  mapping->map(nodal, onSolid, 3);
  const double fx = test::sumOf(nodal, 3, 0);
  // Exact: integral over the half wall of (1 + z) cos(theta) = 2 * 4 = 8 (outward normals).
  CHECK(fx == Approx(8.0).epsilon(0.03));
  CHECK(test::sumOf(onSolid, 3, 0) == Approx(fx).epsilon(1e-12));

  mesh::Mesh cloud;
  cloud.name = "Fluid-Nodes";
  cloud.coordinates = {0, 0, 0};
  CHECK_THROWS_WITH(mapping::PressureToForce(cloud), Catch::Matchers::Contains("no faces"));
  CHECK_THROWS_AS(convert.apply(std::vector<double>(3), f), DataError);
}
