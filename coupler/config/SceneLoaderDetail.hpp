#pragma once
// Internals of SceneLoader shared by its translation units; not part of the scene API.
#include "Scene.hpp"
#include "common/yaml/Settings.hpp"

#include <map>
#include <string>
#include <vector>

namespace systole::config::detail {

/// "participant 'Fuid' is not in participants (have: Fluid, Solid); did you mean 'Fluid'?"
std::string notIn(const std::string& what, const std::string& name, const std::string& where,
                  const std::vector<std::string>& have);
/// Comma-separated, for "(have: a, b)" lists; "none" when empty.
std::string listOf(const std::vector<std::string>& items);
/// A number as a user would write it (%.10g), for messages that quote computed values.
std::string formatNumber(double value);
/// Names that end up in file names and in "Participant/Mesh" references: [A-Za-z0-9_-]+.
bool isPlainName(const std::string& name);

/// Reads `coupling:` (scheme, order, exchange, convergence, acceleration) into scene.coupling.
/// Needs scene.participants filled in, since most of the section refers to them.
void loadCoupling(const yaml::Settings& coupling, Scene& scene);

/// Reads one `output.quantities:` entry into `out` (QuantityLoader.cpp). Needs output.watch read
/// (a quantity may name a watch point's file); `names`: quantity name -> line, for duplicates.
void loadQuantity(const yaml::Settings& quantity, const OutputSettings& output,
                  std::map<std::string, int>& names, std::vector<QuantitySettings>& out);

} // namespace systole::config::detail
