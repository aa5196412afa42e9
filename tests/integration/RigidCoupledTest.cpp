// systole-rigid coupled implicitly (through `systole run` and the real coupler) with a pressure
// dummy whose load depends analytically on the plate angle: the plate must settle at the analytic
// coupled equilibrium, every window converged.
#include "tests/integration/support/Transport.hpp"
#include "tests/support/Csv.hpp"
#include "common/yaml/Settings.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

using namespace systole::test;

namespace {

// φ* = a / (k + a/φ1), a = P0 A (c - r)·x̂ for the plate along x hinged about z, from the scene's values.
double analyticEquilibrium(const std::string& scenePath) {
  const auto scene = systole::yaml::Settings::loadFile(scenePath);
  const auto participants = scene.child("participants");
  const auto dummy = participants.child("Pressure").child("settings");
  const auto body = participants.child("Rigid").child("settings").child("bodies").elements().at(0);
  const double p0 = dummy.number("pressure", 0.0), zeroAngle = dummy.number("zero-angle", 0.0);
  const double k = body.child("torsion-spring").number("stiffness", 0.0);
  const auto shape = body.child("shape");
  const std::vector<double> size = shape.child("size").numbers(), centre = shape.child("centre").numbers();
  const double a = p0 * size.at(0) * size.at(2) * centre.at(0);
  REQUIRE(scene.errors().empty());
  return a / (k + a / zeroAngle);
}

} // namespace

TEST_CASE("rigid hinged plate couples implicitly and settles at the analytic equilibrium",
          "[integration][rigid][transport]") {
  const std::string out = freshDir("rigid-coupled" + transportSuffix());
  const std::string scene = sceneFor(source("tests/integration/scenes/rigid-hinged-plate-coupled.yaml"), out);
  auto check = runToEnd(bin("systole"), {"check", scene}, {}, 30);
  INFO(check.out << check.err);
  REQUIRE(check.status.success());

  auto run = runToEnd(bin("systole"), {"run", scene}, {{"SYSTOLE_OUTPUT_DIR", out}}, 120);
  INFO(run.out << run.err);
  REQUIRE(run.status.success());

  const auto trajectoryTable = readCsvRows(out + "/trajectory-plate.csv");
  const auto& header = trajectoryTable.header;
  REQUIRE(std::find(header.begin(), header.end(), "angle") != header.end());
  const auto& trajectory = trajectoryTable.rows;
  REQUIRE(trajectory.size() == 101); // t = 0 and every window
  const double expected = analyticEquilibrium(scene);
  const double angle = trajectory.back().at(11), rate = trajectory.back().at(10);
  INFO("final angle " << angle << " rad, analytic equilibrium " << expected << " rad, rate " << rate);
  CHECK(trajectory.back().at(0) == Approx(4.0));
  CHECK(std::abs(angle - expected) < 1e-8);
  CHECK(std::abs(rate) < 1e-7);
  // The hinge point does not move, the plate stayed in the range the dummy's law is meant for.
  for (const auto& row : trajectory) {
    CHECK(row.at(1) == 0.0);
    CHECK(row.at(11) >= 0.0);
    CHECK(row.at(11) < 1.0);
  }

  const auto iterations = readCsvRows(out + "/iterations.csv").rows;
  REQUIRE(iterations.size() == 100);
  double most = 0.0;
  for (const auto& row : iterations) {
    CHECK(row.at(3) == 1.0); // converged
    most = std::max(most, row.at(2));
  }
  INFO("most coupling iterations in a window: " << most);
  CHECK(most < 30);
}
