#pragma once
// A shipped scene (e.g. configs/turek-hron-fsi1.yaml) made small for a test, without a second copy of it to keep
// in step: the real file is loaded, the keys a test changes are set, and the result is written
// into the test's directory. So CI runs the scene users run, on a coarser mesh and a shorter time.
//   - `overrides`: dotted keys ("time.end", "participants.Fluid.settings.mesh") set to YAML text
//     ("2.0", "{file: x.geo, order: 2}"); sequence elements by index ("coupling.convergence.0.relative");
//   - mesh paths (fluid `settings.mesh`, solid `settings.mesh.file`) relative to configs/ become
//     absolute, so the copy finds them;
//   - output.dir becomes `dir`, and every participant's `settings.output.dir` under the scene's
//     output dir moves with it (out/x/fluid -> DIR/fluid), so the scene's quantities find them.
#include "tests/integration/support/Processes.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace systole::test {

namespace detail {

/// The node at a dotted path, created on the way (maps only; a numeric part indexes a sequence).
inline YAML::Node nodeAt(YAML::Node root, const std::string& dotted) {
  std::stringstream parts(dotted);
  YAML::Node node = root;
  for (std::string part; std::getline(parts, part, '.');) {
    const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
    if (index && node.IsSequence()) {
      REQUIRE(std::stoul(part) < node.size());
      node.reset(node[std::stoul(part)]);
    } else {
      node.reset(node[part]);
    }
  }
  return node;
}

inline std::string absoluteFrom(const std::filesystem::path& base, const std::string& path) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (base / path).lexically_normal().string();
}

} // namespace detail

/// `config`: the scene's path in the source tree ("configs/NAME.yaml"); the variant is written to
/// DIR/NAME.yaml and its path returned.
inline std::string sceneVariant(const std::string& config, const std::string& dir,
                                const std::vector<std::pair<std::string, std::string>>& overrides) {
  const std::filesystem::path file = source(config);
  const std::filesystem::path configs = file.parent_path();
  YAML::Node scene = YAML::LoadFile(file.string());
  const std::string outDir = scene["output"]["dir"].as<std::string>();
  for (auto participant : scene["participants"]) {
    YAML::Node settings = participant.second["settings"];
    if (!settings) continue;
    if (settings["mesh"] && settings["mesh"].IsScalar())
      settings["mesh"] = detail::absoluteFrom(configs, settings["mesh"].as<std::string>());
    if (settings["mesh"] && settings["mesh"].IsMap() && settings["mesh"]["file"])
      settings["mesh"]["file"] = detail::absoluteFrom(configs, settings["mesh"]["file"].as<std::string>());
    if (settings["output"] && settings["output"]["dir"]) {
      const std::string own = settings["output"]["dir"].as<std::string>();
      const std::string relative = std::filesystem::path(own).lexically_relative(outDir).string();
      REQUIRE(relative.rfind("..", 0) != 0); // under the scene's output dir
      settings["output"]["dir"] = (std::filesystem::path(dir) / relative).lexically_normal().string();
    }
  }
  scene["output"]["dir"] = dir;
  for (const auto& [key, value] : overrides) detail::nodeAt(scene, key) = YAML::Load(value);
  const std::string path = dir + "/" + file.filename().string();
  std::ofstream out(path);
  out << YAML::Dump(scene) << '\n';
  REQUIRE(out);
  return path;
}

/// `overrides` plus the two keys that turn off the bundled solvers' field output (XDMF): a test
/// reads the CSV series, and the fields cost minutes.
inline std::vector<std::pair<std::string, std::string>>
withoutFieldOutput(std::vector<std::pair<std::string, std::string>> overrides) {
  overrides.push_back({"participants.Fluid.settings.output.every", "0"});
  overrides.push_back({"participants.Solid.settings.output.every", "0"});
  return overrides;
}

} // namespace systole::test
