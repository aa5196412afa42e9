#pragma once
// The adapter tests' scene: Fluid writes Force, Solid writes Displacement (initial data), serial
// implicit, in a directory of its own per process (ctest runs each case in its own, two at once).
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace systole::test {

/// Writes the scene into <tmp>/systole-adapter-<label>-<pid>/ and returns its path.
inline std::string writeFluidSolidScene(const std::string& label) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("systole-adapter-" + label + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = (dir / "scene.yaml").string();
  std::ofstream(path) << "scene: adapter-test\n"
                         "time: {window: 0.1, end: 1.0}\n"
                         "coupler: {connect-timeout: 0.5}\n"
                         "participants:\n"
                         "  Fluid: {solver: f, mesh: Fluid-Nodes}\n"
                         "  Solid: {solver: s, mesh: Solid-Nodes}\n"
                         "coupling:\n"
                         "  scheme: serial-implicit\n"
                         "  order: [Fluid, Solid]\n"
                         "  exchange:\n"
                         "    - {data: Force, from: Fluid, to: Solid}\n"
                         "    - {data: Displacement, from: Solid, to: Fluid, initialize: true}\n"
                         "  convergence: [{data: Displacement, relative: 1.0e-6}]\n"
                         "output: {dir: " + (dir / "out").string() + "}\n";
  return path;
}

} // namespace systole::test
