// Three participants in one implicit loop (parallel-implicit): A, B and C each read the other two
// and write one scalar field; the coupled linear system has a known solution.
#include "coupler/config/SceneLoader.hpp"
#include "coupler/mapping/MappingFactory.hpp"
#include "coupler/scheme/CouplingScheme.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <map>
#include <optional>

using namespace systole;

namespace {

const char* kScene = R"(scene: three
time: {window: 0.1, end: 0.3}
participants:
  A: {solver: a, mesh: MA}
  B: {solver: b, mesh: MB}
  C: {solver: c, mesh: MC}
coupling:
  scheme: parallel-implicit
  exchange:
    - {data: Pressure, from: A, to: B}
    - {data: Pressure, from: A, to: C}
    - {data: Temperature, from: B, to: A}
    - {data: Temperature, from: B, to: C}
    - {data: CrossSectionLength, from: C, to: A}
    - {data: CrossSectionLength, from: C, to: B}
  convergence:
    - {data: Pressure, relative: 1.0e-10}
    - {data: Temperature, relative: 1.0e-10}
    - {data: CrossSectionLength, relative: 1.0e-10}
  max-iterations: 60
  acceleration:
    method: iqn-ils
    data: [Pressure, Temperature, CrossSectionLength]
    initial-relaxation: 0.3
)";

// p = 1 - 0.9 (t + a), t = 2 + 0.8 p - 0.7 a, a = 0.5 + 1.1 p + 0.6 t: plain Jacobi diverges.
struct Three : scheme::SchemeIo {
  std::map<std::string, std::optional<protocol::Advance>> pending;
  void sendStep(const std::string& who, const protocol::Step& step) override {
    if (step.action == protocol::StepAction::Finish) return;
    std::map<std::string, double> in;
    for (const auto& b : step.data) in[b.data] = b.values[0];
    double out = 0;
    std::string data;
    if (who == "A") { out = 1 - 0.9 * (in["Temperature"] + in["CrossSectionLength"]); data = "Pressure"; }
    if (who == "B") { out = 2 + 0.8 * in["Pressure"] - 0.7 * in["CrossSectionLength"]; data = "Temperature"; }
    if (who == "C") { out = 0.5 + 1.1 * in["Pressure"] + 0.6 * in["Temperature"]; data = "CrossSectionLength"; }
    pending[who] = protocol::Advance{step.window, {protocol::DataBlock{"M" + who, data, 1, {out}}}};
  }
  protocol::Advance awaitAdvance(const std::string& who) override {
    REQUIRE(pending[who]);
    auto a = *pending[who];
    pending[who].reset();
    return a;
  }
};

struct Count : scheme::WindowObserver {
  std::vector<long> iterations;
  void onWindow(const scheme::WindowReport& r) override {
    CHECK(r.converged);
    iterations.push_back(r.iterations);
  }
};

} // namespace

TEST_CASE("three participants converge in one parallel-implicit loop", "[scheme][multi]") {
  const auto scene = config::loadSceneFromString(kScene, "three.yaml");
  std::map<std::string, mesh::Mesh> meshes;
  for (const char* p : {"A", "B", "C"}) {
    mesh::Mesh m;
    m.name = std::string("M") + p;
    m.owner = p;
    m.coordinates = {0, 0, 0};
    meshes[p] = m;
  }
  std::vector<scheme::CouplingData> data;
  for (const auto& e : scene.coupling.exchanges) {
    scheme::CouplingData d;
    d.settings = e;
    d.source = &meshes.at(e.from);
    d.target = &meshes.at(e.to);
    d.mapping = mapping::makeMapping(e.mapping);
    d.mapping->compute(*d.source, *d.target);
    d.allocate();
    data.push_back(std::move(d));
  }
  Three io;
  Count count;
  CHECK(scheme::makeScheme(scene, data, io, count)->run() == 0);
  REQUIRE(count.iterations.size() == 3);
  for (long k : count.iterations) CHECK(k <= 10);
  // Solve the 3x3 system directly: p + 0.9 t + 0.9 a = 1; -0.8 p + t + 0.7 a = 2; -1.1 p - 0.6 t + a = 0.5
  Eigen::Matrix3d m;
  m << 1, 0.9, 0.9, -0.8, 1, 0.7, -1.1, -0.6, 1;
  const Eigen::Vector3d x = m.partialPivLu().solve(Eigen::Vector3d(1, 2, 0.5));
  CHECK(data[0].output[0] == Approx(x[0]).epsilon(1e-8));
  CHECK(data[2].output[0] == Approx(x[1]).epsilon(1e-8));
  CHECK(data[4].output[0] == Approx(x[2]).epsilon(1e-8));
}
