// RBF mappings: the basis functions, every basis on a smooth field, the cluster layout of the
// partition of unity, and the errors for systems that cannot work.
#include "common/Error.hpp"
#include "coupler/mapping/MappingFactory.hpp"
#include "coupler/mapping/RadialBasis.hpp"
#include "coupler/mapping/RbfGlobalMapping.hpp"
#include "coupler/mapping/RbfPumMapping.hpp"
#include "tests/coupler/support/Fields.hpp"
#include "tests/coupler/support/GmshMeshes.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace systole;
using config::RbfBasis;

TEST_CASE("radial basis functions", "[mapping][rbf]") {
  using mapping::RadialBasis;
  const double r = 0.3, r2 = r * r;
  CHECK(RadialBasis(RbfBasis::ThinPlateSpline, 0, 0).ofSquared(r2) == Approx(r2 * std::log(r)));
  CHECK(RadialBasis(RbfBasis::ThinPlateSpline, 0, 0).ofSquared(0) == 0.0);
  CHECK(RadialBasis(RbfBasis::Gaussian, 2.0, 0).ofSquared(r2) == Approx(std::exp(-0.36)));
  CHECK(RadialBasis(RbfBasis::InverseMultiquadric, 2.0, 0).ofSquared(r2) ==
        Approx(1 / std::sqrt(1.36)));
  const double q = 0.25; // support radius 1.2
  CHECK(RadialBasis(RbfBasis::WendlandC2, 0, 1.2).ofSquared(r2) ==
        Approx(std::pow(1 - q, 4) * (4 * q + 1)));
  CHECK(RadialBasis(RbfBasis::WendlandC4, 0, 1.2).ofSquared(r2) ==
        Approx(std::pow(1 - q, 6) * (35 * q * q + 18 * q + 3) / 3));
  CHECK(RadialBasis(RbfBasis::WendlandC6, 0, 1.2).ofSquared(r2) ==
        Approx(std::pow(1 - q, 8) * (32 * q * q * q + 25 * q * q + 8 * q + 1)));
  CHECK(RadialBasis(RbfBasis::WendlandC2, 0, 0.2).ofSquared(r2) == 0.0);
  CHECK(RadialBasis(RbfBasis::WendlandC2, 0, 1.2).ofSquared(0) == 1.0);
  CHECK_THROWS_AS(RadialBasis(RbfBasis::Gaussian, 0, 0), ConfigError);
  CHECK_THROWS_AS(RadialBasis(RbfBasis::WendlandC4, 1, 0), ConfigError);
}

TEST_CASE("every basis maps a smooth field accurately, global and partition of unity", "[mapping][rbf]") {
  const mesh::Mesh source = test::cylinderQuads("Fluid-Wall", 1.0, 2.0, 32, 10);
  const mesh::Mesh target = test::cylinderTriangles("Solid-Wall", 1.0, 2.0, 0.17);
  const std::vector<double> in = test::sample(source, test::smooth);
  const std::vector<double> exact = test::sample(target, test::smooth);
  struct Case {
    RbfBasis basis;
    double shape, support;
    config::RbfPolynomial polynomial;
    double tolerance;
  };
  const auto linear = config::RbfPolynomial::Linear, none = config::RbfPolynomial::None;
  // Spacing about 0.2, the field of order 1: bounds about 1.5 times what each measures here.
  // Without the polynomial, a basis does not reproduce the field's constant part exactly, which
  // shows near the open ends.
  const std::vector<Case> cases = {
      {RbfBasis::ThinPlateSpline, 0, 0, linear, 0.01},
      {RbfBasis::Gaussian, 3.0, 0, linear, 0.01},
      {RbfBasis::Gaussian, 3.0, 0, none, 0.11},
      {RbfBasis::InverseMultiquadric, 3.0, 0, none, 0.045},
      {RbfBasis::WendlandC2, 0, 1.0, linear, 0.016},
      {RbfBasis::WendlandC4, 0, 1.0, none, 0.12},
      {RbfBasis::WendlandC6, 0, 1.0, linear, 0.02},
  };
  for (const Case& c : cases) {
    for (auto method : {config::MappingMethod::RbfGlobal, config::MappingMethod::RbfPum}) {
      config::MappingSettings s;
      s.basis = c.basis;
      s.shapeParameter = c.shape;
      s.supportRadius = c.support;
      s.polynomial = c.polynomial;
      auto mapping = mapping::makeMapping(method, s);
      INFO(mapping->name() << " basis " << static_cast<int>(c.basis) << " polynomial "
                           << (c.polynomial == linear));
      mapping->compute(source, target);
      std::vector<double> out(target.vertexCount());
      mapping->map(in, out, 1);
      CHECK(test::maxDifference(out, exact) < c.tolerance);
    }
  }
}

