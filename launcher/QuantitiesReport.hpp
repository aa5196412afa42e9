#pragma once
// The scene's quantities of interest after a run, or on a run's output directory later
// (`systole quantities`): computed, written to <dir>/quantities.csv and printed as a table.
#include "coupler/config/Scene.hpp"

#include <ostream>
#include <string>

namespace systole::launcher {

/// Evaluates scene.output.quantities on `outputDir`, writes quantities.csv there and prints the
/// table to `out`; a quantities.csv that cannot be written is said on `err`. Returns false when a
/// quantity failed (pass 0: outside its tolerance, or not computable).
bool reportQuantities(const config::Scene& scene, const std::string& outputDir, std::ostream& out, std::ostream& err);

} // namespace systole::launcher
