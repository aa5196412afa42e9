#pragma once
// Model `tube-wall-1d`: the wall of the 1D elastic tube as N+1 independent points, each following
// the tube law (common/tube/TubeLaw.hpp) at its own pressure. The wall has no inertia and no
// state, so a time step is a pointwise evaluation and a checkpoint is empty.
//
// Scene settings (participants.<name>.settings; every key optional, unknown keys rejected):
//   length: 10          # tube length L [m], > 0
//   cells: 100          # N >= 1; the wall has N+1 vertices at x_i = i L / N
//   young-modulus: 1e4  # E [Pa·m], > 0
//   area: 1.0           # a0 [m²], > 0
//   pressure: 0.0       # p0 [Pa], < E / r0
#include "common/tube/TubeLaw.hpp"

#include <span>
#include <string>
#include <vector>

namespace systole::solid {

struct TubeWall1dSettings {
  double length = 10.0; ///< L [m]
  long cells = 100;     ///< N
  tube::TubeLawParameters wall;

  /// Reads the keys above from `node`, then node.finish(). Records errors, does not throw.
  static TubeWall1dSettings read(const yaml::Settings& node);
  /// Finds participants.<participant> in a loaded scene (model must be tube-wall-1d) and reads its
  /// settings. Throws ConfigError with every problem found, one per line ("file:line: key: ...").
  static TubeWall1dSettings fromScene(const yaml::Settings& scene, const std::string& participant);
  /// Same, loading the scene from `scenePath` first.
  static TubeWall1dSettings fromScene(const std::string& scenePath, const std::string& participant);
};

class TubeWall1d {
public:
  explicit TubeWall1d(const TubeWall1dSettings& settings);

  const TubeWall1dSettings& settings() const { return settings_; }
  const tube::TubeLaw& law() const { return law_; }
  /// N + 1.
  int vertexCount() const { return static_cast<int>(settings_.cells) + 1; }
  /// x_i = i L / N for i = 0..N [m].
  std::vector<double> vertexPositions() const;

  /// area[i] = a(pressure[i]) for every i. Pre: both spans have the same size (any order of
  /// vertices: the law is pointwise). Throws DataError naming the first vertex whose pressure is
  /// non-finite or at/above the law's singular pressure 2β.
  void solve(std::span<const double> pressure, std::span<double> area) const;

private:
  TubeWall1dSettings settings_;
  tube::TubeLaw law_;
};

} // namespace systole::solid
