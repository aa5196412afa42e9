#include "solid-solver/fe/SolidFeSettings.hpp"

#include "common/Error.hpp"
#include "common/yaml/SceneParticipant.hpp"

#include <filesystem>

namespace systole::solid {
namespace {

using yaml::Range;
using yaml::Settings;

void readMaterial(const Settings& s, SolidFeSettings& r) {
  if (!s.present()) {
    s.error("missing: give material: {law, young-modulus, poisson, density}");
    return;
  }
  const std::string law = s.child("law").choice(
      {"linear-elastic", "saint-venant-kirchhoff", "neo-hookean"}, "saint-venant-kirchhoff");
  r.material.law = materialLawFromName(law);
  r.material.youngModulus = s.requiredNumber("young-modulus", Range::positive());
  // ν ≥ 0.5 makes λ infinite for every law here: say so on the key itself.
  const Settings poisson = s.required("poisson");
  r.material.poisson = poisson.number(0.3);
  if (poisson.present() && !(r.material.poisson > -1 && r.material.poisson < 0.5))
    poisson.error("must be in (-1, 0.5): the " + law +
                  " law is compressible (lambda is infinite at 0.5); use e.g. 0.49");
  r.material.density = s.number("density", 0.0, Range::nonNegative());
  s.finish();
}

void readLoads(const Settings& s, SolidFeSettings& r) {
  if (!s.present()) return;
  const Settings gravity = s.child("gravity");
  if (gravity.present()) r.gravity = gravity.numbers();
  for (const Settings& entry : s.child("surface").elements()) {
    SurfaceLoadSettings load;
    load.group = entry.requiredString("group");
    const std::string type = entry.child("type").choice({"pressure", "traction"}, "pressure");
    load.kind = type == "pressure" ? SurfaceLoadKind::Pressure : SurfaceLoadKind::Traction;
    const Settings follower = entry.child("follower");
    load.follower = load.kind == SurfaceLoadKind::Pressure && follower.boolean(true);
    if (load.kind == SurfaceLoadKind::Traction && follower.present()) {
      // Only a coupled Traction (read-data) follows the deformed surface.
      follower.error("is for type: pressure only; a traction here is a dead load per reference "
                     "area (remove the key)");
    }
    const Settings value = entry.child("value");
    if (load.kind == SurfaceLoadKind::Pressure) load.value = {value.number(0.0)};
    else load.value = value.numbers();
    entry.finish();
    r.surfaceLoads.push_back(load);
  }
  s.finish();
}

void readTime(const Settings& s, SolidFeSettings& r) {
  const std::string scheme =
      s.child("scheme").choice({"static", "newmark", "generalized-alpha"}, "static");
  r.integrator.scheme = timeSchemeFromName(scheme);
  r.integrator.spectralRadius = s.number("spectral-radius", 0.8, Range::between(0, 1));
  s.finish();
}

} // namespace

SurfaceLoadKind readDataFromName(const std::string& name) {
  if (name == "Pressure") return SurfaceLoadKind::Pressure;
  if (name == "Traction") return SurfaceLoadKind::Traction;
  if (name == "Force") return SurfaceLoadKind::Force;
  throw ConfigError("unknown read-data '" + name + "'; use Pressure, Traction or Force");
}

std::string dataNameOf(SurfaceLoadKind kind) {
  switch (kind) {
  case SurfaceLoadKind::Pressure: return "Pressure";
  case SurfaceLoadKind::Traction: return "Traction";
  case SurfaceLoadKind::Force: return "Force";
  }
  return "?";
}

SolidFeSettings SolidFeSettings::fromScene(const yaml::Settings& scene, const std::string& participant) {
  const SceneParticipant entry = findSceneParticipant(scene, participant);
  SolidFeSettings r;
  if (!requireModel(entry, "solid-fe", "systole-solid")) {
    scene.errors().throwIfAny();
    return r;
  }
  const Settings& s = entry.settings;
  const Settings mesh = s.required("mesh");
  // Relative to the scene file, as the fluid's mesh: a scene runs from any directory.
  const std::string file = mesh.requiredString("file");
  const std::filesystem::path base = std::filesystem::path(scene.file()).parent_path();
  r.meshFile = file.empty() || std::filesystem::path(file).is_absolute()
                   ? file
                   : (base / file).lexically_normal().string();
  if (!file.empty() && !std::filesystem::is_regular_file(r.meshFile))
    mesh.child("file").error("no file " + r.meshFile + " (a relative path is taken from the scene "
                             "file's directory)");
  r.meshOrder = static_cast<int>(mesh.integer("order", 1, Range::between(1, 2)));
  r.meshSize = mesh.number("size", 0.0, Range::nonNegative());
  mesh.finish();
  readMaterial(s.child("material"), r);
  for (const Settings& bc : s.child("boundary").elements()) {
    r.boundary.push_back({bc.requiredString("group"), bc.child("type").choice({"fixed", "symmetry"}, "fixed")});
    bc.finish();
  }
  readLoads(s.child("loads"), r);
  readTime(s.child("time"), r);
  const Settings statics = s.child("static");
  r.loadSteps = static_cast<int>(statics.integer("load-steps", 1, Range::atLeast(1)));
  statics.finish();
  const Settings newton = s.child("newton");
  r.integrator.newton.maxIterations = static_cast<int>(newton.integer("max-iterations", 30, Range::atLeast(1)));
  r.integrator.newton.residualTolerance = newton.number("residual-tolerance", 1e-8, Range::positive());
  r.integrator.newton.incrementTolerance = newton.number("increment-tolerance", 1e-8, Range::positive());
  r.integrator.newton.tangentReuse =
      newton.number("tangent-reuse", r.integrator.newton.tangentReuse, Range::between(0, 0.9));
  const std::string loadStiffness =
      newton.child("load-stiffness").choice({"auto", "full", "symmetric", "off"}, "auto");
  newton.finish();
  const Settings linear = s.child("linear-solver");
  r.integrator.linearSolver.kind = linear.child("type").choice({"cholmod", "umfpack", "petsc"}, "cholmod");
  r.integrator.loadStiffness = loadStiffnessFromName(loadStiffness, r.integrator.linearSolver.kind);
  r.integrator.linearSolver.petscOptions =
      linear.string("petsc-options", r.integrator.linearSolver.petscOptions);
  linear.finish();
  r.interfaceGroup = s.string("interface", "");
  r.readData = readDataFromName(s.child("read-data").choice({"Pressure", "Traction", "Force"}, "Pressure"));
  const Settings output = s.child("output");
  r.outputDir = output.string("dir", "out/" + participant);
  r.fieldsEvery = static_cast<int>(output.integer("fields-every", 1, Range::atLeast(0)));
  for (const Settings& w : output.child("watch").elements()) {
    const std::vector<double> p = w.child("point").numbers();
    fem::WatchPoint point{w.requiredString("name"), Eigen::Vector3d::Zero()};
    if (p.size() < 2 || p.size() > 3) w.child("point").error("give 2 or 3 coordinates [m]");
    for (std::size_t k = 0; k < p.size() && k < 3; ++k) point.point[k] = p[k];
    w.finish();
    r.watch.push_back(point);
  }
  output.finish();
  s.finish();
  const Settings time = scene.child("time");
  r.timeStep = time.number("window", 0.0, Range::nonNegative());
  r.endTime = time.number("end", 0.0, Range::nonNegative());
  scene.errors().throwIfAny();
  return r;
}

} // namespace systole::solid
