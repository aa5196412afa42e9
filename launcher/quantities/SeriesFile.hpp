#pragma once
// A time series read from a CSV file of a run: the `time` column and one named column.
//
// The file has a header line of column names and one row of numbers per sample (the coupler's
// watch-*.csv and iterations.csv, a solver's forces-*.csv). A row whose time is not after the
// previous row's replaces the rows from that time on: a solver that logs every coupling iteration
// of a repeated window leaves its last, accepted iteration.
#include "Series.hpp"

#include <optional>
#include <string>

namespace systole::quantities {

struct SeriesRead {
  std::optional<Series> series;
  std::string note; ///< why there is no series: one line naming the file (and column)
};

/// Never throws on a file's contents or absence; the note says what is wrong, e.g.
/// "out/fsi/fluid/forces.csv has no column 'fx2' (it has: time, fx, fy, fz); did you mean 'fx'?",
/// or for a missing file the .csv files its directory has.
SeriesRead readSeries(const std::string& path, const std::string& column);

} // namespace systole::quantities
