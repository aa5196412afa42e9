// The `check-overlap:` key of an exchange: on by default, loosened with a tolerance, switched off
// with false, and every mistake reported with its line.
#include "coupler/config/SceneLoader.hpp"

#include "tests/coupler/support/SceneErrors.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace systole::config;

namespace {

// The exchange under test is on line 10; `EXCHANGE` is replaced by its extra keys.
const char* const kScene = R"(scene: flag
time: {window: 0.1, end: 1.0}
participants:
  Fluid: {solver: systole-fluid, mesh: Fluid-Flag}
  Solid: {solver: systole-solid, mesh: Solid-Flag}
coupling:
  scheme: serial-explicit
  order: [Fluid, Solid]
  exchange:
    - {data: Pressure, from: Fluid, to: Solid, mapping: nearest-projection EXCHANGE}
    - {data: Displacement, from: Solid, to: Fluid}
)";

std::string scene(const std::string& keys) {
  std::string text = kScene;
  text.replace(text.find(" EXCHANGE"), 9, keys.empty() ? "" : ", " + keys);
  return text;
}

const ExchangeSettings& first(const Scene& s) { return s.coupling.exchanges.at(0); }

std::string errorOf(const std::string& keys) {
  return systole::test::onlySceneError(scene(keys), "o.yaml");
}

} // namespace

TEST_CASE("check-overlap: on by default, a tolerance, or off", "[scene][overlap]") {
  const Scene plain = loadSceneFromString(scene(""), "o.yaml");
  CHECK(first(plain).checkOverlap);
  CHECK(first(plain).overlapTolerance == 0.5);
  CHECK(plain.coupling.exchanges.at(1).checkOverlap); // per exchange

  const Scene loose = loadSceneFromString(scene("check-overlap: {tolerance: 3}"), "o.yaml");
  CHECK(first(loose).checkOverlap);
  CHECK(first(loose).overlapTolerance == 3.0);
  CHECK(loose.coupling.exchanges.at(1).overlapTolerance == 0.5);

  const Scene off = loadSceneFromString(scene("check-overlap: false"), "o.yaml");
  CHECK_FALSE(first(off).checkOverlap);
  CHECK(off.coupling.exchanges.at(1).checkOverlap);
  CHECK(first(loadSceneFromString(scene("check-overlap: true"), "o.yaml")).checkOverlap);
  CHECK(first(loadSceneFromString(scene("check-overlap: {}"), "o.yaml")).overlapTolerance == 0.5);
}

TEST_CASE("check-overlap: mistakes are reported with their line", "[scene][overlap]") {
  CHECK(errorOf("check-overlap: {tolerence: 2}") ==
        "o.yaml:10: coupling.exchange[0].check-overlap.tolerence: unknown key 'tolerence'; did you "
        "mean 'tolerance'?");
  CHECK(errorOf("check-overlap: {tolerance: 0}") ==
        "o.yaml:10: coupling.exchange[0].check-overlap.tolerance: must be > 0, got 0");
  CHECK(errorOf("check-overlap: {tolerance: wide}") ==
        "o.yaml:10: coupling.exchange[0].check-overlap.tolerance: expected a number, got 'wide'");
  CHECK(errorOf("check-overlap: no") ==
        "o.yaml:10: coupling.exchange[0].check-overlap: expected false, true or {tolerance: F} "
        "(F > 0: how many local mesh sizes the reader's mesh may lie off the writer's), got 'no'");
  CHECK(errorOf("check-overlap: [2]") ==
        "o.yaml:10: coupling.exchange[0].check-overlap: expected false, true or {tolerance: F} "
        "(F > 0: how many local mesh sizes the reader's mesh may lie off the writer's), got a list");
  CHECK(errorOf("check-overlaps: false") ==
        "o.yaml:10: coupling.exchange[0].check-overlaps: unknown key 'check-overlaps'; did you mean "
        "'check-overlap'?");
}
