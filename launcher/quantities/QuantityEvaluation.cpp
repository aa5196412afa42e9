#include "QuantityEvaluation.hpp"

#include "Format.hpp"
#include "Reductions.hpp"
#include "SeriesFile.hpp"

#include <algorithm>
#include <cmath>

namespace systole::quantities {
namespace {

Reduced reduce(const config::QuantitySettings& q, const Series& s) {
  using config::Reduction;
  switch (q.reduce) {
  case Reduction::Final: return finalValue(s);
  case Reduction::Min: return minimum(s);
  case Reduction::Max: return maximum(s);
  case Reduction::Mean: return periodicMean(s);
  case Reduction::Amplitude: return periodicAmplitude(s);
  case Reduction::Frequency: return frequency(s, q.periods);
  case Reduction::Period: return period(s, q.periods);
  case Reduction::TimeOfMax: return timeOfMaximum(s);
  case Reduction::TimeOfMin: return timeOfMinimum(s);
  case Reduction::Crossing: return firstCrossing(s, q.threshold, q.direction);
  }
  return Reduced::none("unknown reduction"); // SceneLoader admits none other
}

Reduced compute(const config::QuantitySettings& q, const std::string& outputDir) {
  const std::string path = outputDir + "/" + q.file;
  SeriesRead read = readSeries(path, q.column);
  if (!read.series) return Reduced::none(read.note);
  Series s = std::move(*read.series);
  if (q.from) {
    const double end = s.time.back();
    s = tail(s, *q.from);
    if (s.empty())
      return Reduced::none(path + " has no rows with time >= " + shortNumber(*q.from) + " (from:); it ends at time " +
                           shortNumber(end));
  }
  Reduced r = reduce(q, scaled(std::move(s), q.scale));
  if (!r.value) r.note = path + ", column '" + q.column + "': " + r.note;
  return r;
}

} // namespace

QuantityResult evaluate(const config::QuantitySettings& q, const std::string& outputDir) {
  QuantityResult result;
  result.name = q.name;
  result.reference = q.reference;
  result.tolerance = q.tolerance;
  const Reduced r = compute(q, outputDir);
  result.value = r.value;
  result.note = r.note;
  if (!r.value) {
    result.pass = false;
    return result;
  }
  if (q.reference) result.relativeError = std::abs(*r.value - *q.reference) / std::abs(*q.reference);
  if (q.tolerance && result.relativeError) result.pass = *result.relativeError <= *q.tolerance;
  return result;
}

std::vector<QuantityResult> evaluateAll(const std::vector<config::QuantitySettings>& quantities,
                                        const std::string& outputDir) {
  std::vector<QuantityResult> results;
  for (const auto& q : quantities) results.push_back(evaluate(q, outputDir));
  return results;
}

bool allPassed(const std::vector<QuantityResult>& results) {
  return std::none_of(results.begin(), results.end(), [](const QuantityResult& r) { return r.pass == false; });
}

} // namespace systole::quantities
