#include "common/Error.hpp"
#include "coupler/mapping/MappingFactory.hpp"
#include "coupler/mapping/NearestNeighborMapping.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

using systole::mapping::NearestNeighborMapping;
using systole::mesh::Mesh;

namespace {
// n vertices on the x axis, x_i = offset + i * spacing.
Mesh line(const char* name, int n, double spacing, double offset = 0.0) {
  Mesh mesh;
  mesh.name = name;
  mesh.owner = name;
  for (int i = 0; i < n; ++i)
    mesh.coordinates.insert(mesh.coordinates.end(), {offset + i * spacing, 0.0, 0.0});
  return mesh;
}
} // namespace

TEST_CASE("NearestNeighborMapping: non-matching point sets, hand-checked", "[mapping]") {
  // Source at x = 0, 1, 2, 3; target at x = 0.4, 0.6, 2.9, -5 (off the end), 1.45.
  const Mesh source = line("Fluid-Nodes", 4, 1.0);
  Mesh target;
  target.name = "Solid-Nodes";
  target.coordinates = {0.4, 0, 0, 0.6, 0.1, 0, 2.9, 0, -0.2, -5, 0, 0, 1.45, 0, 0};
  NearestNeighborMapping mapping;
  mapping.compute(source, target);
  const std::vector<double> in = {10, 11, 12, 13};
  std::vector<double> out(5, -1.0);
  mapping.map(in, out, 1);
  CHECK(out == std::vector<double>{10, 11, 13, 10, 11});
  CHECK(mapping.name() == "nearest-neighbor");
}

TEST_CASE("NearestNeighborMapping: reversed vertex order", "[mapping]") {
  // Same positions, target listed backwards: the mapping must follow positions, not ids.
  const Mesh source = line("Fluid-Nodes", 5, 0.25);
  Mesh target = line("Solid-Nodes", 5, -0.25, 1.0); // x = 1, 0.75, ..., 0
  NearestNeighborMapping mapping;
  mapping.compute(source, target);
  const std::vector<double> in = {1, 2, 3, 4, 5};
  std::vector<double> out(5);
  mapping.map(in, out, 1);
  CHECK(out == std::vector<double>{5, 4, 3, 2, 1});
}

TEST_CASE("NearestNeighborMapping: target twice as fine", "[mapping]") {
  // Source cell centres at 0.5, 1.5, ..., 9.5; target at 0.25, 0.75, ..., 9.75: each source value
  // lands on its two nearest target vertices.
  const Mesh source = line("Fluid-Nodes", 10, 1.0, 0.5);
  const Mesh target = line("Solid-Nodes", 20, 0.5, 0.25);
  NearestNeighborMapping mapping;
  mapping.compute(source, target);
  std::vector<double> in(10);
  for (int i = 0; i < 10; ++i) in[i] = i * i;
  std::vector<double> out(20);
  mapping.map(in, out, 1);
  for (int t = 0; t < 20; ++t) CHECK(out[t] == in[t / 2]);

  // And back, from fine to coarse: each coarse vertex has one fine vertex at 0.25 on either side;
  // offset the fine mesh slightly so that the nearest is unambiguous (the left one, 0.24 away).
  const Mesh fine = line("Fine", 20, 0.5, 0.26);
  NearestNeighborMapping back;
  back.compute(fine, source);
  std::vector<double> fineValues(20), coarse(10);
  for (int t = 0; t < 20; ++t) fineValues[t] = 100 + t;
  back.map(fineValues, coarse, 1);
  for (int i = 0; i < 10; ++i) CHECK(coarse[i] == 100 + 2 * i);
}

TEST_CASE("NearestNeighborMapping: 3-dimensional data keeps components together", "[mapping]") {
  const Mesh source = line("Fluid-Nodes", 3, 1.0);      // x = 0, 1, 2
  const Mesh target = line("Solid-Nodes", 2, 1.0, 1.9); // x = 1.9, 2.9 -> both nearest source 2
  NearestNeighborMapping mapping;
  mapping.compute(source, target);
  const std::vector<double> in = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  std::vector<double> out(6);
  mapping.map(in, out, 3);
  CHECK(out == std::vector<double>{7, 8, 9, 7, 8, 9});

  const Mesh reversed = line("Solid-Nodes", 3, -1.0, 2.0); // x = 2, 1, 0
  mapping.compute(source, reversed);
  std::vector<double> out3(9);
  mapping.map(in, out3, 3);
  CHECK(out3 == std::vector<double>{7, 8, 9, 4, 5, 6, 1, 2, 3});
}

