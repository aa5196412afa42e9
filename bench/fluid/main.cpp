// systole-bench-fluid: systole's implicit navier-stokes against OpenFOAM's pimpleFoam (PIMPLE,
// backward Euler = BDF2, GAMG) on the same tetrahedral pipe mesh (gmsh, converted by gmshToFoam),
// the same Δt, viscosity, boundary conditions and linear tolerance, with both of our elements:
//   pipe-hH        Taylor–Hood P2–P1, BDF2, Newton, PETSc field-split + hypre
//   pipe-hH-p1p1   stabilized P1–P1 (SUPG/PSPG/grad-div), BDF2, semi-implicit (one linear solve
//                  per step), GMRES + ILU(0)
// Prints time per step and peak memory side by side and writes the CSV given by --csv
// (case,ours_s,peer_s,ratio,ours_mib,peer_mib); pimpleFoam runs once per mesh, its figures are on
// both rows.
//
//   scripts/bench fluid            (installs the Debian package openfoam when missing)
//   systole-bench-fluid --csv F [--linear fieldsplit|direct]   (Taylor–Hood's linear solver;
//                                                               default fieldsplit)
//                       [--linear-p1 ilu|fieldsplit|direct]    (P1–P1's; default ilu)
//                       [--petsc "OPTIONS"]   (PETSc options added to ours, e.g. -ksp_monitor)
//                       [--element p1p1|taylor-hood]           (only that one; default both)
//                       [--steps N]           (time steps of both codes; default 10)
//                       [--ours-only]         (skip OpenFOAM: our figures alone, for profiling)
//
// Time per step: CPU seconds on both sides (pimpleFoam's ExecutionTime is its CPU time; ours is
// this process's CPU time around each step), first step excluded. Below the table: our Krylov
// iterations per step and where our step's wall time goes (StepReport: assembly, matrix handed
// to PETSc, preconditioner setup, Krylov iterations, the rest), per mesh.
// Peak memory: ours is this process's maximum resident set after each of our runs (it includes
// gmsh and PETSc; OpenFOAM runs in child processes and does not count), the peer's is
// pimpleFoam's, from wait4(). A high-water mark only rises, so our runs go from the smallest
// system to the largest (P1–P1 first); a row whose run did not raise it is marked "≤".
// The two methods are not the same discretization: Taylor–Hood P2–P1 has ~10× the unknowns of the
// cell-centred finite volumes on the same tetrahedra (and is far more accurate per cell).
#include "OpenFoamCase.hpp"

#include "common/Error.hpp"
#include "common/fem/GmshSession.hpp"
#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <gmsh.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace systole;
using namespace systole::fluid::ns;
using systole::bench::PipeCase;
using systole::bench::writeOpenFoamCase;

namespace {

struct Result {
  std::string name;
  double oursSeconds = 0, peerSeconds = 0, oursMib = 0, peerMib = 0;
  int unknowns = 0, cells = 0;
  int nonlinear = 0, krylov = 0; // summed over the timed steps
  int firstKrylov = 0;           // the first step's (a fresh preconditioner)
  // Wall-time split, summed over the timed steps (StepReport).
  double assembly = 0, matrix = 0, preconditioner = 0, solve = 0, wall = 0;
  bool memoryBound = false;      // the high-water mark did not rise: oursMib is an upper bound
};

// One mesh of the bench with OpenFOAM's figures on it.
struct PipeMesh {
  std::string name;
  FluidMesh mesh;
  double peerSeconds = 0, peerMib = 0;
};

struct Discretization {
  std::string suffix;
  FlowElement element;
  Linearization linearization;
  LinearSolverKind linear;
};

// Pipe R = 0.5, L = 2 along z; writes `msh` (format 2.2 for gmshToFoam) and returns the mesh.
FluidMesh pipeMesh(double size, const std::string& msh) {
  fem::restartGmsh(); // default options: each size meshes alone
  gmsh::model::occ::addCylinder(0, 0, 0, 0, 0, 2.0, 0.5);
  gmsh::model::occ::synchronize();
  gmsh::vectorpair faces;
  gmsh::model::getEntities(faces, 2);
  for (const auto& [d, tag] : faces) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(d, tag, x0, y0, z0, x1, y1, z1);
    const std::string name = z1 < 1e-4 ? "inlet" : z0 > 2.0 - 1e-4 ? "outlet" : "wall";
    gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {tag}), name);
  }
  gmsh::model::setPhysicalName(3, gmsh::model::addPhysicalGroup(3, {1}), "fluid");
  gmsh::option::setNumber("Mesh.MeshSizeMax", size);
  gmsh::option::setNumber("Mesh.MeshSizeMin", size);
  gmsh::model::mesh::generate(3);
  gmsh::option::setNumber("Mesh.MshFileVersion", 2.2);
  gmsh::write(msh);
  FluidMesh mesh = fromGmshModel("bench pipe");
  gmsh::clear(); // not held through the runs: our peak memory is the solver's
  return mesh;
}

