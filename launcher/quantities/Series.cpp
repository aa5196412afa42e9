#include "Series.hpp"

#include <algorithm>

namespace systole::quantities {

Series tail(const Series& series, double from) {
  const auto first = std::lower_bound(series.time.begin(), series.time.end(), from) - series.time.begin();
  Series out;
  out.time.assign(series.time.begin() + first, series.time.end());
  out.value.assign(series.value.begin() + first, series.value.end());
  return out;
}

Series scaled(Series series, double factor) {
  for (double& v : series.value) v *= factor;
  return series;
}

} // namespace systole::quantities