TEST_CASE("Mapping: size mismatch names meshes and expected size", "[mapping]") {
  const Mesh source = line("Fluid-Nodes", 101, 0.01);
  const Mesh target = line("Solid-Nodes", 50, 0.02);
  NearestNeighborMapping mapping;
  mapping.compute(source, target);
  std::vector<double> in(10), out(150);
  CHECK_THROWS_MATCHES(
      mapping.map(in, out, 3), systole::DataError,
      Catch::Matchers::Message(
          "mapping Fluid-Nodes -> Solid-Nodes: got 10 source values, expected 303 (3 x 101)"));
  std::vector<double> in303(303), out49(49);
  CHECK_THROWS_MATCHES(
      mapping.map(in303, out49, 3), systole::DataError,
      Catch::Matchers::Message(
          "mapping Fluid-Nodes -> Solid-Nodes: got 49 target values, expected 150 (3 x 50)"));
  std::vector<double> in101(101), out50(50);
  CHECK_NOTHROW(mapping.map(in101, out50, 1));
  CHECK_THROWS_AS(mapping.map(in101, out50, 2), systole::DataError);
  CHECK_THROWS_WITH(mapping.map(in101, out50, 2),
                    Catch::Matchers::Contains("dimension 2 is not supported"));
}

TEST_CASE("Mapping: map before compute is an error", "[mapping]") {
  NearestNeighborMapping mapping;
  std::vector<double> in(3), out(3);
  CHECK_THROWS_AS(mapping.map(in, out, 1), systole::Error);
  CHECK_THROWS_WITH(mapping.map(in, out, 1), Catch::Matchers::Contains("before compute()"));

  // A failed compute leaves the mapping uncomputed, even if an earlier compute succeeded.
  const Mesh good = line("Fluid-Nodes", 3, 1.0);
  mapping.compute(good, good);
  Mesh bad = line("Solid-Nodes", 3, 0.0); // all vertices coincide
  CHECK_THROWS_AS(mapping.compute(good, bad), systole::DataError);
  CHECK_THROWS_AS(mapping.map(in, out, 1), systole::Error);
  CHECK_THROWS_WITH(mapping.map(in, out, 1), Catch::Matchers::Contains("before compute()"));
}

TEST_CASE("Mapping: compute validates both meshes", "[mapping]") {
  const Mesh good = line("Fluid-Nodes", 3, 1.0);
  Mesh empty;
  empty.name = "Solid-Nodes";
  empty.owner = "Solid";
  NearestNeighborMapping mapping;
  CHECK_THROWS_AS(mapping.compute(good, empty), systole::DataError);
  CHECK_THROWS_WITH(mapping.compute(good, empty),
                    Catch::Matchers::Contains("mesh Solid-Nodes of participant Solid"));
  CHECK_THROWS_AS(mapping.compute(empty, good), systole::DataError);
  CHECK_THROWS_WITH(mapping.compute(empty, good),
                    Catch::Matchers::Contains("mesh Solid-Nodes of participant Solid"));
}

TEST_CASE("MappingFactory: builds every method", "[mapping]") {
  using systole::config::MappingMethod;
  const std::vector<std::pair<MappingMethod, std::string>> methods = {
      {MappingMethod::NearestNeighbor, "nearest-neighbor"},
      {MappingMethod::NearestProjection, "nearest-projection"},
      {MappingMethod::RbfGlobal, "rbf-global"},
      {MappingMethod::RbfPum, "rbf-pum"}};
  for (const auto& [method, name] : methods) {
    systole::config::MappingSettings settings;
    settings.constraint = systole::config::MappingConstraint::Conservative;
    auto mapping = systole::mapping::makeMapping(method, settings);
    REQUIRE(mapping);
    CHECK(mapping->name() == name);
    CHECK(mapping->constraint() == systole::config::MappingConstraint::Conservative);
  }
  CHECK_THROWS_AS(systole::mapping::makeMapping(static_cast<MappingMethod>(99)),
                  systole::ConfigError);
}

TEST_CASE("NearestNeighborMapping: conservative adds each value to one target vertex", "[mapping]") {
  // Source at x = 0, 1, 2, 3 (forces 1, 2, 3, 4); target at x = 0.2, 2.6: the reverse
  // nearest neighbours are 0, 1 -> target 0 and 2, 3 -> target 1.
  const Mesh source = line("Fluid-Nodes", 4, 1.0);
  const Mesh target = line("Solid-Nodes", 2, 2.4, 0.2);
  NearestNeighborMapping mapping(systole::config::MappingConstraint::Conservative);
  mapping.compute(source, target);
  std::vector<double> out(2, -1.0);
  mapping.map(std::vector<double>{1, 2, 3, 4}, out, 1);
  CHECK(out == std::vector<double>{3, 7});
}