// CPU time of this process (all threads) [s]: what pimpleFoam's "ExecutionTime" reports for
// itself, and far less sensitive than wall time to other load on a shared machine.
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

double maxRssMib(int who) {
  rusage usage{};
  getrusage(who, &usage);
  return usage.ru_maxrss / 1024.0;
}

// Runs `command` through bash in `dir`; returns the exit status and the child's peak memory.
int runPeer(const std::string& dir, const std::string& command, double* mib) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(127);
    // OpenFOAM's tools find their etc/ through the environment its bashrc sets up.
    const std::string line = "source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1; " + command;
    execl("/bin/bash", "bash", "-c", line.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  if (mib) *mib = usage.ru_maxrss / 1024.0;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Seconds per step from pimpleFoam's "ExecutionTime = X s" lines (first step excluded: start-up).
double peerSecondsPerStep(const std::string& log) {
  std::ifstream in(log);
  std::vector<double> times;
  const std::regex pattern(R"(ExecutionTime = ([0-9.eE+-]+) s)");
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, pattern)) times.push_back(std::stod(m[1]));
  }
  if (times.size() < 2) throw Error(log + ": no time steps found; see the log");
  return (times.back() - times.front()) / static_cast<double>(times.size() - 1);
}

// Runs pimpleFoam on `mesh` (written to dir/pipe.msh); fills the peer's figures.
void runOpenFoam(PipeMesh& pipeMesh, const PipeCase& pipe, const std::string& dir) {
  writeOpenFoamCase(dir, pipe);
  if (runPeer(dir, "gmshToFoam pipe.msh > log.gmshToFoam 2>&1", nullptr) != 0)
    throw Error("gmshToFoam failed; see " + dir + "/log.gmshToFoam");
  if (runPeer(dir, "exec pimpleFoam > log.pimpleFoam 2>&1", &pipeMesh.peerMib) != 0)
    throw Error("pimpleFoam failed; see " + dir + "/log.pimpleFoam");
  pipeMesh.peerSeconds = peerSecondsPerStep(dir + "/log.pimpleFoam");
}

Result runOurs(const PipeMesh& pipeMesh, const Discretization& method, const PipeCase& pipe,
               const std::string& petscOptions) {
  Result result;
  result.name = pipeMesh.name + method.suffix;
  result.cells = pipeMesh.mesh.cellCount();
  result.peerSeconds = pipeMesh.peerSeconds;
  result.peerMib = pipeMesh.peerMib;

  NavierStokesSettings settings;
  settings.scheme = TimeScheme::Bdf2;
  settings.element = method.element;
  settings.linearization = method.linearization;
  settings.density = 1.0;
  settings.viscosity = pipe.kinematicViscosity;
  settings.nonlinearTolerance = 1e-6;
  settings.linear.kind = method.linear;
  settings.linear.relativeTolerance = 1e-6;
  settings.linear.extraOptions = petscOptions;
  BoundaryCondition inlet;
  inlet.group = "inlet";
  inlet.kind = BoundaryCondition::Kind::VelocityInlet;
  inlet.profile = BoundaryCondition::Profile::Uniform;
  inlet.peakVelocity = pipe.inletVelocity;
  BoundaryCondition wall;
  wall.group = "wall";
  BoundaryCondition outlet;
  outlet.group = "outlet";
  outlet.kind = BoundaryCondition::Kind::TractionFree;
  settings.boundaries = {inlet, wall, outlet};
  const double before = maxRssMib(RUSAGE_SELF);
  {
    NavierStokesSolver solver(pipeMesh.mesh, settings);
    result.unknowns = solver.unknownCount();
    double total = 0;
    for (int n = 0; n < pipe.steps; ++n) {
      const double start = cpuSeconds();
      const StepReport report = solver.step(pipe.dt);
      if (n == 0) {
        result.firstKrylov = report.linearIterations;
        continue; // first step excluded, as for the peer
      }
      total += cpuSeconds() - start;
      result.nonlinear += report.nonlinearIterations;
      result.krylov += report.linearIterations;
      result.assembly += report.assemblySeconds;
      result.matrix += report.matrixSeconds;
      result.preconditioner += report.preconditionerSeconds;
      result.solve += report.krylovSeconds;
      result.wall += report.seconds;
    }
    result.oursSeconds = total / (pipe.steps - 1);
  }
  result.oursMib = maxRssMib(RUSAGE_SELF);
  result.memoryBound = result.oursMib <= before;
  return result;
}

