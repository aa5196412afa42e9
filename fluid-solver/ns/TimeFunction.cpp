#include "fluid-solver/ns/TimeFunction.hpp"

#include <algorithm>
#include <cmath>

namespace systole::fluid::ns {

double TimeFunction::operator()(double t) const {
  switch (kind) {
  case Kind::Constant: return value;
  case Kind::Ramp:
    return t >= duration ? value : value * 0.5 * (1.0 - std::cos(M_PI * std::max(t, 0.0) / duration));
  case Kind::Sine: return value + amplitude * std::sin(2.0 * M_PI * t / period + phase);
  case Kind::Table: {
    if (times.empty()) return 0.0;
    if (periodic) {
      const double span = times.back() - times.front();
      t = times.front() + std::fmod(std::fmod(t - times.front(), span) + span, span);
    }
    if (t <= times.front()) return values.front();
    if (t >= times.back()) return values.back();
    const auto upper = std::upper_bound(times.begin(), times.end(), t);
    const std::size_t i = static_cast<std::size_t>(upper - times.begin());
    const double s = (t - times[i - 1]) / (times[i] - times[i - 1]);
    return values[i - 1] + s * (values[i] - values[i - 1]);
  }
  }
  return 0.0;
}

} // namespace systole::fluid::ns