TEST_CASE("rbf-pum: clusters of about cluster-size vertices, few per point", "[mapping][rbf]") {
  const mesh::Mesh source = test::cylinderQuads("Fluid-Wall", 1.0, 2.0, 96, 32);
  const mesh::Mesh target = test::cylinderTriangles("Solid-Wall", 1.0, 2.0, 0.05);
  for (std::size_t size : {20ul, 50ul, 120ul}) {
    mapping::RbfPumMapping mapping(config::MappingConstraint::Consistent,
                                   mapping::RadialBasis(RbfBasis::ThinPlateSpline, 0, 0), true,
                                   size, 0.15);
    mapping.compute(source, target);
    INFO("cluster size " << size << ": " << mapping.clusterCount() << " clusters, "
                         << mapping.meanCoverage() << " per target vertex");
    // Each cluster holds about `size` of the source's vertices, counted over their weight reach.
    const double perCluster = static_cast<double>(source.vertexCount()) / mapping.clusterCount();
    CHECK(perCluster > 0.1 * size);
    CHECK(perCluster < 0.6 * size);
    CHECK(mapping.meanCoverage() >= 1.0);
    CHECK(mapping.meanCoverage() < 2.5);
  }
}

TEST_CASE("RBF systems that cannot work are refused", "[mapping][rbf]") {
  const mesh::Mesh source = test::cylinderQuads("Fluid-Wall", 1.0, 2.0, 24, 8);
  const mesh::Mesh target = test::cylinderTriangles("Solid-Wall", 1.0, 2.0, 0.2);
  // A Gaussian so flat that the matrix is numerically singular.
  config::MappingSettings flat;
  flat.basis = RbfBasis::Gaussian;
  flat.shapeParameter = 1e-4;
  flat.polynomial = config::RbfPolynomial::None;
  auto mapping = mapping::makeMapping(config::MappingMethod::RbfGlobal, flat);
  CHECK_THROWS_AS(mapping->compute(source, target), DataError);
  CHECK_THROWS_WITH(mapping->compute(source, target),
                    Catch::Matchers::Contains("singular") && Catch::Matchers::Contains("Fluid-Wall") &&
                        Catch::Matchers::Contains("shape-parameter"));
  // Too many vertices for one dense system.
  mesh::Mesh big;
  big.name = "Fluid-Wall";
  for (std::size_t i = 0; i <= mapping::RbfGlobalMapping::kMaxVertices; ++i)
    big.coordinates.insert(big.coordinates.end(), {static_cast<double>(i), 0.5 * (i % 7), 0});
  auto global = mapping::makeMapping(config::MappingMethod::RbfGlobal);
  CHECK_THROWS_WITH(global->compute(big, target), Catch::Matchers::Contains("use method: rbf-pum"));
  // A thin-plate spline without the polynomial it needs.
  config::MappingSettings bare;
  bare.polynomial = config::RbfPolynomial::None;
  CHECK_THROWS_AS(mapping::makeMapping(config::MappingMethod::RbfPum, bare), ConfigError);
}

TEST_CASE("RBF on a flat mesh: the missing direction is left out of the polynomial", "[mapping][rbf]") {
  // A planar grid: 1, x, y, z are linearly dependent on it; linear fields must still be exact.
  mesh::Mesh plate, probe;
  plate.name = "Plate";
  probe.name = "Probe";
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) {
      plate.coordinates.insert(plate.coordinates.end(), {0.1 * i, 0.1 * j, 0.3});
      probe.coordinates.insert(probe.coordinates.end(), {0.05 + 0.09 * i, 0.03 + 0.09 * j, 0.3});
    }
  const auto linear = [](double x, double y, double) { return 2 - x + 3 * y; };
  for (auto method : {config::MappingMethod::RbfGlobal, config::MappingMethod::RbfPum}) {
    auto mapping = mapping::makeMapping(method);
    mapping->compute(plate, probe);
    std::vector<double> out(probe.vertexCount());
    mapping->map(test::sample(plate, linear), out, 1);
    CHECK(test::maxDifference(out, test::sample(probe, linear)) < 1e-10);
  }
}
