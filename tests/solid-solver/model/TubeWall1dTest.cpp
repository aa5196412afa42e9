// The tube wall: the tube law applied vertex by vertex, refusing pressures the law cannot take.
#include "common/Error.hpp"
#include "solid-solver/model/TubeWall1d.hpp"

#include <catch2/catch.hpp>

#include <limits>
#include <vector>

TEST_CASE("tube wall solves pointwise and rejects pressures outside the law", "[tube-wall]") {
  const systole::solid::TubeWall1d wall(systole::solid::TubeWall1dSettings{});
  REQUIRE(wall.vertexCount() == 101);
  const auto x = wall.vertexPositions();
  CHECK(x.front() == 0.0);
  CHECK(x[50] == Approx(5.0));
  CHECK(x.back() == 10.0);

  const std::vector<double> pressure = {1000.0, 0.0, -1000.0};
  std::vector<double> area(3);
  wall.solve(pressure, area);
  CHECK(area[0] == Approx(1.123159893539984).epsilon(1e-13));
  CHECK(area[1] == 1.0);
  CHECK(area[2] == Approx(0.8960404741912608).epsilon(1e-13));

  std::vector<double> bad = {0.0, 2.0 * wall.law().stiffness()};
  area.resize(bad.size());
  CHECK_THROWS_AS(wall.solve(bad, area), systole::DataError);
  bad[1] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(wall.solve(bad, area), Catch::Contains("vertex 1"));
}
