#pragma once
// Turek & Hron (2006) CSM3: the CSM1 bar released from rest under gravity. Runs the bar with a
// given mesh size, step and end time and measures the tip's oscillation as the benchmark defines
// it: mean = (max + min)/2 and amplitude = (max - min)/2 over the LAST period of the run, the
// frequency from the spacing of the crossings of the mean after the first half period (linear
// interpolation between steps). The last period matters: an undamped scheme (Newmark average
// acceleration) keeps the higher bending modes, which beat against the first, so extremes over
// the whole run exceed one period's (measured on h = 5 mm over 10 s: ux's amplitude 14.62e-3
// over 0.5-10 s).
#include "common/fem/GmshMesh.hpp"
#include "common/fem/WatchPoints.hpp"
#include "solid-solver/fe/TimeIntegrator.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace systole::solid::test {

struct Oscillation {
  double mean = 0, amplitude = 0, frequency = 0;
  double envelope = 0; ///< half the range over the whole run after `from` (all periods)
};

inline Oscillation extremes(const std::vector<double>& y, std::size_t first, std::size_t last) {
  const auto [lo, hi] = std::minmax_element(y.begin() + first, y.begin() + last);
  return {0.5 * (*lo + *hi), 0.5 * (*hi - *lo), 0.0, 0.5 * (*hi - *lo)};
}

inline Oscillation measure(const std::vector<double>& t, const std::vector<double>& y, double from) {
  std::size_t first = 0;
  while (first < t.size() && t[first] < from) ++first;
  Oscillation o = extremes(y, first, y.size()); // first estimate of the mean: the whole run's
  std::vector<double> crossings;
  std::vector<std::size_t> upward; // step indices just after an upward crossing
  for (std::size_t i = first + 1; i < t.size(); ++i) {
    const double a = y[i - 1] - o.mean, b = y[i] - o.mean;
    if ((a < 0) != (b < 0)) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
    if (a < 0 && b >= 0) upward.push_back(i);
  }
  if (crossings.size() >= 3)
    o.frequency = 0.5 * (crossings.size() - 1) / (crossings.back() - crossings.front());
  if (upward.size() >= 2) { // the last full period: between the last two upward crossings
    const Oscillation last = extremes(y, upward[upward.size() - 2] - 1, upward.back() + 1);
    o.mean = last.mean;
    o.amplitude = last.amplitude;
  }
  return o;
}

/// Tip displacement (ux, uy) over time of CSM3 on Tri6 meshes of size h.
inline Oscillation runCsm3(double h, double dt, double end, TimeScheme scheme, double rho,
                           Oscillation* horizontal = nullptr) {
  const double mu = 0.5e6, nu = 0.4;
  SolidModel model(fem::generateGmshMesh(SYSTOLE_SOURCE_DIR "/meshes/solid/turek-hron-csm.geo", 2, h),
                   {MaterialLaw::StVenantKirchhoff, 2 * mu * (1 + nu), nu, 1000});
  model.fixGroup("clamp", 0, 0.0);
  model.fixGroup("clamp", 1, 0.0);
  model.setGravity(Eigen::Vector2d(0, -2.0));
  IntegratorSettings settings;
  settings.scheme = scheme;
  settings.spectralRadius = rho;
  TimeIntegrator integrator(model, settings);
  const int a = fem::nearestNode(model.mesh(), {0.6, 0.2, 0});
  std::vector<double> t, ux, uy;
  const int steps = static_cast<int>(std::lround(end / dt));
  for (int n = 0; n < steps; ++n) {
    integrator.step(dt);
    t.push_back(integrator.state().time);
    ux.push_back(integrator.state().u[2 * a]);
    uy.push_back(integrator.state().u[2 * a + 1]);
  }
  const Oscillation o = measure(t, uy, 0.5);
  if (horizontal) *horizontal = measure(t, ux, 0.5);
  std::cout << "CSM3 h = " << h << " dt = " << dt << " to " << end << " s: uy = " << o.mean
            << " +- " << o.amplitude << " at " << o.frequency << " Hz (reference -63.607e-3 +- "
            << "65.160e-3 at 1.0995 Hz)\n";
  return o;
}

} // namespace systole::solid::test
