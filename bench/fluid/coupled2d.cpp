// systole-bench-fluid-2d: wall time per Taylor–Hood fluid solve on a 2D scene mesh as an implicit
// coupling sees it: every window solved `--iterations` times from its start, the interface's
// increment a little off in all but the last (a prescribed swing; the mesh follows by harmonic
// extension), once per linear solver given. Prints per solver the ms per solve and its split,
// Newton and GMRES iterations and LU factorizations per solve, and how far its final state is
// from the first solver's (relative max norm).
//
//   systole-bench-fluid-2d [--case flap|turek-hron] [--mesh FILE] [--steps 30] [--iterations 2]
//                          [--dt S] [--linear direct,lagged-lu] [--csv FILE] [--petsc "OPTIONS"]
//                          [--newton-tolerance 1e-4] [--lagged-iterations 4]  (lagged-lu's)
//
// The mesh defaults to the case's shipped one (meshes/fluid/perpendicular-flap-fluid.geo,
// meshes/fluid/turek-hron-fluid-coarse.geo).
// flap: the perpendicular-flap fluid (ρ 1, μ 1, uniform inflow 10 m/s, starting at 10 m/s,
// Δt 0.01), the flap bending x = 0.2 m sin(πt/1.5) (y/1 m)². turek-hron: FSI3's fluid (ρ 1000,
// μ 1, parabolic inflow peak 3 m/s ramped over 0.05 s, Δt 1e-3), the flag swinging
// y = 0.03 m sin(2π 5.5 t) ((x − 0.25)/0.35)².
#include "common/Error.hpp"
#include "fluid-solver/ns/MeshMotion.hpp"
#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace systole;
using namespace systole::fluid::ns;

namespace {

struct Case {
  NavierStokesSettings settings;
  std::string interface;
  double dt = 0;
  // Interface displacement of a vertex at `position` and time t.
  Eigen::Vector3d (*displacement)(const Eigen::Vector3d& position, double t) = nullptr;
};

BoundaryCondition condition(const std::string& group, BoundaryCondition::Kind kind) {
  BoundaryCondition c;
  c.group = group;
  c.kind = kind;
  return c;
}

Case makeCase(const std::string& name) {
  using Kind = BoundaryCondition::Kind;
  Case c;
  BoundaryCondition in = condition("inlet", Kind::VelocityInlet);
  if (name == "flap") {
    c.settings.density = 1.0;
    c.settings.viscosity = 1.0;
    c.settings.initialVelocity = {10, 0, 0};
    in.profile = BoundaryCondition::Profile::Uniform;
    in.peakVelocity = 10.0;
    c.settings.boundaries = {in, condition("outlet", Kind::TractionFree),
                             condition("walls", Kind::Wall), condition("flap", Kind::Wall)};
    c.interface = "flap";
    c.dt = 0.01;
    c.displacement = [](const Eigen::Vector3d& x, double t) -> Eigen::Vector3d {
      return {0.2 * std::sin(M_PI * t / 1.5) * x.y() * x.y(), 0, 0};
    };
  } else if (name == "turek-hron") {
    c.settings.density = 1000.0;
    c.settings.viscosity = 1.0;
    in.profile = BoundaryCondition::Profile::Parabolic;
    in.peakVelocity = 3.0;
    in.time.kind = TimeFunction::Kind::Ramp;
    in.time.duration = 0.05;
    c.settings.boundaries = {in, condition("outlet", Kind::TractionFree),
                             condition("walls", Kind::Wall), condition("cylinder", Kind::Wall),
                             condition("flag", Kind::Wall)};
    c.interface = "flag";
    c.dt = 1e-3;
    c.displacement = [](const Eigen::Vector3d& x, double t) -> Eigen::Vector3d {
      const double along = std::max(0.0, (x.x() - 0.25) / 0.35);
      return {0, 0.03 * std::sin(2 * M_PI * 5.5 * t) * along * along, 0};
    };
  } else {
    throw ConfigError("--case: " + name + " is not flap or turek-hron");
  }
  return c;
}

LinearSolverKind linearKind(const std::string& name) {
  if (name == "direct") return LinearSolverKind::Direct;
  if (name == "lagged-lu") return LinearSolverKind::LaggedLu;
  if (name == "fieldsplit") return LinearSolverKind::FieldSplit;
  throw ConfigError("--linear: " + name + " is not direct, lagged-lu or fieldsplit");
}

struct Totals {
  int solves = 0, newton = 0, linear = 0, factorizations = 0;
  double seconds = 0, assembly = 0, matrix = 0, preconditioner = 0, krylov = 0;
  void add(const StepReport& r) {
    ++solves;
    newton += r.nonlinearIterations;
    linear += r.linearIterations;
    factorizations += r.factorizations;
    seconds += r.seconds;
    assembly += r.assemblySeconds;
    matrix += r.matrixSeconds;
    preconditioner += r.preconditionerSeconds;
    krylov += r.krylovSeconds;
  }
};

struct Options {
  std::string caseName = "flap", meshFile, linears = "direct,lagged-lu", csv, petsc;
  int steps = 30, iterations = 2;
  double dt = 0, newtonTolerance = 0;
  int laggedIterations = 0;
};

Options parseArguments(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--case") o.caseName = value;
    else if (key == "--mesh") o.meshFile = value;
    else if (key == "--steps") o.steps = std::stoi(value);
    else if (key == "--iterations") o.iterations = std::stoi(value);
    else if (key == "--dt") o.dt = std::stod(value);
    else if (key == "--linear") o.linears = value;
    else if (key == "--csv") o.csv = value;
    else if (key == "--petsc") o.petsc = value;
    else if (key == "--newton-tolerance") o.newtonTolerance = std::stod(value);
    else if (key == "--lagged-iterations") o.laggedIterations = std::stoi(value);
    else throw ConfigError("unknown option " + key);
  }
  if (o.meshFile.empty())
    o.meshFile = std::string(SYSTOLE_SOURCE_DIR) + (o.caseName == "turek-hron" ? "/meshes/fluid/turek-hron-fluid-coarse.geo"
                                                                               : "/meshes/fluid/perpendicular-flap-fluid.geo");
  return o;
}

