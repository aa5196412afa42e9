#pragma once
// A sampled time series and what a reduction gives back. Plain values: the reductions are pure
// functions of them (Reductions.hpp), so `systole study` reuses them on any series.
#include <optional>
#include <string>
#include <vector>

namespace systole::quantities {

/// Samples (time[i], value[i]); equal lengths, time strictly increasing [s].
struct Series {
  std::vector<double> time;
  std::vector<double> value;
  std::size_t size() const { return time.size(); }
  bool empty() const { return time.empty(); }
};

/// A reduction's value, or why there is none (`note`: one line, for a table cell and a CSV field).
struct Reduced {
  std::optional<double> value;
  std::string note;
  static Reduced of(double value) { return {value, {}}; }
  static Reduced none(std::string why) { return {std::nullopt, std::move(why)}; }
};

/// The samples with time >= from.
Series tail(const Series& series, double from);
/// Every value multiplied by `factor`.
Series scaled(Series series, double factor);

} // namespace systole::quantities
