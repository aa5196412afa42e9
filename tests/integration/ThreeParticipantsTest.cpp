// Three participants in one implicit loop, as real processes through `systole run`: the ring
// of tests/integration/scenes/three-ring.yaml converges to its closed-form fixed point in every
// window, and the same ring without acceleration is stopped as diverging.
#include "tests/support/Csv.hpp"
#include "tests/integration/support/Processes.hpp"
#include "common/yaml/Settings.hpp"

#include <fstream>
#include <map>
#include <sstream>

using namespace systole::test;

namespace {

struct Ring {
  double gain[3], offset[3];
  /// The fixed point (a, b, c) at position x and time t: a = gA c + sA, b = gB a + sB,
  /// c = gC b + sC with s = offset + x + t, solved for a, then b and c in turn.
  std::array<double, 3> fixedPoint(double x, double t) const {
    double s[3];
    for (int i = 0; i < 3; ++i) s[i] = offset[i] + x + t;
    const double a = (gain[0] * gain[2] * s[1] + gain[0] * s[2] + s[0]) /
                     (1.0 - gain[0] * gain[1] * gain[2]);
    const double b = gain[1] * a + s[1];
    return {a, b, gain[2] * b + s[2]};
  }
};

Ring ringOf(const std::string& scene) {
  const auto document = systole::yaml::Settings::loadFile(scene);
  Ring ring{};
  int i = 0;
  for (const char* name : {"A", "B", "C"}) {
    const auto s = document.child("participants").child(name).child("settings");
    ring.gain[i] = s.number("gain", 0.0);
    ring.offset[i++] = s.number("offset", 0.0);
  }
  return ring;
}

} // namespace

TEST_CASE("three participants converge in one parallel-implicit loop to the ring's fixed point",
          "[integration][multi]") {
  const std::string scene = source("tests/integration/scenes/three-ring.yaml");
  const std::string out = freshDir("three-ring");
  auto run = runToEnd(bin("systole"), {"run", scene}, {{"SYSTOLE_OUTPUT_DIR", out}}, 60);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());

  const Ring ring = ringOf(scene);
  const auto a = readCsv(out + "/watch-a.csv"), b = readCsv(out + "/watch-b.csv");
  REQUIRE(a.at("time").size() == 10);
  for (std::size_t w = 0; w < 10; ++w) {
    const auto expected = ring.fixedPoint(2.0, a.at("time")[w]);
    INFO("window " << w + 1);
    // Relative convergence 1e-10 on each data; the CSV keeps about 12 digits.
    CHECK(a.at("Ua")[w] == Approx(expected[0]).epsilon(1e-8));
    CHECK(a.at("Uc")[w] == Approx(expected[2]).epsilon(1e-8));
    CHECK(b.at("Ub")[w] == Approx(expected[1]).epsilon(1e-8));
  }
  const auto converged = readCsv(out + "/iterations.csv").at("converged");
  CHECK(converged == std::vector<double>(10, 1.0)); // every one of the 10 windows
}

TEST_CASE("the same ring without acceleration is stopped as diverging, naming the data",
          "[integration][multi]") {
  std::ifstream in(source("tests/integration/scenes/three-ring.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("  acceleration:");
  REQUIRE(at != std::string::npos);
  text = text.substr(0, at) + text.substr(text.find("output:"));
  const std::string out = freshDir("three-ring-plain");
  const std::string scene = out + "/scene.yaml";
  std::ofstream(scene) << text;
  auto run = runToEnd(bin("systole"), {"run", scene}, {{"SYSTOLE_OUTPUT_DIR", out}}, 60);
  INFO(run.out << run.err);
  CHECK_FALSE(run.status.success());
  CHECK_THAT(run.out + run.err, Catch::Contains("diverged") && Catch::Contains("window 1"));
}
