#pragma once
// Scenes of the adapter tests, each in a directory of its own per process (ctest runs each case in
// its own process, two at once).
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace systole::test {

/// Writes `text` as <tmp>/systole-adapter-<label>-<pid>/scene.yaml, with the output dir (out/
/// beside it) appended, and returns its path. The directory is emptied first.
inline std::string writeAdapterScene(const std::string& label, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("systole-adapter-" + label + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = (dir / "scene.yaml").string();
  std::ofstream(path) << text << "output: {dir: " << (dir / "out").string() << "}\n";
  return path;
}

/// Fluid writes Force, Solid writes Displacement (initial data), serial implicit.
inline std::string writeFluidSolidScene(const std::string& label) {
  return writeAdapterScene(label, "scene: adapter-test\n"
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
                                  "  convergence: [{data: Displacement, relative: 1.0e-6}]\n");
}

} // namespace systole::test
