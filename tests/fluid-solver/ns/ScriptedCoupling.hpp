#pragma once
// A stand-in for systole::Participant in tests of the coupled loop (FluidRunLoops.hpp,
// common/runtime/CoupledRun.hpp).
#include <catch2/catch.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace systole::fluid::ns::test {

// A coupling that behaves as systole::Participant does for a serial-implicit scheme whose
// windows each converge at the second iteration: the first iteration's Displacement is twice the
// right one and is rejected (restore), the second is accepted. Values are held over the window,
// as the adapter does. Records the data the fluid wrote at each completed window.
struct ScriptedCoupling {
  double window = 0.02, end = 0.06;
  std::function<double(double)> wallY; // the wall's y displacement at a window end time
  double start = 0.0, elapsed = 0.0;
  int iteration = 1;
  bool ongoing = true, complete = false, writeCheckpoint = true, readCheckpoint = false;
  bool initialized = false, finalized = false;
  std::int32_t firstId = 0; // ids handed out start here, so a test sees they are mapped
  int triangleCalls = 0, edgeCalls = 0;
  std::vector<std::int32_t> triangles, edges;
  std::string writtenName;
  std::vector<double> lastWritten;
  std::vector<std::vector<double>> windowData; // per completed window

  void setMeshVertices(const std::string&, const std::vector<double>& xyz,
                       std::vector<std::int32_t>& ids) {
    REQUIRE(xyz.size() == 3 * ids.size());
    for (std::size_t k = 0; k < ids.size(); ++k) ids[k] = firstId + static_cast<std::int32_t>(k);
  }
  void setMeshTriangles(const std::string&, const std::vector<std::int32_t>& ids) {
    ++triangleCalls;
    triangles = ids;
  }
  void setMeshEdges(const std::string&, const std::vector<std::int32_t>& ids) {
    ++edgeCalls;
    edges = ids;
  }
  bool requiresInitialData() const { return false; }
  int getDataDimensions(const std::string&, const std::string&) const { return 3; }
  void writeData(const std::string&, const std::string& name, const std::vector<std::int32_t>&,
                 const std::vector<double>& values) {
    writtenName = name;
    lastWritten = values;
  }
  void initialize() { initialized = true; }
  bool isCouplingOngoing() const { return ongoing; }
  bool requiresWritingCheckpoint() { return std::exchange(writeCheckpoint, false); }
  bool requiresReadingCheckpoint() { return std::exchange(readCheckpoint, false); }
  bool isTimeWindowComplete() const { return complete; }
  double getMaxTimeStepSize() const { return window - elapsed; }
  void readData(const std::string&, const std::string& name, const std::vector<std::int32_t>&,
                double, std::vector<double>& values) const {
    REQUIRE(name == "Displacement");
    const double y = (iteration == 1 ? 2.0 : 1.0) * wallY(start + window);
    for (std::size_t k = 0; k < values.size() / 3; ++k) values[3 * k + 1] = y;
  }
  void advance(double dt) {
    elapsed += dt;
    complete = false;
    if (elapsed < window * (1 - 1e-12)) return;
    elapsed = 0.0;
    if (iteration == 1) {
      iteration = 2;
      readCheckpoint = true;
      return;
    }
    windowData.push_back(lastWritten);
    complete = true;
    writeCheckpoint = true;
    iteration = 1;
    start += window;
    ongoing = start < end * (1 - 1e-12);
  }
  void finalize() { finalized = true; }
};

} // namespace systole::fluid::ns::test
