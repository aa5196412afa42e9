#pragma once
// Settings of model `tube-1d` (participants.<name>.settings; every key optional, unknown keys
// rejected, defaults are the benchmark's):
//
//   length: 10               # tube length L [m], > 0
//   cells: 100               # N >= 2; N+1 vertices at x_i = i L / N
//   density: 1               # ρ [kg/m³], > 0
//   inlet-velocity:          # v_in(t) = mean + amplitude sin(2π t / period) [m/s]
//     {mean: 10, amplitude: 3, period: 0.2}
//   wall:                    # the tube law, common/tube/TubeLaw.hpp
//     {young-modulus: 1e4, area: 1.0, pressure: 0.0}
//   time-step: 0.005         # optional largest fluid step [s]; default: one step per window
//
// The fluid knows the wall because its non-reflecting outlet uses the tube's wave speed and the
// monolithic reference substitutes the tube law; the coupled solid must use the same values.
#include "common/tube/TubeLaw.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace systole::yaml {
class Settings;
}

namespace systole::fluid {

struct InletVelocity {
  double mean = 10.0;     ///< [m/s], >= 0 (also the initial velocity of the whole tube)
  double amplitude = 3.0; ///< [m/s], >= 0
  double period = 0.2;    ///< [s], > 0

  /// v_in(t) [m/s].
  double at(double time) const {
    return mean + amplitude * std::sin(2.0 * std::numbers::pi * time / period);
  }
};

struct Tube1dSettings {
  double length = 10.0; ///< L [m]
  long cells = 100;     ///< N
  double density = 1.0; ///< ρ [kg/m³]
  InletVelocity inlet;
  tube::TubeLawParameters wall;
  /// Largest fluid time step [s]; infinity: take the coupling window (one step per window).
  double timeStep = std::numeric_limits<double>::infinity();

  /// Reads the keys above from the mapping `node` and its sub-mappings, calling finish() on each.
  /// Records errors in the document's error list; does not throw.
  static Tube1dSettings read(const yaml::Settings& node);
  /// Finds participants.<participant> in a loaded scene, checks its model is tube-1d and reads its
  /// settings. Throws ConfigError with every problem found (one per line, "file:line: key: ...").
  static Tube1dSettings fromScene(const yaml::Settings& scene, const std::string& participant);
  /// Same, loading the scene from `scenePath` first.
  static Tube1dSettings fromScene(const std::string& scenePath, const std::string& participant);
};

} // namespace systole::fluid
