#pragma once
// The reductions of `output.quantities:`: pure functions from a series to one number (or a note
// saying why there is none). The caller applies `from:` (tail) and `scale:` (scaled) first.
//
// For periodic signals they follow Turek & Hron (2006): over the last period, between the last
// two upward crossings of the mid-value (Periods.hpp),
//   mean = (max + min) / 2,  amplitude = (max - min) / 2,  frequency = 1 / period.
// The extremes there are refined by the parabola through the extreme sample and its two
// neighbours, so they converge with the sampling (coarse watch files: 12 samples per period give
// the amplitude to 0.1 % instead of 3 %). `min` and `max` are the plain sample extremes.
#include "Series.hpp"
#include "coupler/config/Scene.hpp"

namespace systole::quantities {

Reduced finalValue(const Series& series);
Reduced minimum(const Series& series);
Reduced maximum(const Series& series);
Reduced periodicMean(const Series& series);
Reduced periodicAmplitude(const Series& series);
/// `periods` (>= 1) / (time spanned by the last `periods` periods) [Hz].
Reduced frequency(const Series& series, long periods);
/// The mean period over the last `periods` (>= 1) periods [s]: 1 / frequency.
Reduced period(const Series& series, long periods);
/// The time [s] of the largest (smallest) value, at the vertex of the parabola through the
/// extreme sample and its neighbours (the sample's own time at either end of the series).
Reduced timeOfMaximum(const Series& series);
Reduced timeOfMinimum(const Series& series);
/// The first time [s] the value crosses `threshold`: from strictly below to at or above it (up),
/// from strictly above to at or below (down), either (any); interpolated linearly between the two
/// samples.
Reduced firstCrossing(const Series& series, double threshold, config::CrossingDirection direction);

} // namespace systole::quantities