LinearSolverKind linearKind(const std::string& name) {
  if (name == "direct") return LinearSolverKind::Direct;
  if (name == "ilu") return LinearSolverKind::Ilu;
  return LinearSolverKind::FieldSplit;
}

struct Options {
  std::string csv = "out/bench/fluid.csv";
  std::string linear = "fieldsplit", linearP1 = "ilu";
  std::string only;         // one element's rows only
  int steps = 10;
  std::vector<double> sizes{0.2, 0.12}; // pipe mesh sizes (R = 0.5): ~1 100 and ~4 700 tets
  bool oursOnly = false;
  std::string petscOptions; // appended to our solver's defaults (e.g. to try preconditioners)
};

// False (after a message on stderr) for an unknown argument or a value out of range.
bool parseArguments(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--csv" && i + 1 < argc) o.csv = argv[++i];
    else if (arg == "--petsc" && i + 1 < argc) o.petscOptions = argv[++i];
    else if (arg == "--linear" && i + 1 < argc) o.linear = argv[++i];
    else if (arg == "--linear-p1" && i + 1 < argc) o.linearP1 = argv[++i];
    else if (arg == "--element" && i + 1 < argc) o.only = argv[++i];
    else if (arg == "--steps" && i + 1 < argc) o.steps = std::max(2, std::atoi(argv[++i]));
    else if (arg == "--ours-only") o.oursOnly = true;
    else if (arg == "--sizes" && i + 1 < argc) {
      o.sizes.clear();
      std::stringstream list(argv[++i]);
      for (std::string item; std::getline(list, item, ',');) o.sizes.push_back(std::atof(item.c_str()));
    }
    else {
      std::fprintf(stderr, "systole-bench-fluid: unknown argument '%s' (--csv F, --linear "
                           "fieldsplit|direct, --linear-p1 ilu|fieldsplit|direct, --element "
                           "p1p1|taylor-hood, --steps N, --sizes H1,H2,..., --ours-only, --petsc OPTIONS)\n",
                   arg.c_str());
      return false;
    }
  }
  if ((o.linear != "fieldsplit" && o.linear != "direct") ||
      (o.linearP1 != "ilu" && o.linearP1 != "fieldsplit" && o.linearP1 != "direct") ||
      (!o.only.empty() && o.only != "p1p1" && o.only != "taylor-hood") || o.sizes.empty() ||
      std::any_of(o.sizes.begin(), o.sizes.end(), [](double h) { return !(h > 0.01 && h < 1.0); })) {
    std::fprintf(stderr, "systole-bench-fluid: --linear must be fieldsplit or direct, --linear-p1 "
                         "ilu, fieldsplit or direct, --element p1p1 or taylor-hood, --sizes between 0.01 and 1\n");
    return false;
  }
  return true;
}

void requireOpenFoam() {
  if (std::system("command -v pimpleFoam > /dev/null 2>&1") == 0) return;
  std::cout << "installing the Debian package openfoam (pimpleFoam) ...\n";
  if (std::system("DEBIAN_FRONTEND=noninteractive apt-get install -y openfoam > /dev/null") != 0)
    throw Error("could not install openfoam: run `apt-get install openfoam` as root");
}

