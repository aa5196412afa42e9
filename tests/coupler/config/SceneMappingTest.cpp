// The `mapping:` and `convert:` keys of an exchange: shorthand and block forms, defaults, and
// every kind of mistake with its file:line message.
#include "common/Error.hpp"
#include "coupler/config/SceneLoader.hpp"

#include "tests/coupler/support/SceneErrors.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

using namespace systole::config;

namespace {

// The exchange under test is on line 13; `EXCHANGE` is replaced by its keys.
const char* const kScene = R"(scene: tube
time: {window: 0.1, end: 1.0}
participants:
  Fluid: {solver: systole-fluid, mesh: Fluid-Wall}
  Solid: {solver: systole-solid, mesh: Solid-Wall}
coupling:
  scheme: serial-implicit
  order: [Fluid, Solid]
  convergence:
    - {data: CrossSectionLength, relative: 1.0e-5}
  exchange:
    - {data: CrossSectionLength, from: Solid, to: Fluid}
    - {from: Fluid, to: Solid, EXCHANGE}
)";

std::string scene(const std::string& exchange) {
  std::string text = kScene;
  text.replace(text.find("EXCHANGE"), 8, exchange);
  return text;
}

const ExchangeSettings& exchangeOf(const Scene& s) { return s.coupling.exchanges.at(1); }

std::string errorOf(const std::string& exchange) {
  return systole::test::onlySceneError(scene(exchange), "m.yaml");
}

} // namespace

TEST_CASE("mapping: shorthand and defaults", "[scene][mapping]") {
  const Scene plain = loadSceneFromString(scene("data: Pressure"), "m.yaml");
  const ExchangeSettings& p = exchangeOf(plain);
  CHECK(p.mapping == MappingMethod::NearestNeighbor);
  CHECK(p.mappingSettings.constraint == MappingConstraint::Consistent);
  CHECK(p.convert == DataConversion::None);
  CHECK(p.readData == "Pressure");
  CHECK(p.readDimension == 1);
  const MappingSettings defaults;
  CHECK(p.mappingSettings.basis == defaults.basis);
  CHECK(p.mappingSettings.clusterSize == 50);
  CHECK(p.mappingSettings.overlap == 0.15);

  for (const auto& [text, method] :
       std::vector<std::pair<std::string, MappingMethod>>{
           {"nearest-neighbor", MappingMethod::NearestNeighbor},
           {"nearest-projection", MappingMethod::NearestProjection},
           {"rbf-global", MappingMethod::RbfGlobal},
           {"rbf-pum", MappingMethod::RbfPum}}) {
    const Scene s = loadSceneFromString(scene("data: Pressure, mapping: " + text), "m.yaml");
    CHECK(exchangeOf(s).mapping == method);
  }
  // Forces are totals: conservative unless said otherwise.
  const Scene force = loadSceneFromString(scene("data: Force, mapping: nearest-projection"), "m.yaml");
  CHECK(exchangeOf(force).mappingSettings.constraint == MappingConstraint::Conservative);
}

TEST_CASE("mapping: the block form reads every key", "[scene][mapping]") {
  const Scene s = loadSceneFromString(
      scene("data: Displacement, mapping: {method: rbf-pum, constraint: scaled-consistent, "
            "basis: wendland-c4, support-radius: 0.02, polynomial: none, cluster-size: 80, "
            "overlap: 0.3}"),
      "m.yaml");
  const ExchangeSettings& x = exchangeOf(s);
  CHECK(x.mapping == MappingMethod::RbfPum);
  CHECK(x.mappingSettings.constraint == MappingConstraint::ScaledConsistent);
  CHECK(x.mappingSettings.basis == RbfBasis::WendlandC4);
  CHECK(x.mappingSettings.supportRadius == 0.02);
  CHECK(x.mappingSettings.polynomial == RbfPolynomial::None);
  CHECK(x.mappingSettings.clusterSize == 80);
  CHECK(x.mappingSettings.overlap == 0.3);

  const Scene g = loadSceneFromString(
      scene("data: Pressure, mapping: {method: rbf-global, basis: gaussian, shape-parameter: 40}"),
      "m.yaml");
  CHECK(exchangeOf(g).mappingSettings.basis == RbfBasis::Gaussian);
  CHECK(exchangeOf(g).mappingSettings.shapeParameter == 40.0);
  CHECK(exchangeOf(g).mappingSettings.polynomial == RbfPolynomial::Linear);
  // Block without a method: nearest-neighbor, like the shorthand's default.
  const Scene n = loadSceneFromString(scene("data: Force, mapping: {constraint: consistent}"), "m.yaml");
  CHECK(exchangeOf(n).mapping == MappingMethod::NearestNeighbor);
  CHECK(exchangeOf(n).mappingSettings.constraint == MappingConstraint::Consistent);
}

