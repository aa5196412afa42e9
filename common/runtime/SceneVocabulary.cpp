#include "common/runtime/SceneVocabulary.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace systole::runtime {

MeshFile readMeshFile(const yaml::Settings& settings, const std::string& sceneFile) {
  const yaml::Settings mesh = settings.required("mesh");
  const yaml::Settings key = mesh.isMap() ? mesh.required("file") : mesh;
  const std::string file = key.string("");
  const std::filesystem::path base = std::filesystem::path(sceneFile).parent_path();
  const bool keep = file.empty() || std::filesystem::path(file).is_absolute();
  return {keep ? file : (base / file).lexically_normal().string(), mesh, key};
}

void MeshFile::requireExisting() const {
  if (!path.empty() && !std::filesystem::is_regular_file(path))
    key.error("no file " + path + " (a relative path is taken from the scene file's directory)");
}

LinearSolverBlock readLinearSolver(const yaml::Settings& node, const std::vector<std::string>& types,
                                   const std::string& fallback, std::optional<double> tolerance) {
  LinearSolverBlock result{node.present(), fallback, std::nullopt, tolerance.value_or(0.0)};
  if (!node.isMap()) {
    result.type = node.choice(types, fallback);
    return result;
  }
  result.type = node.child("type").choice(types, fallback);
  if (node.child("petsc-options").present()) result.petscOptions = node.string("petsc-options", "");
  if (tolerance) result.tolerance = node.number("tolerance", *tolerance, yaml::Range::positive());
  node.finish();
  return result;
}

InterfaceBlock readInterface(const yaml::Settings& node, const std::string& dataKey,
                             const std::vector<std::string>& data, const std::string& fallback) {
  InterfaceBlock result{"", fallback};
  if (!node.isMap()) {
    result.group = node.string("");
    return result;
  }
  result.group = node.requiredString("group");
  result.dataGiven = node.child(dataKey).present();
  result.data = node.child(dataKey).choice(data, fallback);
  node.finish();
  return result;
}

namespace {

bool validName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-';
  });
}

std::array<double, 3> readPoint(const yaml::Settings& node) {
  const std::vector<double> p = node.numbers();
  std::array<double, 3> point{0, 0, 0};
  if (node.present() && (p.size() < 2 || p.size() > 3))
    node.error("a watch point is [x, y, z] (or [x, y]: z = 0) [m]");
  std::copy_n(p.begin(), std::min<std::size_t>(p.size(), 3), point.begin());
  return point;
}

} // namespace

std::vector<WatchPoint> readWatchPoints(const yaml::Settings& watch, const std::string& ownMesh) {
  std::vector<WatchPoint> result;
  if (watch.isMap()) { // {name: [x, y, z]}
    for (const auto& name : watch.keys()) result.push_back({name, readPoint(watch.child(name))});
  }
  for (const yaml::Settings& w : watch.isMap() ? std::vector<yaml::Settings>{} : watch.elements()) {
    WatchPoint point{w.requiredString("name"), readPoint(w.required("point"))};
    const yaml::Settings mesh = w.child("mesh");
    if (mesh.present() && mesh.string("") != ownMesh && !ownMesh.empty())
      mesh.error("a solver watches its own mesh '" + ownMesh + "'; name that or drop the key (the "
                 "coupler's output.watch watches the other meshes)");
    w.finish();
    result.push_back(point);
  }
  for (std::size_t i = 0; i < result.size(); ++i) {
    const std::string& name = result[i].name;
    const bool repeated = std::any_of(result.begin(), result.begin() + i,
                                      [&](const WatchPoint& p) { return p.name == name; });
    if (!name.empty() && !validName(name))
      watch.error("watch point names may use only letters, digits, '_' and '-' (they name the file "
                  "watch-<name>.csv), got '" + name + "'");
    if (repeated) watch.error("watch point '" + name + "' is given twice; names must be unique");
  }
  return result;
}

OutputBlock readOutput(const yaml::Settings& output, const std::string& defaultDir,
                       const std::string& ownMesh) {
  OutputBlock block;
  block.dir = output.string("dir", defaultDir);
  block.every = static_cast<int>(output.integer("every", 1, yaml::Range::atLeast(0)));
  block.watch = readWatchPoints(output.child("watch"), ownMesh);
  return block;
}

} // namespace systole::runtime