// One pipe mesh per size, each with pimpleFoam's figures unless `oursOnly`.
std::vector<PipeMesh> pipeMeshes(const Options& o, const PipeCase& pipe) {
  const std::string root = std::filesystem::path(o.csv).parent_path().string() + "/fluid";
  std::vector<PipeMesh> meshes;
  for (const double size : o.sizes) {
    std::ostringstream label;
    label << "pipe-h" << size;
    const std::string name = label.str(), dir = root + "/" + name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    meshes.push_back({name, pipeMesh(size, dir + "/pipe.msh")});
    if (!o.oursOnly) runOpenFoam(meshes.back(), pipe, dir);
  }
  return meshes;
}

std::vector<Result> runAll(const Options& o, const std::vector<PipeMesh>& meshes, const PipeCase& pipe) {
  // Smallest system first (see the memory note at the top).
  const std::vector<Discretization> methods{
      {"-p1p1", FlowElement::StabilizedP1, Linearization::SemiImplicit, linearKind(o.linearP1)},
      {"", FlowElement::TaylorHood, Linearization::Newton, linearKind(o.linear)}};
  std::vector<Result> results;
  for (const auto& method : methods)
    if (o.only.empty() || (o.only == "p1p1") == (method.element == FlowElement::StabilizedP1))
      for (const auto& mesh : meshes) results.push_back(runOurs(mesh, method, pipe, o.petscOptions));
  return results;
}

void writeTable(const std::string& csv, const std::vector<Result>& results) {
  std::ofstream out(csv);
  out << "case,ours_s,peer_s,ratio,ours_mib,peer_mib\n";
  std::printf("%-16s %8s %10s %12s %12s %8s %10s %10s\n", "case", "tets", "unknowns",
              "ours s/step", "peer s/step", "ratio", "ours MiB", "peer MiB");
  for (const auto& r : results) {
    out << r.name << "," << r.oursSeconds << "," << r.peerSeconds << ","
        << r.oursSeconds / r.peerSeconds << "," << r.oursMib << "," << r.peerMib << "\n";
    char memory[32];
    std::snprintf(memory, sizeof memory, "%s%.1f", r.memoryBound ? "<=" : "", r.oursMib);
    std::printf("%-16s %8d %10d %12.4f %12.4f %8.2f %10s %10.1f\n", r.name.c_str(), r.cells,
                r.unknowns, r.oursSeconds, r.peerSeconds, r.oursSeconds / r.peerSeconds, memory,
                r.peerMib);
  }
}

// Our iterations, and where our step's wall time goes (per step, ms): assembly, matrix to PETSc,
// preconditioner setup, Krylov iterations, the rest of the step.
void printBreakdown(const std::vector<Result>& results, int steps) {
  for (const auto& r : results)
    std::printf("%s: ours %.2f nonlinear iterations and %.1f Krylov iterations per step (%d in "
                "the first)\n",
                r.name.c_str(), double(r.nonlinear) / (steps - 1),
                double(r.krylov) / (steps - 1), r.firstKrylov);
  for (const auto& r : results) {
    const double n = steps - 1, ms = 1000.0 / n;
    std::printf("%s: per step %.1f ms wall = assembly %.1f + matrix %.1f + preconditioner %.1f "
                "+ krylov %.1f + other %.1f\n",
                r.name.c_str(), r.wall * ms, r.assembly * ms, r.matrix * ms,
                r.preconditioner * ms, r.solve * ms,
                (r.wall - r.assembly - r.matrix - r.preconditioner - r.solve) * ms);
  }
}

} // namespace

int main(int argc, char** argv) {
  Options options;
  if (!parseArguments(argc, argv, options)) return 2;
  try {
    requireOpenFoam();
    PipeCase pipe;
    pipe.tolerance = 1e-6;
    pipe.steps = options.steps;
    const std::vector<PipeMesh> meshes = pipeMeshes(options, pipe);
    const std::vector<Result> results = runAll(options, meshes, pipe);
    writeTable(options.csv, results);
    printBreakdown(results, pipe.steps);
    std::printf("wrote %s\n", options.csv.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "systole-bench-fluid: %s\n", e.what());
    return 1;
  }
}