TEST_CASE("convert: pressure-to-force", "[scene][mapping]") {
  const Scene s = loadSceneFromString(
      scene("data: Pressure, convert: pressure-to-force, mapping: nearest-projection"), "m.yaml");
  const ExchangeSettings& x = exchangeOf(s);
  CHECK(x.convert == DataConversion::PressureToForce);
  CHECK(x.readData == "Force");
  CHECK(x.readDimension == 3);
  CHECK(x.dimension == 1);
  CHECK(x.mappingSettings.constraint == MappingConstraint::Conservative);

  CHECK(errorOf("data: Displacement, convert: pressure-to-force") ==
        "m.yaml:13: coupling.exchange[1].convert: converts a scalar pressure, but "
        "'Displacement' has dimension 3; exchange the pressure (dimension 1)");
  CHECK(errorOf("data: Pressure, convert: pressure-to-force, mapping: {method: rbf-pum, "
                "constraint: consistent}") ==
        "m.yaml:13: coupling.exchange[1].mapping.constraint: must be conservative with convert: "
        "pressure-to-force (nodal forces are totals); drop constraint: or set it to conservative");
  CHECK(errorOf("data: Pressure, convert: force") ==
        "m.yaml:13: coupling.exchange[1].convert: 'force' is not one of: none, pressure-to-force");
}

TEST_CASE("mapping: mistakes are reported with their line", "[scene][mapping]") {
  CHECK(errorOf("data: Pressure, mapping: rbf-pu") ==
        "m.yaml:13: coupling.exchange[1].mapping: 'rbf-pu' is not one of: nearest-neighbor, "
        "nearest-projection, rbf-global, rbf-pum; did you mean 'rbf-pum'?");
  CHECK(errorOf("data: Pressure, mapping: {method: rbf-pum, bases: gaussian}") ==
        "m.yaml:13: coupling.exchange[1].mapping.bases: unknown key 'bases'; did you mean 'basis'?");
  CHECK(errorOf("data: Pressure, mapping: {method: nearest-projection, basis: gaussian}") ==
        "m.yaml:13: coupling.exchange[1].mapping.basis: applies only to method: rbf-global or "
        "rbf-pum");
  CHECK(errorOf("data: Pressure, mapping: {method: rbf-global, cluster-size: 20}") ==
        "m.yaml:13: coupling.exchange[1].mapping.cluster-size: applies only to method: rbf-pum");
  CHECK(errorOf("data: Pressure, mapping: {method: rbf-global, basis: gaussian}") ==
        "m.yaml:13: coupling.exchange[1].mapping: missing required key 'shape-parameter' (e in "
        "[1/m] of basis: gaussian; about 1 / (a few mesh spacings))");
  CHECK(errorOf("data: Pressure, mapping: {method: rbf-pum, basis: wendland-c2}") ==
        "m.yaml:13: coupling.exchange[1].mapping: missing required key 'support-radius' ([m] of "
        "basis: wendland-c2; several mesh spacings)");
  CHECK(errorOf("data: Pressure, mapping: {method: rbf-pum, support-radius: 0.1}") ==
        "m.yaml:13: coupling.exchange[1].mapping.support-radius: applies only to method: "
        "rbf-global or rbf-pum with basis: wendland-c2, wendland-c4 or wendland-c6");
  CHECK(errorOf("data: Pressure, mapping: {method: rbf-pum, polynomial: none}") ==
        "m.yaml:13: coupling.exchange[1].mapping.polynomial: basis: thin-plate-spline needs "
        "polynomial: linear (it is only conditionally positive definite); drop polynomial: or "
        "pick another basis");
  CHECK_THAT(errorOf("data: Pressure, mapping: {method: rbf-pum, overlap: 0.95}"),
             Catch::Matchers::StartsWith("m.yaml:13: coupling.exchange[1].mapping.overlap:"));
  CHECK_THAT(errorOf("data: Pressure, mapping: {method: rbf-global, basis: gaussian, "
                     "shape-parameter: -1}"),
             Catch::Matchers::StartsWith("m.yaml:13: coupling.exchange[1].mapping.shape-parameter:"));
  CHECK_THAT(errorOf("data: Pressure, mapping: {method: rbf-pum, cluster-size: 2}"),
             Catch::Matchers::StartsWith("m.yaml:13: coupling.exchange[1].mapping.cluster-size:"));
  // A misspelled method: its other keys are not judged against it.
  CHECK(errorOf("data: Pressure, mapping: {method: rbf, basis: gaussian, shape-parameter: 3}") ==
        "m.yaml:13: coupling.exchange[1].mapping.method: 'rbf' is not one of: nearest-neighbor, "
        "nearest-projection, rbf-global, rbf-pum");
  // Likewise a misspelled basis.
  CHECK(errorOf("data: Pressure, mapping: {method: rbf-pum, basis: gausian, shape-parameter: 3}") ==
        "m.yaml:13: coupling.exchange[1].mapping.basis: 'gausian' is not one of: thin-plate-spline, "
        "gaussian, inverse-multiquadric, wendland-c2, wendland-c4, wendland-c6; did you mean "
        "'gaussian'?");
}
