// convert: pressure-to-force through CouplingData: the reader receives Force (3 per vertex) on its
// own, non-matching mesh, and the conservative mapping carries the pressure integral exactly.
#include "coupler/mapping/MappingFactory.hpp"
#include "coupler/scheme/CouplingData.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace systole;

namespace {

// An n × n grid of quads on the unit square z = 0, vertex order counter-clockwise seen from +z,
// so the area vectors point along +z.
mesh::Mesh grid(int n, const std::string& name, double shift) {
  mesh::Mesh m;
  m.name = name;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.coordinates.insert(m.coordinates.end(), {std::fmin(1.0, i / double(n) + shift * (i > 0 && i < n)),
                                                 j / double(n), 0.0});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      m.quads.insert(m.quads.end(), {a, a + 1, a + n + 2, a + n + 1});
    }
  return m;
}

} // namespace

TEST_CASE("pressure-to-force: the reader gets Force whose total is the pressure integral",
          "[scheme][mapping]") {
  const mesh::Mesh fluid = grid(8, "Fluid-Faces", 0.0);
  mesh::Mesh solid = grid(5, "Solid-Nodes", 0.013); // interior vertices shifted: non-matching
  solid.quads.clear();                              // a point cloud is enough for the reader

  scheme::CouplingData d;
  d.settings.data = "Pressure";
  d.settings.dimension = 1;
  d.settings.convert = config::DataConversion::PressureToForce;
  d.settings.readData = "Force";
  d.settings.readDimension = 3;
  d.settings.toMesh = solid.name;
  d.source = &fluid;
  d.target = &solid;
  config::MappingSettings conservative;
  conservative.constraint = config::MappingConstraint::Conservative;
  d.mapping = mapping::makeMapping(config::MappingMethod::NearestNeighbor, conservative);
  d.mapping->compute(fluid, solid);
  d.toForce = std::make_unique<mapping::PressureToForce>(fluid);
  d.allocate();

  // p = 1000 (1 + x + 2 y): the vertex-patch sum of p_i a_i integrates a linear p exactly on
  // a uniform grid (each interior vertex owns a centred square), so the total is ∫ p dA = 2500.
  for (std::size_t i = 0; i < fluid.vertexCount(); ++i)
    d.sent[static_cast<Eigen::Index>(i)] = 1000.0 * (1.0 + fluid.vertex(i)[0] + 2.0 * fluid.vertex(i)[1]);

  const protocol::DataBlock block = d.mappedForReader();
  CHECK(block.data == "Force");
  CHECK(block.dimension == 3);
  REQUIRE(block.values.size() == 3 * solid.vertexCount());
  double total[3] = {0, 0, 0};
  for (std::size_t i = 0; i < block.values.size(); ++i) total[i % 3] += block.values[i];
  CHECK(total[0] == Approx(0.0).margin(1e-9));
  CHECK(total[1] == Approx(0.0).margin(1e-9));
  CHECK(total[2] == Approx(2500.0).epsilon(1e-12));
}
