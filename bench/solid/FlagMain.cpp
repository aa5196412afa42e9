// systole-bench-solid-flag: the cost of one solid-fe solve as a coupled run asks for it, on the
// Turek–Hron flag (meshes/solid/turek-hron-csm.geo, Tri6, plane strain, Saint Venant–Kirchhoff
// with the FSI2 solid: μ = 0.5e6 Pa, ν = 0.4, ρ = 1e4 kg/m³; Newmark, clamped on its arc).
//
//   scripts/bench solid-flag [--size H] [--dt S] [--windows N] [--solves K] [--lift PA]
//                            [--solver cholmod|umfpack] [--tangent-reuse R (newton's, default 0.1)]
//
// In process, one thread (run with OMP_THREAD_LIMIT=1 OPENBLAS_NUM_THREADS=1 to match the CSM
// bench). Each time window is solved K times from the window's checkpoint, as implicit coupling
// does: the follower (Cauchy) traction on `interface` converges to the window's value with a
// relative error 1e-2, -1e-3, 1e-4, ... (the last solve exact). The traction: a drag L/5 in x
// and a lift L sin(2π 2 Hz t) (x - 0.25)/0.35 in y, ramped in over 50 ms; L = --lift, 500 Pa
// (FSI2-like; FSI1's loads are about 1 Pa, where round-off in the residual shows). Timed: the wall
// and CPU time of TimeIntegrator::step only (CPU time is the steadier on a shared machine), then
// the pieces of one Newton iteration at the final state (CPU time). Prints both; writes --csv
// with case,ms_per_solve,cpu_ms_per_solve,newton_per_solve,factorizations_per_solve,solves,
// max_relative_residual.
//
// Measured (December, 2 cores shared with other builds; 100 windows x 4 solves, CPU ms per solve
// and Newton iterations per solve, before -> after branch solidfast):
//   h = 5 mm, 1633 nodes:   lift 500 Pa  2.22 -> 1.13 ms, 3.53 -> 2.72;  lift 20 Pa  1.75 -> 0.94 ms,
//                           2.55 -> 2.06;  lift 1 Pa  no convergence (‖R‖ stalled at 2.6e-11,
//                           reference 3.6e-4) -> 0.80 ms, 1.58
//   h = 6.5 mm, 997 nodes:  lift 500 Pa  1.33 -> 0.66 ms, 3.53 -> 2.71;  lift 20 Pa  1.03 -> 0.54 ms;
//                           lift 1 Pa  no convergence -> 0.47 ms
//   FSI1's window, --dt 0.1 (h = 5 mm, 50 windows): lift 2 Pa  8.14 -> 1.85 ms, 2.90 -> 1.88,
//                           factorizations per solve 0.95 -> 0.28;  lift 20 Pa  10.1 -> 2.24 ms,
//                           4.68 -> 2.85
// The pieces (h = 5 mm, CPU ms, before -> after): a residual's internal force 0.254 -> 0.139,
// factorization 4.61 -> 1.75, back-substitution 0.118 -> 0.067; a solve is now ~3.7 residuals
// and back-substitutions, and a fresh tangent (assembly 0.9 + load stiffness 0.3 ms + the
// factorization) once in 50 solves.
#include "common/fem/GmshMesh.hpp"
#include "common/fem/WatchPoints.hpp"
#include "solid-solver/fe/TimeIntegrator.hpp"


#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>

using namespace systole;
using Clock = std::chrono::steady_clock;

namespace {

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Process CPU time [ms]: steadier than wall time on a shared machine (one thread here).
double cpuMs() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * t.tv_sec + 1e-6 * t.tv_nsec;
}

// Mean CPU time [ms] of `repeat` calls of f.
template <class F>
double timeOf(int repeat, F&& f) {
  const double start = cpuMs();
  for (int i = 0; i < repeat; ++i) f();
  return (cpuMs() - start) / repeat;
}

