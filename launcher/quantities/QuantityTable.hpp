#pragma once
// The quantities as a person reads them after a run, e.g.
//   quantities    2 of 3 pass (out/fsi2/quantities.csv)
//     name        value        reference    error     tolerance  result
//     uy-amp      0.0808       0.0810       0.25 %    1 %        pass
//     drag-mean   -            215.06       -         1 %        FAIL: out/fsi2/fluid/forces.csv has no ...
//     uy-freq     1.9320       -            -         -          -
#include "QuantityEvaluation.hpp"

#include <string>
#include <vector>

namespace systole::quantities {

/// Multi-line text; `csvPath` is named in the first line.
std::string quantityTable(const std::vector<QuantityResult>& results, const std::string& csvPath);

} // namespace systole::quantities
