#include "fluid-solver/ns/FluidSceneSettings.hpp"

#include "common/runtime/SceneVocabulary.hpp"

namespace systole::fluid::ns {
namespace {

using yaml::Range;
using Kind = BoundaryCondition::Kind;

TimeFunction readTimeFunction(const yaml::Settings& node, double fallbackValue) {
  TimeFunction f;
  f.value = fallbackValue;
  if (!node.present()) return f;
  const std::string type = node.child("type").choice({"constant", "ramp", "sine", "table"}, "constant");
  f.value = node.number("value", fallbackValue);
  if (type == "ramp") {
    f.kind = TimeFunction::Kind::Ramp;
    f.duration = node.number("duration", 1.0, Range::positive());
  } else if (type == "sine") {
    f.kind = TimeFunction::Kind::Sine;
    f.amplitude = node.number("amplitude", 0.0);
    f.period = node.number("period", 1.0, Range::positive());
    f.phase = node.number("phase", 0.0);
  } else if (type == "table") {
    f.kind = TimeFunction::Kind::Table;
    f.times = node.child("times").numbers();
    f.values = node.child("values").numbers();
    f.periodic = node.boolean("periodic", false);
    if (f.times.size() < 2 || f.times.size() != f.values.size())
      node.error("a table needs `times` and `values` of the same length ≥ 2");
    for (std::size_t i = 1; i < f.times.size(); ++i)
      if (!(f.times[i] > f.times[i - 1])) node.child("times").error("times must increase strictly");
  }
  node.finish();
  return f;
}

BoundaryCondition readBoundary(const yaml::Settings& node, const std::string& group) {
  BoundaryCondition c;
  c.group = group;
  static const std::vector<std::string> types{"wall", "velocity-inlet", "pressure-inlet",
                                              "traction-free", "pressure-outlet", "resistance",
                                              "windkessel", "symmetry"};
  const std::string type = node.child("type").choice(types, "wall");
  if (!node.child("type").present()) node.error("missing key 'type' (one of wall, velocity-inlet, "
                                                "pressure-inlet, traction-free, pressure-outlet, "
                                                "resistance, windkessel, symmetry)");
  if (type == "wall") c.kind = Kind::Wall;
  if (type == "symmetry") c.kind = Kind::Symmetry;
  if (type == "traction-free") c.kind = Kind::TractionFree;
  if (type == "velocity-inlet") {
    c.kind = Kind::VelocityInlet;
    c.profile = node.child("profile").choice({"parabolic", "uniform"}, "parabolic") == "uniform"
                    ? BoundaryCondition::Profile::Uniform
                    : BoundaryCondition::Profile::Parabolic;
    c.peakVelocity = node.requiredNumber("peak");
    c.time = readTimeFunction(node.child("time"), 1.0);
  }
  if (type == "pressure-inlet" || type == "pressure-outlet") {
    c.kind = type == "pressure-inlet" ? Kind::PressureInlet : Kind::PressureOutlet;
    c.time = readTimeFunction(node.child("pressure"), 0.0);
  }
  if (type == "resistance" || type == "windkessel") {
    c.kind = type == "resistance" ? Kind::Resistance : Kind::Windkessel;
    c.resistance = node.requiredNumber("resistance", Range::nonNegative());
    c.referencePressure = node.number("reference-pressure", 0.0);
    if (type == "windkessel") {
      c.distalResistance = node.requiredNumber("distal-resistance", Range::positive());
      c.compliance = node.requiredNumber("compliance", Range::positive());
    }
  }
  node.finish();
  return c;
}

} // namespace

Eigen::Vector3d WallMotion::at(const Eigen::Vector3d& x, int dim, double t) const {
  const double s = amplitude * std::sin(2.0 * M_PI * t / period);
  if (!radial) return s * direction;
  if (dim == 2) return Eigen::Vector3d(0, x.y() >= 0 ? s : -s, 0);
  Eigen::Vector3d r(x.x(), x.y(), 0.0);
  return r.norm() > 0 ? Eigen::Vector3d(s * r.normalized()) : Eigen::Vector3d::Zero();
}

namespace {

// Element, linearization and the nonlinear and linear solvers of the flow.
void readFlow(const yaml::Settings& settings, const std::string& model, NavierStokesSettings& flow) {
  flow.model = model == "stokes" ? FlowModel::Stokes : FlowModel::NavierStokes;
  flow.density = settings.requiredNumber("density", Range::positive());
  flow.viscosity = settings.requiredNumber("viscosity", Range::positive());
  flow.scheme = settings.child("time-scheme").choice({"bdf1", "bdf2"}, "bdf2") == "bdf1"
                    ? TimeScheme::Bdf1
                    : TimeScheme::Bdf2;
  const bool p1 =
      settings.child("element").choice({"taylor-hood", "p1p1"}, "taylor-hood") == "p1p1";
  flow.element = p1 ? FlowElement::StabilizedP1 : FlowElement::TaylorHood;
  // The stabilized element is the fast one: it steps semi-implicitly unless told otherwise, and
  // has no Newton Jacobian (StabilizedP1Kernel.hpp).
  const std::string linearization = settings.child("linearization").choice(
      {"newton", "picard", "semi-implicit"}, p1 ? "semi-implicit" : "newton");
  flow.linearization = linearization == "picard"          ? Linearization::Picard
                       : linearization == "semi-implicit" ? Linearization::SemiImplicit
                                                          : Linearization::Newton;
  if (p1 && flow.linearization == Linearization::Newton)
    settings.child("linearization").error("newton is not available with element: p1p1; use "
                                          "semi-implicit (the default) or picard");
  flow.maxNonlinearIterations =
      static_cast<int>(settings.integer("max-nonlinear-iterations", 25, Range::atLeast(1)));
  flow.nonlinearTolerance = settings.number("nonlinear-tolerance", 1e-10, Range::positive());
}

// linear-solver: TYPE or {type, petsc-options, tolerance}; the top-level linear-tolerance and
// petsc-options of older scenes still count when the block does not say otherwise.
bool readLinear(const yaml::Settings& settings, LinearSolverSettings& linear, bool p1) {
  const double tolerance = settings.number("linear-tolerance", 1e-10, Range::positive());
  const std::string options = settings.string("petsc-options", "");
  const yaml::Settings node = settings.child("linear-solver");
  const runtime::LinearSolverBlock block = runtime::readLinearSolver(
      node, {"direct", "lagged-lu", "fieldsplit", "ilu"}, "direct", tolerance);
  linear.kind = block.type == "fieldsplit"  ? LinearSolverKind::FieldSplit
                : block.type == "ilu"       ? LinearSolverKind::Ilu
                : block.type == "lagged-lu" ? LinearSolverKind::LaggedLu
                                            : LinearSolverKind::Direct;
  if (!p1 && linear.kind == LinearSolverKind::Ilu)
    node.error("ilu needs element: p1p1 (Taylor-Hood's pressure block is zero); use fieldsplit "
               "or direct");
  linear.relativeTolerance = block.tolerance;
  linear.extraOptions = block.petscOptions.value_or(options);
  return block.given;
}

void readMotion(const yaml::Settings& motion, MeshMotionSettings& result) {
  if (!motion.present()) return;
  const std::string method =
      motion.child("method").choice({"harmonic", "biharmonic", "laplacian-smoothing"}, "harmonic");
  result.method = method == "harmonic"     ? MeshMotionMethod::Harmonic
                  : method == "biharmonic" ? MeshMotionMethod::Biharmonic
                                           : MeshMotionMethod::LaplacianSmoothing;
  result.stiffening = motion.number("stiffening", 1.0, Range::nonNegative());
  result.incremental = motion.boolean("incremental", false);
  if (result.incremental && result.method == MeshMotionMethod::LaplacianSmoothing)
    motion.child("incremental").error("applies to method: harmonic or biharmonic");
  result.tolerance = motion.number("tolerance", 1e-4, Range::positive());
  result.maxSweeps = static_cast<int>(motion.integer("max-sweeps", 100000, Range::atLeast(1)));
  motion.finish();
}

void readInitial(const yaml::Settings& initial, NavierStokesSettings& flow) {
  if (!initial.present()) return;
  const yaml::Settings velocity = initial.child("velocity");
  if (velocity.present()) {
    const auto v = velocity.numbers();
    if (v.size() != 3) velocity.error("give the uniform initial velocity as [ux, uy, uz] (uz = 0 in 2D)");
    else flow.initialVelocity = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  flow.initialPressure = initial.number("pressure", 0.0);
  initial.finish();
}

std::optional<WallMotion> readWallMotion(const yaml::Settings& wall) {
  if (!wall.present()) return std::nullopt;
  WallMotion w;
  w.group = wall.requiredString("group");
  const yaml::Settings direction = wall.child("direction");
  if (direction.isScalar()) {
    direction.choice({"radial"}, "radial");
  } else if (direction.present()) {
    const auto v = direction.numbers();
    if (v.size() != 3) direction.error("give `radial` or a vector [x, y, z]");
    else w = {w.group, false, Eigen::Vector3d(v[0], v[1], v[2]).normalized(), 0, 1};
  }
  w.amplitude = wall.requiredNumber("amplitude");
  w.period = wall.number("period", 1.0, Range::positive());
  wall.finish();
  return w;
}

void readOutput(const yaml::Settings& output, const std::string& ownMesh, FluidSceneSettings& result) {
  if (!output.present()) return;
  runtime::OutputBlock block = runtime::readOutput(output, "out/fluid", ownMesh);
  result.outputDir = block.dir;
  result.outputEvery = block.every;
  result.watchPoints = std::move(block.watch);
  const yaml::Settings forces = output.child("forces");
  for (const auto& name : forces.keys()) {
    const yaml::Settings groups = forces.child(name);
    ForceOutput f{name, groups.strings(),
                  groups.file() + ":" + std::to_string(groups.line()) + ": " + groups.path()};
    if (!f.groups.empty()) result.forces.push_back(std::move(f));
    else if (groups.isSequence()) groups.error("list the wall groups to sum, e.g. [cylinder, flag]");
  }
  output.finish();
}

} // namespace

FluidSceneSettings FluidSceneSettings::read(const yaml::Settings& settings, const std::string& model,
                                            const std::string& sceneFile, const std::string& ownMesh) {
  FluidSceneSettings result;
  const runtime::MeshFile mesh = runtime::readMeshFile(settings, sceneFile);
  mesh.block.finish();
  result.meshPath = mesh.path;
  readFlow(settings, model, result.flow);
  result.timeStep = settings.number("time-step", 1e-3, Range::positive());
  result.linearSolverGiven =
      readLinear(settings, result.flow.linear, result.flow.element == FlowElement::StabilizedP1);
  const yaml::Settings boundaries = settings.required("boundaries");
  for (const auto& group : boundaries.keys())
    result.flow.boundaries.push_back(readBoundary(boundaries.child(group), group));
  readMotion(settings.child("mesh-motion"), result.motion);
  const runtime::InterfaceBlock interface = runtime::readInterface(
      settings.child("interface"), "write", {"pressure", "traction", "force"}, "pressure");
  result.interfaceGroup = interface.group;
  result.interfaceData = interface.data == "traction" ? InterfaceData::Traction
                         : interface.data == "force"  ? InterfaceData::Force
                                                      : InterfaceData::Pressure;
  readInitial(settings.child("initial"), result.flow);
  result.wallMotion = readWallMotion(settings.child("wall-motion"));
  readOutput(settings.child("output"), ownMesh, result);
  settings.finish();
  settings.errors().throwIfAny();
  return result;
}

} // namespace systole::fluid::ns