void setTraction(solid::SolidModel& model, int load, double lift0, double t, double error) {
  auto& l = model.surfaceLoad(load);
  const double ramp = std::min(1.0, t / 0.05);
  const double lift = lift0 * std::sin(2 * std::numbers::pi * 2 * t);
  for (std::size_t i = 0; i < l.nodes.size(); ++i) {
    const double x = model.mesh().point(l.nodes[i])[0];
    const double wobble = 1 + error * std::cos(40 * x); // the coupling's error, not uniform
    l.values[2 * i] = ramp * wobble * lift0 / 5;
    l.values[2 * i + 1] = ramp * wobble * lift * (x - 0.25) / 0.35;
  }
}

struct Options {
  double h = 0.005, dt = 1e-3, lift = 500, tangentReuse = solid::NewtonSettings{}.tangentReuse;
  int windows = 100, solves = 4;
  std::string csvPath = "out/bench/solid-flag.csv", solverKind = "cholmod";
};

// False (after the usage on stderr) for an unknown argument.
bool parseArguments(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool value = i + 1 < argc;
    if (arg == "--csv" && value) o.csvPath = argv[++i];
    else if (arg == "--size" && value) o.h = std::stod(argv[++i]);
    else if (arg == "--dt" && value) o.dt = std::stod(argv[++i]);
    else if (arg == "--windows" && value) o.windows = std::stoi(argv[++i]);
    else if (arg == "--lift" && value) o.lift = std::stod(argv[++i]);
    else if (arg == "--solves" && value) o.solves = std::stoi(argv[++i]);
    else if (arg == "--solver" && value) o.solverKind = argv[++i];
    else if (arg == "--tangent-reuse" && value) o.tangentReuse = std::stod(argv[++i]);
    else {
      std::cerr << "systole-bench-solid-flag: unknown argument '" << arg
                << "'; usage: [--csv PATH] [--size H] [--dt S] [--windows N] [--solves K] [--lift PA] [--solver cholmod|umfpack] [--tangent-reuse R]\n";
      return false;
    }
  }
  return true;
}

solid::IntegratorSettings integratorSettings(const Options& o) {
  solid::IntegratorSettings settings;
  settings.scheme = solid::TimeScheme::Newmark;
  settings.linearSolver.kind = o.solverKind;
  settings.newton.tangentReuse = o.tangentReuse;
  settings.loadStiffness = solid::loadStiffnessFromName("auto", o.solverKind);
  return settings;
}

struct SolveTotals {
  long iterations = 0, factorizations = 0, count = 0;
  double solveMs = 0, solveCpuMs = 0, worst = 0;
};

// Every window solved `solves` times from its checkpoint, the traction's error shrinking.
SolveTotals runWindows(solid::SolidModel& model, solid::TimeIntegrator& integrator, int load,
                       const Options& o) {
  SolveTotals t;
  for (int n = 0; n < o.windows; ++n) {
    const solid::SolidState checkpoint = integrator.state();
    for (int k = 0; k < o.solves; ++k) {
      integrator.restore(checkpoint);
      const double error = k + 1 == o.solves ? 0.0 : (k % 2 ? -1 : 1) * 1e-2 * std::pow(10.0, -k);
      setTraction(model, load, o.lift, checkpoint.time + o.dt, error);
      const auto start = Clock::now();
      const double cpuStart = cpuMs();
      const solid::NewtonResult r = integrator.step(o.dt);
      t.solveCpuMs += cpuMs() - cpuStart;
      t.solveMs += msSince(start);
      t.iterations += r.iterations;
      t.factorizations += r.factorizations;
      t.worst = std::max(t.worst, r.residual / r.reference);
      ++t.count;
    }
  }
  return t;
}

