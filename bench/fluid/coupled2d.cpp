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

} // namespace

int main(int argc, char** argv) {
  try {
    std::string caseName = "flap", meshFile, linears = "direct,lagged-lu", csv, petsc;
    int steps = 30, iterations = 2;
    double dt = 0, newtonTolerance = 0;
    int laggedIterations = 0;
    for (int i = 1; i + 1 < argc; i += 2) {
      const std::string key = argv[i], value = argv[i + 1];
      if (key == "--case") caseName = value;
      else if (key == "--mesh") meshFile = value;
      else if (key == "--steps") steps = std::stoi(value);
      else if (key == "--iterations") iterations = std::stoi(value);
      else if (key == "--dt") dt = std::stod(value);
      else if (key == "--linear") linears = value;
      else if (key == "--csv") csv = value;
      else if (key == "--petsc") petsc = value;
      else if (key == "--newton-tolerance") newtonTolerance = std::stod(value);
      else if (key == "--lagged-iterations") laggedIterations = std::stoi(value);
      else throw ConfigError("unknown option " + key);
    }
    if (meshFile.empty())
      meshFile = std::string(SYSTOLE_SOURCE_DIR) + (caseName == "turek-hron" ? "/meshes/fluid/turek-hron-fluid-coarse.geo"
                                                                             : "/meshes/fluid/perpendicular-flap-fluid.geo");
    const FluidMesh mesh = readGmshFile(meshFile);
    Case c = makeCase(caseName);
    if (dt > 0) c.dt = dt;
    const MeshMotion motion(mesh, MeshMotionSettings{});
    const std::vector<int> interface = mesh.boundaryVertices(c.interface);

    std::ofstream out;
    if (!csv.empty()) {
      out.open(csv);
      out << "case,linear,unknowns,ms_per_solve,assembly_ms,matrix_ms,preconditioner_ms,krylov_ms,"
             "newton_per_solve,linear_per_newton,factorizations_per_solve,velocity_difference,"
             "pressure_difference\n";
    }
    std::printf("%s: %d triangles, Δt %g, %d windows × %d iterations\n", caseName.c_str(),
                mesh.cellCount(), c.dt, steps, iterations);
    std::printf("%-11s %8s %8s %8s %8s %8s %8s %7s %7s %7s %10s %10s\n", "linear", "unknowns",
                "ms/solve", "assembly", "matrix", "pc", "krylov", "newton", "lin/nwt", "LU/slv",
                "du", "dp");
    FlowState first;
    std::stringstream names(linears);
    for (std::string name; std::getline(names, name, ',');) {
      NavierStokesSettings settings = c.settings;
      settings.linear.kind = linearKind(name);
      settings.linear.extraOptions = petsc;
      if (newtonTolerance > 0) settings.linear.newtonTolerance = newtonTolerance;
      if (laggedIterations > 0) settings.linear.laggedIterations = laggedIterations;
      NavierStokesSolver solver(mesh, settings);
      Eigen::Matrix3Xd previous = Eigen::Matrix3Xd::Zero(3, mesh.vertexCount());
      Totals totals;
      for (int n = 1; n <= steps; ++n) {
        const FlowState start = solver.state();
        for (int k = 0; k < iterations; ++k) {
          if (k > 0) solver.setState(start);
          // The coupling's earlier guesses miss the window's interface increment by 5 %, then
          // 0.5 %, ...: a predictor's error shrunk by each iteration.
          const double off = k + 1 == iterations ? 1.0 : 1.0 + 0.05 * std::pow(0.1, k);
          Eigen::Matrix3Xd boundary = Eigen::Matrix3Xd::Zero(3, mesh.vertexCount());
          for (const int v : interface)
            boundary.col(v) = c.displacement(mesh.points.col(v), (n - 1) * c.dt) +
                              off * (c.displacement(mesh.points.col(v), n * c.dt) -
                                     c.displacement(mesh.points.col(v), (n - 1) * c.dt));
          const Eigen::Matrix3Xd displacement = motion.solve(boundary, previous);
          const StepReport report = solver.step(c.dt, mesh.points + displacement);
          if (n > 1) totals.add(report); // the first window holds the one-off setup
          if (k + 1 == iterations) previous = displacement;
        }
      }
      double du = 0, dp = 0;
      if (first.velocity.size() == 0) {
        first = solver.state();
      } else {
        du = (solver.state().velocity - first.velocity).cwiseAbs().maxCoeff() /
             first.velocity.cwiseAbs().maxCoeff();
        dp = (solver.state().pressure - first.pressure).cwiseAbs().maxCoeff() /
             first.pressure.cwiseAbs().maxCoeff();
      }
      const double s = 1e3 / totals.solves;
      std::printf("%-11s %8d %8.1f %8.1f %8.1f %8.1f %8.1f %7.2f %7.2f %7.2f %10.2e %10.2e\n",
                  name.c_str(), solver.unknownCount(), totals.seconds * s, totals.assembly * s,
                  totals.matrix * s, totals.preconditioner * s, totals.krylov * s,
                  double(totals.newton) / totals.solves, double(totals.linear) / totals.newton,
                  double(totals.factorizations) / totals.solves, du, dp);
      if (out.is_open())
        out << caseName << ',' << name << ',' << solver.unknownCount() << ',' << totals.seconds * s
            << ',' << totals.assembly * s << ',' << totals.matrix * s << ','
            << totals.preconditioner * s << ',' << totals.krylov * s << ','
            << double(totals.newton) / totals.solves << ','
            << double(totals.linear) / totals.newton << ','
            << double(totals.factorizations) / totals.solves << ',' << du << ',' << dp << '\n';
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "systole-bench-fluid-2d: " << e.what() << '\n';
    return 2;
  }
}
