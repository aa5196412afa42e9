#pragma once
// One `output.quantities:` entry evaluated on a run's output directory, and compared with its
// reference. Never throws on a run's files: a quantity that cannot be computed has no value,
// fails, and says why.
#include "coupler/config/Scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace systole::quantities {

struct QuantityResult {
  std::string name;
  std::optional<double> value;         ///< in the result's unit (scaled, or s, or Hz)
  std::optional<double> reference;     ///< as in the scene
  std::optional<double> relativeError; ///< |value - reference| / |reference|, with a value and a reference
  std::optional<double> tolerance;     ///< as in the scene
  /// false without a value; relativeError <= tolerance with a tolerance; else unset (nothing to judge).
  std::optional<bool> pass;
  std::string note; ///< why there is no value (one line), else empty
};

/// Reads `quantity.file` under `outputDir`, keeps time >= from, scales, reduces, compares.
QuantityResult evaluate(const config::QuantitySettings& quantity, const std::string& outputDir);
/// All of them, in order.
std::vector<QuantityResult> evaluateAll(const std::vector<config::QuantitySettings>& quantities,
                                        const std::string& outputDir);

/// No result failed (pass == false); results without a tolerance do not count either way.
bool allPassed(const std::vector<QuantityResult>& results);

} // namespace systole::quantities