// The pieces of one Newton iteration at the final state (the tangent as the step forms it,
// without inertia: the costs are the same).
void printNewtonPieces(solid::SolidModel& model, const Eigen::VectorXd& u,
                       const solid::IntegratorSettings& settings, double dt) {
  Eigen::VectorXd f, y;
  fem::SparseMatrix K(model.pattern()), M(model.pattern());
  auto solver = fem::makeLinearSolver(settings.linearSolver);
  const double withK = timeOf(20, [&] { model.internalForce(u, f, &K); });
  const double withoutK = timeOf(50, [&] { model.internalForce(u, f, nullptr); });
  const double external = timeOf(50, [&] { model.externalForce(u, 1.0, f); });
  const double loadK = timeOf(20, [&] { model.addLoadStiffness(u, 1.0, K); K.symmetrize(); });
  model.massMatrix(M);
  const double multiply = timeOf(50, [&] { M.multiply(u, y); });
  model.internalForce(u, f, &K);
  for (std::size_t i = 0; i < K.values().size(); ++i) K.values()[i] += 4 / (dt * dt) * M.values()[i];
  K.constrain(model.fixed());
  const double analyse = timeOf(1, [&] { solver->setOperator(K); }); // with the symbolic analysis
  const double factor = timeOf(20, [&] { solver->setOperator(K); });
  const double backSubstitute = timeOf(50, [&] { solver->solve(f, y); });
  const double massMs = timeOf(20, [&] { model.massMatrix(M); });
  std::printf("\none Newton iteration's pieces [cpu ms]: internal force + tangent %.3f, internal force "
              "alone %.3f, external force %.3f, load stiffness + symmetrize %.3f, M a %.3f, "
              "factorization %.3f (the first, with the symbolic analysis, %.3f), back-substitution %.3f "
              "(mass matrix %.3f, once)\n",
              withK, withoutK, external, loadK, multiply, factor, analyse, backSubstitute, massMs);
}

void writeCsv(const std::string& csvPath, const std::string& name, const SolveTotals& t) {
  std::filesystem::create_directories(std::filesystem::path(csvPath).parent_path());
  std::ofstream csv(csvPath);
  if (!csv) throw std::runtime_error(csvPath + ": cannot create");
  csv << "case,ms_per_solve,cpu_ms_per_solve,newton_per_solve,factorizations_per_solve,solves,max_relative_residual\n"
      << name << "," << t.solveMs / t.count << "," << t.solveCpuMs / t.count << ","
      << double(t.iterations) / t.count << "," << double(t.factorizations) / t.count << ","
      << t.count << "," << t.worst << "\n";
}

} // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parseArguments(argc, argv, o)) return 2;
  try {
    const double mu = 0.5e6, nu = 0.4;
    solid::SolidModel model(
        fem::generateGmshMesh(SYSTOLE_SOURCE_DIR "/meshes/solid/turek-hron-csm.geo", 2, o.h),
        {solid::MaterialLaw::StVenantKirchhoff, 2 * mu * (1 + nu), nu, 1e4});
    model.fixGroup("clamp", 0, 0.0);
    model.fixGroup("clamp", 1, 0.0);
    const int load = model.addSurfaceLoad("interface", solid::SurfaceLoadKind::Traction, true, {0.0, 0.0});
    const solid::IntegratorSettings settings = integratorSettings(o);
    solid::TimeIntegrator integrator(model, settings);
    const SolveTotals t = runWindows(model, integrator, load, o);

    const int tip = fem::nearestNode(model.mesh(), {0.6, 0.2, 0});
    const std::string name = "flag-tri6-" + std::to_string(model.dofCount()) + "dof-" + o.solverKind;
    std::printf("solid flag benchmark: %d nodes, %d DOF, dt = %g s, %d windows x %d solves; tip at t = %g: "
                "(%.6e, %.6e) m\n",
                model.mesh().nodeCount(), model.dofCount(), o.dt, o.windows, o.solves, integrator.state().time,
                integrator.state().u[2 * tip], integrator.state().u[2 * tip + 1]);
    std::printf("%-28s %9s %9s %13s %13s %7s %12s\n", "case", "ms/solve", "cpu ms", "newton/solve",
                "factor/solve", "solves", "max |R|/ref");
    std::printf("%-28s %9.3f %9.3f %13.3f %13.3f %7ld %12.2e\n", name.c_str(), t.solveMs / t.count,
                t.solveCpuMs / t.count, double(t.iterations) / t.count, double(t.factorizations) / t.count,
                t.count, t.worst);
    printNewtonPieces(model, integrator.state().u, settings, o.dt);
    writeCsv(o.csvPath, name, t);
    std::printf("CSV: %s\n", o.csvPath.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "systole-bench-solid-flag: " << e.what() << "\n";
    return 1;
  } catch (const std::string& e) { // gmsh 4.8 throws std::string
    std::cerr << "systole-bench-solid-flag: gmsh: " << e << "\n";
    return 1;
  }
}
