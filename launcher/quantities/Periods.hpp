#pragma once
// Periods of a (nearly) periodic signal, found as upward crossings of its mid-value.
//
// The level is the mid-value (max + min) / 2 of the whole series given (pass the analysed tail:
// a start-up transient in it shifts the level, see `from:`). An upward crossing is the first
// sample at or above the level after the signal was below level - h, with h = kHysteresis
// (max - min): noise that wobbles around the level without first falling by h does not count
// again. Its time is interpolated linearly between that sample and the one before. Consecutive
// crossings bound one period each.
#include "Series.hpp"

#include <vector>

namespace systole::quantities {

/// Re-arming distance below the level, as a fraction of the series' range (max - min).
inline constexpr double kHysteresis = 0.1;

struct Periods {
  double level = 0.0;                  ///< the mid-value crossed
  double minimum = 0.0, maximum = 0.0; ///< of the series
  std::vector<double> crossings;       ///< upward crossing times, increasing [s]
};

/// Precondition: series not empty.
Periods findPeriods(const Series& series);

/// Why `periods` periods cannot be had from `found`, one line: "needs 3 upward crossings of the
/// mid-value 0.5 for 2 periods, found 1 in t = 0 .. 2; run longer or lower from:".
std::string tooFewPeriods(const Series& series, const Periods& found, long periods);

} // namespace systole::quantities
