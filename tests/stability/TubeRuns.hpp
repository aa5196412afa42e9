#pragma once
// The elastic tube run end to end for one point of the stability grid: a scene made from
// configs/elastic-tube-1d.yaml with the wall stiffness, window and acceleration replaced, run with
// `systole run`, its outputs compared with the monolithic reference.
#include "tests/integration/support/Processes.hpp"
#include "tests/support/Csv.hpp"
#include "fluid-solver/model/MonolithicTube1d.hpp"
#include "fluid-solver/model/Tube1dSettings.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace systole::test {

struct TubeCase {
  double youngModulus = 1e4;
  double window = 0.01;
  int windows = 10;
  std::string acceleration; ///< the YAML block after "  acceleration:"
  double inletAmplitude = 3.0;
  long maxIterations = 40;
  /// Solid first and the fluid's Pressure accelerated, instead of the classic fluid first with
  /// the wall's CrossSectionLength accelerated (see TubeGridTest.cpp for why).
  bool solidFirst = true;
};

struct TubeResult {
  bool success = false;
  std::string log;            ///< launcher stdout + stderr
  std::vector<long> iterations;
  std::vector<int> converged;
  bool finiteOutputs = true;  ///< no NaN/Inf in any output file
  double deviation = NAN;     ///< max |p - p_mono| / max |p_mono| at the watch points
  double wall = 0.0;
};

inline std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// The rows of an output CSV (none if the run wrote none); clears `finite` on a NaN or infinity.
inline CsvTable readRows(const std::string& path, bool& finite) {
  if (!std::filesystem::exists(path)) return {};
  CsvTable table = readCsvRows(path);
  for (const auto& row : table.rows)
    for (double v : row)
      if (!std::isfinite(v)) finite = false;
  return table;
}

inline TubeResult runTube(const std::string& name, const TubeCase& c) {
  std::ifstream in(source("configs/elastic-tube-1d.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ostringstream e, w, end;
  e << c.youngModulus;
  w << c.window;
  end << c.window * c.windows;
  text = replaceAll(text, "young-modulus: 1.0e4", "young-modulus: " + e.str());
  text = replaceAll(text, "window: 0.01 ", "window: " + w.str() + " ");
  std::ostringstream amplitude;
  amplitude << c.inletAmplitude;
  text = replaceAll(text, "amplitude: 3,", "amplitude: " + amplitude.str() + ",");
  text = replaceAll(text, "max-iterations: 40", "max-iterations: " + std::to_string(c.maxIterations));
  text = replaceAll(text, "end: 1.0 ", "end: " + end.str() + " ");
  const auto acc = text.find("  acceleration:\n");
  REQUIRE(acc != std::string::npos);
  text = text.substr(0, acc) + "  acceleration:\n" + c.acceleration + "\n" +
         text.substr(text.find("\noutput:") + 1);
  if (c.solidFirst) {
    text = replaceAll(text, "order: [Fluid, Solid]", "order: [Solid, Fluid]");
    text = replaceAll(text, "{data: CrossSectionLength, from: Solid, to: Fluid, initialize: true}",
                      "{data: CrossSectionLength, from: Solid, to: Fluid}");
    text = replaceAll(text, "data: [CrossSectionLength]", "data: [Pressure]");
  }
  const std::string out = freshDir(name);
  const std::string scene = out + "/scene.yaml";
  std::ofstream(scene) << text;

  TubeResult result;
  auto run = runToEnd(bin("systole"), {"run", scene, "--quiet"}, {{"SYSTOLE_OUTPUT_DIR", out}}, 280);
  result.success = run.status.success();
  result.log = run.out + run.err;
  result.wall = run.seconds;
  for (const auto& row : readRows(out + "/iterations.csv", result.finiteOutputs).rows) {
    result.iterations.push_back(static_cast<long>(row.at(2)));
    result.converged.push_back(static_cast<int>(row.at(3)));
  }
  if (!result.success) return result;
  const auto settings = fluid::Tube1dSettings::fromScene(scene, "Fluid");
  const auto reference = fluid::runMonolithic(settings, c.window, c.windows);
  double deviation = 0.0, scale = 0.0;
  for (const auto& [watch, vertex] : std::vector<std::pair<std::string, int>>{{"inlet", 0}, {"middle", 50}, {"outlet", 100}}) {
    const auto table = readRows(out + "/watch-" + watch + ".csv", result.finiteOutputs);
    const auto& rows = table.rows;
    REQUIRE(rows.size() == reference.size());
    const auto column = std::find(table.header.begin(), table.header.end(), "Pressure") - table.header.begin();
    for (std::size_t k = 0; k < rows.size(); ++k) {
      scale = std::max(scale, std::abs(reference[k].pressure[vertex]));
      deviation = std::max(deviation, std::abs(rows[k][column] - reference[k].pressure[vertex]));
    }
  }
  result.deviation = deviation / scale;
  return result;
}

} // namespace systole::test
