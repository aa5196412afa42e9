#pragma once
// Synthetic series for the quantity tests: sampled sines (optionally with deterministic noise),
// ramps, and a CSV file of them.
#include "quantities/Series.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <random>
#include <string>

namespace systole::quantities::test {

/// f(t) at t = 0, dt, ..., up to `end` (inclusive, to round-off).
inline Series sampled(const std::function<double(double)>& f, double dt, double end) {
  Series s;
  for (long i = 0; i * dt <= end * (1 + 1e-12); ++i) {
    s.time.push_back(static_cast<double>(i) * dt);
    s.value.push_back(f(s.time.back()));
  }
  return s;
}

/// mean + amplitude sin(2 pi frequency t + phase)
inline std::function<double(double)> sine(double mean, double amplitude, double frequency, double phase = 0.3) {
  return [=](double t) { return mean + amplitude * std::sin(2 * M_PI * frequency * t + phase); };
}

/// Adds noise uniform in [-level, level] from a fixed seed (mt19937 is specified to the bit).
inline Series noisy(Series s, double level, std::uint32_t seed = 3) {
  std::mt19937 generator(seed);
  for (double& v : s.value) v += level * (2.0 * (generator() / 4294967295.0) - 1.0);
  return s;
}

/// A CSV with columns `time,<column>` of `s`.
inline void writeCsv(const std::string& path, const Series& s, const std::string& column) {
  std::ofstream out(path);
  out.precision(17);
  out << "time," << column << '\n';
  for (std::size_t i = 0; i < s.size(); ++i) out << s.time[i] << ',' << s.value[i] << '\n';
}

} // namespace systole::quantities::test