// The windows of one solver: each solved `iterations` times from its start (the interface
// increment a little off in all but the last); the totals leave out the first window, which
// holds the one-off setup.
Totals runWindows(NavierStokesSolver& solver, const FluidMesh& mesh, const MeshMotion& motion,
                  const Case& c, const Options& o) {
  const std::vector<int> interface = mesh.boundaryVertices(c.interface);
  Eigen::Matrix3Xd previous = Eigen::Matrix3Xd::Zero(3, mesh.vertexCount());
  Totals totals;
  for (int n = 1; n <= o.steps; ++n) {
    const FlowState start = solver.state();
    for (int k = 0; k < o.iterations; ++k) {
      if (k > 0) solver.setState(start);
      // The coupling's earlier guesses miss the window's interface increment by 5 %, then
      // 0.5 %, ...: a predictor's error shrunk by each iteration.
      const double off = k + 1 == o.iterations ? 1.0 : 1.0 + 0.05 * std::pow(0.1, k);
      Eigen::Matrix3Xd boundary = Eigen::Matrix3Xd::Zero(3, mesh.vertexCount());
      for (const int v : interface)
        boundary.col(v) = c.displacement(mesh.points.col(v), (n - 1) * c.dt) +
                          off * (c.displacement(mesh.points.col(v), n * c.dt) -
                                 c.displacement(mesh.points.col(v), (n - 1) * c.dt));
      const Eigen::Matrix3Xd displacement = motion.solve(boundary, previous);
      const StepReport report = solver.step(c.dt, mesh.points + displacement);
      if (n > 1) totals.add(report);
      if (k + 1 == o.iterations) previous = displacement;
    }
  }
  return totals;
}

// Relative max-norm distance of `state` from `first`'s velocity and pressure.
void difference(const FlowState& state, const FlowState& first, double& du, double& dp) {
  du = (state.velocity - first.velocity).cwiseAbs().maxCoeff() / first.velocity.cwiseAbs().maxCoeff();
  dp = (state.pressure - first.pressure).cwiseAbs().maxCoeff() / first.pressure.cwiseAbs().maxCoeff();
}

void printRow(std::ostream* csv, const Options& o, const std::string& name, int unknowns,
              const Totals& totals, double du, double dp) {
  const double s = 1e3 / totals.solves;
  std::printf("%-11s %8d %8.1f %8.1f %8.1f %8.1f %8.1f %7.2f %7.2f %7.2f %10.2e %10.2e\n",
              name.c_str(), unknowns, totals.seconds * s, totals.assembly * s,
              totals.matrix * s, totals.preconditioner * s, totals.krylov * s,
              double(totals.newton) / totals.solves, double(totals.linear) / totals.newton,
              double(totals.factorizations) / totals.solves, du, dp);
  if (csv)
    *csv << o.caseName << ',' << name << ',' << unknowns << ',' << totals.seconds * s
         << ',' << totals.assembly * s << ',' << totals.matrix * s << ','
         << totals.preconditioner * s << ',' << totals.krylov * s << ','
         << double(totals.newton) / totals.solves << ','
         << double(totals.linear) / totals.newton << ','
         << double(totals.factorizations) / totals.solves << ',' << du << ',' << dp << '\n';
}

} // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parseArguments(argc, argv);
    const FluidMesh mesh = readGmshFile(o.meshFile);
    Case c = makeCase(o.caseName);
    if (o.dt > 0) c.dt = o.dt;
    const MeshMotion motion(mesh, MeshMotionSettings{});

    std::ofstream out;
    if (!o.csv.empty()) {
      out.open(o.csv);
      out << "case,linear,unknowns,ms_per_solve,assembly_ms,matrix_ms,preconditioner_ms,krylov_ms,"
             "newton_per_solve,linear_per_newton,factorizations_per_solve,velocity_difference,"
             "pressure_difference\n";
    }
    std::printf("%s: %d triangles, Δt %g, %d windows × %d iterations\n", o.caseName.c_str(),
                mesh.cellCount(), c.dt, o.steps, o.iterations);
    std::printf("%-11s %8s %8s %8s %8s %8s %8s %7s %7s %7s %10s %10s\n", "linear", "unknowns",
                "ms/solve", "assembly", "matrix", "pc", "krylov", "newton", "lin/nwt", "LU/slv",
                "du", "dp");
    FlowState first;
    std::stringstream names(o.linears);
    for (std::string name; std::getline(names, name, ',');) {
      NavierStokesSettings settings = c.settings;
      settings.linear.kind = linearKind(name);
      settings.linear.extraOptions = o.petsc;
      if (o.newtonTolerance > 0) settings.linear.newtonTolerance = o.newtonTolerance;
      if (o.laggedIterations > 0) settings.linear.laggedIterations = o.laggedIterations;
      NavierStokesSolver solver(mesh, settings);
      const Totals totals = runWindows(solver, mesh, motion, c, o);
      double du = 0, dp = 0;
      if (first.velocity.size() == 0) first = solver.state();
      else difference(solver.state(), first, du, dp);
      printRow(out.is_open() ? &out : nullptr, o, name, solver.unknownCount(), totals, du, dp);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "systole-bench-fluid-2d: " << e.what() << '\n';
    return 2;
  }
}
