#pragma once
// configs/vessel-pressure-wave.yaml made small for a test (sceneVariant), optionally on coarser
// copies of its two .geo meshes, and the wave speed measured from its stations as
// validation/vessel.py measures it: the half-peak arrival of the radial wall displacement at each
// station whose peak has passed, and the least-squares slope of position against arrival time.
#include "tests/support/Csv.hpp"
#include "tests/integration/support/SceneVariant.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace systole::test {

/// The scene's stations, read from its output.watch: watch point name and z [m].
inline const std::vector<std::pair<std::string, double>>& vesselStations() {
  static const std::vector<std::pair<std::string, double>> stations = [] {
    std::vector<std::pair<std::string, double>> result;
    for (const auto& w : YAML::LoadFile(source("configs/vessel-pressure-wave.yaml"))["output"]["watch"])
      result.push_back({w["name"].as<std::string>(), w["point"][2].as<double>()});
    return result;
  }();
  return stations;
}

/// The thick-wall Moens–Korteweg speed of validation/vessel.py: Bramwell–Hill with Lamé's
/// distensibility without axial stress, c² = E (b² − a²) / (2 ρ ((1 − ν) a² + (1 + ν) b²)).
inline double thickWallSpeed(double youngModulus, double poisson = 0.3, double density = 1000,
                             double inner = 0.005, double outer = 0.006) {
  const double a2 = inner * inner, b2 = outer * outer;
  return std::sqrt(youngModulus * (b2 - a2) / (2 * density * ((1 - poisson) * a2 + (1 + poisson) * b2)));
}

/// A copy of `geo` in `dir` with DefineConstant defaults replaced ({"h", "0.0025"}).
inline std::string geoCopy(const std::string& geo, const std::string& dir,
                           const std::vector<std::pair<std::string, std::string>>& constants) {
  std::string text = readText(source(geo));
  for (const auto& [key, value] : constants) {
    const std::string marker = " " + key + " = ";
    const auto start = text.find(marker);
    REQUIRE(start != std::string::npos);
    const auto from = start + marker.size();
    const auto to = text.find_first_of(", ]", from);
    text.replace(from, to - from, value);
  }
  const std::string path = dir + "/" + std::filesystem::path(geo).filename().string();
  std::ofstream(path) << text;
  return path;
}

/// The vessel scene in `dir`, with `overrides`; `coarse`: a lumen of 2.5 mm cells in 4 mm layers
/// with two wall rings (0.3 and 0.9 mm) and a wall of 4 x 1 x 20 hexahedra per quarter (the
/// stability grid's size: seconds per run).
inline std::string vesselVariant(const std::string& dir, std::vector<std::pair<std::string, std::string>> overrides,
                                 bool coarse) {
  if (coarse) {
    overrides.push_back({"participants.Fluid.settings.mesh",
                         geoCopy("meshes/fluid/vessel-lumen.geo", dir,
                                 {{"h", "0.0025"}, {"hz", "0.004"}, {"layers", "2"}, {"first", "0.0003"}, {"ratio", "3"}})});
    overrides.push_back({"participants.Solid.settings.mesh.file",
                         geoCopy("meshes/solid/vessel-wall.geo", dir, {{"hoop", "4"}, {"radial", "1"}, {"axial", "20"}})});
  }
  return sceneVariant("configs/vessel-pressure-wave.yaml", dir, overrides);
}

struct WaveFront {
  std::vector<std::pair<double, double>> arrivals; ///< (z, half-peak time) of stations with a peak
  double speed = NAN;                               ///< least-squares dz/dt [m/s]
};

inline WaveFront measureFront(const std::string& out) {
  WaveFront front;
  for (const auto& [name, z] : vesselStations()) {
    const auto watch = readCsv(out + "/watch-" + name + ".csv");
    const auto& t = watch.at("time");
    const auto& u = watch.at("Displacement_x"); // radial at (a, 0, z)
    const auto peak = std::max_element(u.begin(), u.end());
    if (peak == u.end() || peak == u.end() - 1 || *peak <= 0) continue; // not passed yet
    for (std::size_t i = 1; i < u.size(); ++i)
      if (u[i] >= 0.5 * *peak) {
        front.arrivals.push_back({z, t[i - 1] + (0.5 * *peak - u[i - 1]) / (u[i] - u[i - 1]) * (t[i] - t[i - 1])});
        break;
      }
  }
  const double n = static_cast<double>(front.arrivals.size());
  if (n < 2) return front;
  double tm = 0, zm = 0;
  for (const auto& [z, t] : front.arrivals) tm += t / n, zm += z / n;
  double stz = 0, stt = 0;
  for (const auto& [z, t] : front.arrivals) stz += (t - tm) * (z - zm), stt += (t - tm) * (t - tm);
  front.speed = stz / stt;
  return front;
}

} // namespace systole::test
