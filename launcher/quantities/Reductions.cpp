#include "Reductions.hpp"

#include "Format.hpp"
#include "Periods.hpp"

#include <algorithm>

namespace systole::quantities {
namespace {

const char* const kNoSamples = "no samples";

struct Point {
  double time, value;
};

// The vertex of the parabola through samples k-1, k, k+1, where k is a local extreme; the sample
// itself at either end of the series or where its neighbours are not on one side of it.
Point refinedExtremePoint(const Series& s, std::size_t k, bool isMax) {
  if (k == 0 || k + 1 >= s.size()) return {s.time[k], s.value[k]};
  const double t0 = s.time[k - 1], t1 = s.time[k], t2 = s.time[k + 1];
  const double y0 = s.value[k - 1], y1 = s.value[k], y2 = s.value[k + 1];
  const bool extreme = isMax ? (y1 >= y0 && y1 >= y2) : (y1 <= y0 && y1 <= y2);
  const double d1 = (y1 - y0) / (t1 - t0), d2 = (y2 - y1) / (t2 - t1);
  const double a = (d2 - d1) / (t2 - t0); // p(t) = y0 + d1 (t - t0) + a (t - t0)(t - t1)
  if (!extreme || a == 0.0) return {t1, y1};
  // Between the midpoints of the two intervals, since p' is d1 at the first and d2 at the second.
  const double t = 0.5 * (t0 + t1) - d1 / (2.0 * a);
  return {t, y0 + d1 * (t - t0) + a * (t - t0) * (t - t1)};
}

double refinedExtreme(const Series& s, std::size_t k, bool isMax) {
  return refinedExtremePoint(s, k, isMax).value;
}

struct Extremes {
  double minimum, maximum;
};

// Refined extremes of the samples in [from, to].
Extremes extremesWithin(const Series& s, double from, double to) {
  const auto first = static_cast<std::size_t>(std::lower_bound(s.time.begin(), s.time.end(), from) - s.time.begin());
  const auto last = static_cast<std::size_t>(std::upper_bound(s.time.begin(), s.time.end(), to) - s.time.begin());
  std::size_t lo = first, hi = first;
  for (std::size_t k = first; k < last; ++k) {
    if (s.value[k] < s.value[lo]) lo = k;
    if (s.value[k] > s.value[hi]) hi = k;
  }
  return {refinedExtreme(s, lo, false), refinedExtreme(s, hi, true)};
}

// Extremes over the last period, or a note.
std::optional<Extremes> lastPeriod(const Series& s, std::string& note) {
  if (s.empty()) {
    note = kNoSamples;
    return std::nullopt;
  }
  const Periods p = findPeriods(s);
  if (p.crossings.size() < 2) {
    note = tooFewPeriods(s, p, 1);
    return std::nullopt;
  }
  const auto n = p.crossings.size();
  return extremesWithin(s, p.crossings[n - 2], p.crossings[n - 1]);
}

} // namespace

Reduced finalValue(const Series& s) { return s.empty() ? Reduced::none(kNoSamples) : Reduced::of(s.value.back()); }

Reduced minimum(const Series& s) {
  return s.empty() ? Reduced::none(kNoSamples) : Reduced::of(*std::min_element(s.value.begin(), s.value.end()));
}

Reduced maximum(const Series& s) {
  return s.empty() ? Reduced::none(kNoSamples) : Reduced::of(*std::max_element(s.value.begin(), s.value.end()));
}

Reduced periodicMean(const Series& s) {
  std::string note;
  const auto e = lastPeriod(s, note);
  return e ? Reduced::of(0.5 * (e->maximum + e->minimum)) : Reduced::none(note);
}

Reduced periodicAmplitude(const Series& s) {
  std::string note;
  const auto e = lastPeriod(s, note);
  return e ? Reduced::of(0.5 * (e->maximum - e->minimum)) : Reduced::none(note);
}

Reduced frequency(const Series& s, long periods) {
  if (s.empty()) return Reduced::none(kNoSamples);
  const Periods p = findPeriods(s);
  const auto n = static_cast<long>(p.crossings.size());
  if (n < periods + 1) return Reduced::none(tooFewPeriods(s, p, periods));
  return Reduced::of(static_cast<double>(periods) / (p.crossings[n - 1] - p.crossings[n - 1 - periods]));
}

Reduced period(const Series& s, long periods) {
  const Reduced f = frequency(s, periods);
  return f.value ? Reduced::of(1.0 / *f.value) : f;
}

Reduced timeOfMaximum(const Series& s) {
  if (s.empty()) return Reduced::none(kNoSamples);
  const auto k = static_cast<std::size_t>(std::max_element(s.value.begin(), s.value.end()) - s.value.begin());
  return Reduced::of(refinedExtremePoint(s, k, true).time);
}

Reduced timeOfMinimum(const Series& s) {
  if (s.empty()) return Reduced::none(kNoSamples);
  const auto k = static_cast<std::size_t>(std::min_element(s.value.begin(), s.value.end()) - s.value.begin());
  return Reduced::of(refinedExtremePoint(s, k, false).time);
}

Reduced firstCrossing(const Series& s, double threshold, config::CrossingDirection direction) {
  using config::CrossingDirection;
  if (s.empty()) return Reduced::none(kNoSamples);
  const bool up = direction != CrossingDirection::Down, down = direction != CrossingDirection::Up;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double v0 = s.value[k - 1], v1 = s.value[k];
    if ((up && v0 < threshold && v1 >= threshold) || (down && v0 > threshold && v1 <= threshold))
      return Reduced::of(s.time[k - 1] + (threshold - v0) / (v1 - v0) * (s.time[k] - s.time[k - 1]));
  }
  const auto [lo, hi] = std::minmax_element(s.value.begin(), s.value.end());
  const char* how = direction == CrossingDirection::Up     ? " upwards"
                    : direction == CrossingDirection::Down ? " downwards"
                                                           : "";
  return Reduced::none("never crosses " + shortNumber(threshold) + how + " in t = " + shortNumber(s.time.front()) +
                       " .. " + shortNumber(s.time.back()) + " (values " + shortNumber(*lo) + " .. " +
                       shortNumber(*hi) + ")");
}

} // namespace systole::quantities
