#pragma once
// <output dir>/quantities.csv: one row per quantity, in scene order.
//   name,value,reference,relative_error,tolerance,pass,note
// Numbers in full (%.10g). reference, relative_error, tolerance and pass are empty when the scene
// gives no reference (tolerance and pass also when it gives no tolerance); pass is 1 or 0. A
// quantity that could not be computed has an empty value, pass 0 and a note saying why; the note
// is quoted (it may hold commas), empty otherwise.
#include "QuantityEvaluation.hpp"

#include <string>
#include <vector>

namespace systole::quantities {

/// The file's text.
std::string quantitiesCsv(const std::vector<QuantityResult>& results);
/// Writes quantitiesCsv() to `path`; throws Error naming the path when it cannot.
void writeQuantitiesCsv(const std::string& path, const std::vector<QuantityResult>& results);

} // namespace systole::quantities
