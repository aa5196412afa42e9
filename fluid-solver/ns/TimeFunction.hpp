#pragma once
// Scalar functions of time that scale boundary values: constant, a smooth ramp, a sine, or a
// tabulated waveform (e.g. a physiological inflow curve), optionally periodic.
#include <vector>

namespace systole::fluid::ns {

struct TimeFunction {
  enum class Kind { Constant, Ramp, Sine, Table };
  Kind kind = Kind::Constant;
  double value = 1.0;     ///< constant value; ramp end value; sine mean
  double duration = 1.0;  ///< ramp: time to reach `value`, (1 − cos)/2 shaped so it starts smoothly
  double amplitude = 0.0; ///< sine amplitude
  double period = 1.0;    ///< sine period; table period when `periodic`
  double phase = 0.0;     ///< sine phase [rad]
  std::vector<double> times, values; ///< table, times strictly increasing
  bool periodic = false;

  double operator()(double t) const;
};

} // namespace systole::fluid::ns
