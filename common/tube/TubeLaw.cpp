#include "common/tube/TubeLaw.hpp"

#include "common/yaml/Settings.hpp"

#include <cassert>
#include <cmath>
#include <numbers>
#include <sstream>

namespace systole::tube {

TubeLawParameters TubeLawParameters::read(const yaml::Settings& node) {
  TubeLawParameters defaults;
  TubeLawParameters result;
  result.youngModulus =
      node.number("young-modulus", defaults.youngModulus, yaml::Range::positive());
  result.area = node.number("area", defaults.area, yaml::Range::positive());
  result.pressure = node.number("pressure", defaults.pressure);
  // The law's singular pressure 2β = E / r0 depends on two keys, so it is checked here, once both
  // are known to be positive.
  if (result.youngModulus > 0.0 && result.area > 0.0) {
    const double singular = result.youngModulus / std::sqrt(result.area / std::numbers::pi);
    if (!(result.pressure < singular)) {
      std::ostringstream message;
      message << "the reference pressure " << result.pressure
              << " must be below E / r0 = " << singular
              << ", where the tube law is singular; lower it or raise young-modulus";
      node.child("pressure").error(message.str());
    }
  }
  return result;
}

TubeLaw::TubeLaw(const TubeLawParameters& parameters)
    : parameters_(parameters), radius_(std::sqrt(parameters.area / std::numbers::pi)),
      stiffness_(parameters.youngModulus / (2.0 * radius_)) {
  assert(parameters.youngModulus > 0.0 && parameters.area > 0.0);
  assert(parameters.pressure < 2.0 * stiffness_);
}

double TubeLaw::area(double pressure) const {
  const double ratio = (parameters_.pressure - 2.0 * stiffness_) / (pressure - 2.0 * stiffness_);
  return parameters_.area * ratio * ratio;
}

double TubeLaw::areaDerivative(double pressure) const {
  return 2.0 * area(pressure) / (2.0 * stiffness_ - pressure);
}

double TubeLaw::pressure(double area) const {
  return 2.0 * stiffness_ +
         (parameters_.pressure - 2.0 * stiffness_) * std::sqrt(parameters_.area / area);
}

bool TubeLaw::valid(double pressure) const {
  return std::isfinite(pressure) && pressure < 2.0 * stiffness_;
}

double TubeLaw::waveSpeed(double pressure, double density) const {
  return std::sqrt((2.0 * stiffness_ - pressure) / (2.0 * density));
}

double TubeLaw::waveSpeedDerivative(double pressure, double density) const {
  return -1.0 / (4.0 * density * waveSpeed(pressure, density));
}

} // namespace systole::tube
