// Scene keys of the acceleration methods, the parallel schemes and divergence detection.
#include "coupler/config/SceneLoader.hpp"
#include "common/Error.hpp"

#include <catch2/catch.hpp>

using namespace systole::config;

namespace {
std::string scene(const std::string& scheme, const std::string& tail) {
  return "scene: s\ntime: {window: 0.1, end: 1.0}\nparticipants:\n"
         "  Fluid: {solver: f, mesh: F}\n  Solid: {solver: s, mesh: S}\n"
         "coupling:\n  scheme: " + scheme + "\n" + (scheme.rfind("serial", 0) == 0 ? "  order: [Fluid, Solid]\n" : "") +
         "  exchange:\n    - {data: Force, from: Fluid, to: Solid}\n"
         "    - {data: Displacement, from: Solid, to: Fluid}\n" + tail;
}
std::string errorOf(const std::string& text) {
  try {
    loadSceneFromString(text, "t.yaml");
  } catch (const systole::ConfigError& e) {
    return e.what();
  }
  return "";
}
const std::string kConvergence = "  convergence: [{data: Displacement, residual-relative: 1.0e-3}]\n";
} // namespace

TEST_CASE("IQN settings are read with their defaults", "[scene][acceleration]") {
  const Scene s = loadSceneFromString(
      scene("parallel-implicit", kConvergence +
                                     "  acceleration:\n    method: iqn-imvj\n    data: [Displacement, Force]\n"
                                     "    initial-relaxation: 0.2\n    columns: 30\n"
                                     "    complement-relaxation: 0.3\n"
                                     "    filter: {type: qr1, limit: 1.0e-2}\n"
                                     "    preconditioner: {type: constant, factors: [1.0, 1.0e-3]}\n"
                                     "    restart: {mode: zero, chunk-windows: 4}\n"
                                     "  divergence: {growing-iterations: 3, growth-factor: 100}\n"),
      "t.yaml");
  const auto& a = s.coupling.acceleration;
  CHECK(s.coupling.scheme == SchemeKind::ParallelImplicit);
  CHECK(s.coupling.order == std::vector<std::string>{"Fluid", "Solid"}); // default: all, in order
  CHECK(s.coupling.convergence[0].kind == ConvergenceKind::ResidualRelative);
  CHECK(a.method == AccelerationMethod::IqnImvj);
  CHECK(a.data == std::vector<std::string>{"Displacement", "Force"});
  CHECK(a.initialRelaxation == 0.2);
  CHECK(a.columns == 30);
  CHECK(a.complementRelaxation == 0.3);
  CHECK(a.filter == QrFilter::Qr1);
  CHECK(a.filterLimit == 1e-2);
  CHECK(a.preconditioner == PreconditionerKind::Constant);
  CHECK(a.preconditionerFactors == std::vector<double>{1.0, 1e-3});
  CHECK(a.restart == ImvjRestart::Zero);
  CHECK(a.chunkWindows == 4);
  CHECK(s.coupling.divergence.growingIterations == 3);
  CHECK(s.coupling.divergence.growthFactor == 100);
  const Scene d = loadSceneFromString(
      scene("serial-implicit", kConvergence + "  acceleration: {method: iqn-ils, data: [Displacement]}\n"), "t.yaml");
  CHECK(d.coupling.acceleration.reuseWindows == 8);
  CHECK(d.coupling.acceleration.complementRelaxation == 1.0);
  CHECK(d.coupling.acceleration.filter == QrFilter::Qr2);
  CHECK(d.coupling.acceleration.preconditioner == PreconditionerKind::ResidualSum);
}

TEST_CASE("acceleration keys that do not fit the method are refused", "[scene][acceleration]") {
  CHECK_THAT(errorOf(scene("serial-implicit", kConvergence +
                                                  "  acceleration: {method: aitken, data: [Displacement], columns: 5}\n")),
             Catch::Contains("coupling.acceleration.columns: applies only to method: iqn-ils, iqn-imvj"));
  CHECK_THAT(errorOf(scene("serial-implicit", kConvergence +
                                                  "  acceleration: {method: iqn-imvj, data: [Displacement], reuse-windows: 2}\n")),
             Catch::Contains("reuse-windows: applies only to method: iqn-ils"));
  CHECK_THAT(errorOf(scene("serial-implicit", kConvergence +
                                                  "  acceleration: {method: aitken, data: [Displacement], complement-relaxation: 0.5}\n")),
             Catch::Contains("complement-relaxation: applies only to method: iqn-ils, iqn-imvj"));
  CHECK_THAT(errorOf(scene("serial-implicit", kConvergence +
                                                  "  acceleration: {method: iqn-ils, data: [Displacement], complement-relaxation: 0}\n")),
             Catch::Contains("complement-relaxation"));
  CHECK_THAT(errorOf(scene("parallel-implicit", kConvergence +
                                                    "  acceleration: {method: iqn-ils, data: [Force], preconditioner: {type: constant}}\n")),
             Catch::Contains("missing required key 'factors'"));
  CHECK_THAT(errorOf(scene("parallel-implicit", kConvergence +
                                                    "  acceleration: {method: iqn-ils, data: [Force], filter: {type: qr3}}\n")),
             Catch::Contains("'qr3' is not one of: none, qr1, qr2"));
  CHECK_THAT(errorOf(scene("parallel-explicit", kConvergence)),
             Catch::Contains("coupling.convergence: applies only to implicit schemes"));
  // Parallel schemes may accelerate either participant's data; serial ones only the second's.
  CHECK(errorOf(scene("parallel-implicit", kConvergence + "  acceleration: {method: aitken, data: [Force]}\n")).empty());
  CHECK_THAT(errorOf(scene("serial-implicit", kConvergence + "  acceleration: {method: aitken, data: [Force]}\n")),
             Catch::Contains("first participant of the serial scheme"));
}
