#include "solid-solver/fe/SolidFeSettings.hpp"

#include "common/Error.hpp"
#include "common/runtime/SceneVocabulary.hpp"
#include "common/yaml/SceneParticipant.hpp"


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

namespace {

void readMesh(const Settings& s, const std::string& sceneFile, SolidFeSettings& r) {
  const runtime::MeshFile mesh = runtime::readMeshFile(s, sceneFile);
  mesh.requireExisting();
  r.meshFile = mesh.path;
  if (!mesh.block.isMap()) return; // mesh: FILE, order 1, the file's own size
  r.meshOrder = static_cast<int>(mesh.block.integer("order", 1, Range::between(1, 2)));
  r.meshSize = mesh.block.number("size", 0.0, Range::nonNegative());
  mesh.block.finish();
}

void readSolvers(const Settings& s, SolidFeSettings& r) {
  const Settings statics = s.child("static");
  r.loadSteps = static_cast<int>(statics.integer("load-steps", 1, Range::atLeast(1)));
  statics.finish();
  const Settings newton = s.child("newton");
  auto& options = r.integrator.newton;
  options.maxIterations = static_cast<int>(newton.integer("max-iterations", 30, Range::atLeast(1)));
  options.residualTolerance = newton.number("residual-tolerance", 1e-8, Range::positive());
  options.incrementTolerance = newton.number("increment-tolerance", 1e-8, Range::positive());
  options.tangentReuse = newton.number("tangent-reuse", options.tangentReuse, Range::between(0, 0.9));
  const std::string loadStiffness =
      newton.child("load-stiffness").choice({"auto", "full", "symmetric", "off"}, "auto");
  newton.finish();
  auto& linear = r.integrator.linearSolver;
  const runtime::LinearSolverBlock block =
      runtime::readLinearSolver(s.child("linear-solver"), {"cholmod", "umfpack", "petsc"}, "cholmod");
  linear.kind = block.type;
  linear.petscOptions = block.petscOptions.value_or(linear.petscOptions);
  r.integrator.loadStiffness = loadStiffnessFromName(loadStiffness, linear.kind);
}

// interface: GROUP or {group, read: DATA}; the top-level read-data of older scenes still counts.
void readInterface(const Settings& s, bool coupled, SolidFeSettings& r) {
  const std::vector<std::string> data{"Pressure", "Traction", "Force"};
  const Settings interface = s.child("interface");
  const runtime::InterfaceBlock block = runtime::readInterface(interface, "read", data, "Pressure");
  const Settings readData = s.child("read-data");
  if (block.dataGiven && readData.present())
    readData.error("give the read data once, as interface: {group: ..., read: ...}");
  r.interfaceGroup = block.group;
  r.readData = readDataFromName(block.dataGiven ? block.data : readData.choice(data, "Pressure"));
  if (coupled && r.interfaceGroup.empty())
    interface.error("name the boundary group coupled to the fluid, e.g. interface: {group: "
                    "interface, read: Force}");
}

void readOutput(const Settings& output, const std::string& participant, const std::string& ownMesh,
                SolidFeSettings& r) {
  const runtime::OutputBlock block = runtime::readOutput(output, "out/" + participant, ownMesh);
  r.outputDir = block.dir;
  r.fieldsEvery = block.every;
  for (const auto& [name, x] : block.watch) r.watch.push_back({name, Eigen::Vector3d(x[0], x[1], x[2])});
  output.finish();
}

} // namespace

SolidFeSettings SolidFeSettings::fromScene(const yaml::Settings& scene, const std::string& participant,
                                           bool coupled) {
  const SceneParticipant entry = findSceneParticipant(scene, participant);
  SolidFeSettings r;
  if (!requireModel(entry, "solid-fe", "systole-solid")) {
    scene.errors().throwIfAny();
    return r;
  }
  const Settings& s = entry.settings;
  readMesh(s, scene.file(), r);
  readMaterial(s.child("material"), r);
  for (const Settings& bc : s.child("boundary").elements()) {
    r.boundary.push_back({bc.requiredString("group"), bc.child("type").choice({"fixed", "symmetry"}, "fixed")});
    bc.finish();
  }
  readLoads(s.child("loads"), r);
  readTime(s.child("time"), r);
  readSolvers(s, r);
  readInterface(s, coupled, r);
  readOutput(s.child("output"), participant, entry.mesh, r);
  s.finish();
  const Settings time = scene.child("time");
  r.timeStep = time.number("window", 0.0, Range::nonNegative());
  r.endTime = time.number("end", 0.0, Range::nonNegative());
  scene.errors().throwIfAny();
  return r;
}

} // namespace systole::solid
