#include "Periods.hpp"

#include "Format.hpp"

#include <algorithm>

namespace systole::quantities {

Periods findPeriods(const Series& s) {
  Periods p;
  const auto [lo, hi] = std::minmax_element(s.value.begin(), s.value.end());
  p.minimum = *lo;
  p.maximum = *hi;
  p.level = 0.5 * (p.maximum + p.minimum);
  if (p.maximum == p.minimum) return p; // constant: nothing crosses
  const double rearm = p.level - kHysteresis * (p.maximum - p.minimum);
  bool armed = false;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double v = s.value[k];
    if (v < rearm) armed = true;
    // armed implies k > 0 here: the sample that armed it lies below the level.
    if (armed && v >= p.level) {
      const double t0 = s.time[k - 1], v0 = s.value[k - 1];
      p.crossings.push_back(t0 + (p.level - v0) / (v - v0) * (s.time[k] - t0));
      armed = false;
    }
  }
  return p;
}

std::string tooFewPeriods(const Series& s, const Periods& found, long periods) {
  const std::string span = " in t = " + shortNumber(s.time.front()) + " .. " + shortNumber(s.time.back());
  if (found.maximum == found.minimum)
    return "the values are constant (" + shortNumber(found.maximum) + ")" + span + ": no periods";
  return "needs " + std::to_string(periods + 1) + " upward crossings of the mid-value " + shortNumber(found.level) +
         " for " + std::to_string(periods) + (periods == 1 ? " period" : " periods") + ", found " +
         std::to_string(found.crossings.size()) + span + "; run longer or lower from:";
}

} // namespace systole::quantities
