// systole-bench-fluid: systole's implicit navier-stokes (Taylor–Hood, BDF2, Newton, PETSc
// field-split + hypre) against OpenFOAM's pimpleFoam (PIMPLE, backward Euler = BDF2, GAMG) on the
// same tetrahedral pipe mesh (gmsh, converted by gmshToFoam), the same Δt, viscosity, boundary
// conditions and linear tolerance. Prints time per step and peak memory side by side and writes
// the CSV given by --csv (case,ours_s,peer_s,ratio,ours_mib,peer_mib).
//
//   scripts/bench fluid            (installs the Debian package openfoam when missing)
//   systole-bench-fluid --csv F [--linear fieldsplit|direct]   (our linear solver; default fieldsplit)
//                       [--petsc "OPTIONS"]   (PETSc options added to ours, e.g. -ksp_monitor)
//
// Time per step: CPU seconds on both sides (pimpleFoam's ExecutionTime is its CPU time; ours is
// this process's CPU time around each step), first step excluded.
// Peak memory: ours is this process's maximum resident set after our runs (before any OpenFOAM
// process starts; it includes gmsh and PETSc), the peer's is pimpleFoam's, from wait4().
// The two methods are not the same discretization: Taylor–Hood P2–P1 has ~10× the unknowns of the
// cell-centred finite volumes on the same tetrahedra (and is far more accurate per cell).
#include "OpenFoamCase.hpp"

#include "common/Error.hpp"
#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <gmsh.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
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
};

// Pipe R = 0.5, L = 2 along z; writes `msh` (format 2.2 for gmshToFoam) and returns the mesh.
FluidMesh pipeMesh(double size, const std::string& msh) {
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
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
  gmsh::finalize();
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

Result runCase(const std::string& name, double size, const PipeCase& pipe, const std::string& root,
               LinearSolverKind linearKind, const std::string& petscOptions) {
  Result result;
  result.name = name;
  const std::string dir = root + "/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  FluidMesh mesh = pipeMesh(size, dir + "/pipe.msh");
  result.cells = mesh.cellCount();

  NavierStokesSettings settings;
  settings.scheme = TimeScheme::Bdf2;
  settings.density = 1.0;
  settings.viscosity = pipe.kinematicViscosity;
  settings.nonlinearTolerance = 1e-6;
  settings.linear.kind = linearKind;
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
  {
    NavierStokesSolver solver(std::move(mesh), settings);
    result.unknowns = solver.unknownCount();
    double total = 0;
    for (int n = 0; n < pipe.steps; ++n) {
      const double before = cpuSeconds();
      const StepReport report = solver.step(pipe.dt);
      if (n == 0) continue; // first step excluded, as for the peer
      total += cpuSeconds() - before;
      result.nonlinear += report.nonlinearIterations;
      result.krylov += report.linearIterations;
    }
    result.oursSeconds = total / (pipe.steps - 1);
  }
  result.oursMib = maxRssMib(RUSAGE_SELF);

  writeOpenFoamCase(dir, pipe);
  if (runPeer(dir, "gmshToFoam pipe.msh > log.gmshToFoam 2>&1", nullptr) != 0)
    throw Error("gmshToFoam failed; see " + dir + "/log.gmshToFoam");
  if (runPeer(dir, "exec pimpleFoam > log.pimpleFoam 2>&1", &result.peerMib) != 0)
    throw Error("pimpleFoam failed; see " + dir + "/log.pimpleFoam");
  result.peerSeconds = peerSecondsPerStep(dir + "/log.pimpleFoam");
  return result;
}

} // namespace

int main(int argc, char** argv) {
  std::string csv = "out/bench/fluid.csv";
  // Our linear solver: fieldsplit (FGMRES + Schur/hypre, the 3D default) or direct (MUMPS).
  LinearSolverKind linearKind = LinearSolverKind::FieldSplit;
  std::string petscOptions; // appended to our solver's defaults (e.g. to try preconditioners)
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--csv" && i + 1 < argc) csv = argv[++i];
    else if (std::string(argv[i]) == "--petsc" && i + 1 < argc) petscOptions = argv[++i];
    else if (std::string(argv[i]) == "--linear" && i + 1 < argc) {
      const std::string kind = argv[++i];
      if (kind != "fieldsplit" && kind != "direct") {
        std::fprintf(stderr, "systole-bench-fluid: --linear must be fieldsplit or direct\n");
        return 2;
      }
      linearKind = kind == "direct" ? LinearSolverKind::Direct : LinearSolverKind::FieldSplit;
    }
  try {
    if (std::system("command -v pimpleFoam > /dev/null 2>&1") != 0) {
      std::cout << "installing the Debian package openfoam (pimpleFoam) ...\n";
      if (std::system("DEBIAN_FRONTEND=noninteractive apt-get install -y openfoam > /dev/null") != 0)
        throw Error("could not install openfoam: run `apt-get install openfoam` as root");
    }
    const std::string root = std::filesystem::path(csv).parent_path().string() + "/fluid";
    PipeCase pipe;
    pipe.tolerance = 1e-6;
    // Memory is a process high-water mark: the cases run smallest first, so each figure is that
    // case's (the larger mesh needs more than every smaller one).
    std::vector<Result> results;
    for (const auto& [name, size] : std::vector<std::pair<std::string, double>>{
             {"pipe-h0.2", 0.2}, {"pipe-h0.12", 0.12}})
      results.push_back(runCase(name, size, pipe, root, linearKind, petscOptions));
    std::ofstream out(csv);
    out << "case,ours_s,peer_s,ratio,ours_mib,peer_mib\n";
    std::printf("%-12s %8s %10s %12s %12s %8s %10s %10s\n", "case", "tets", "unknowns",
                "ours s/step", "peer s/step", "ratio", "ours MiB", "peer MiB");
    for (const auto& r : results) {
      out << r.name << "," << r.oursSeconds << "," << r.peerSeconds << ","
          << r.oursSeconds / r.peerSeconds << "," << r.oursMib << "," << r.peerMib << "\n";
      std::printf("%-12s %8d %10d %12.4f %12.4f %8.2f %10.1f %10.1f\n", r.name.c_str(), r.cells,
                  r.unknowns, r.oursSeconds, r.peerSeconds, r.oursSeconds / r.peerSeconds,
                  r.oursMib, r.peerMib);
    }
    for (const auto& r : results)
      std::printf("%s: ours %.2f Newton iterations and %.1f Krylov iterations per step\n",
                  r.name.c_str(), double(r.nonlinear) / (pipe.steps - 1),
                  double(r.krylov) / (pipe.steps - 1));
    std::printf("wrote %s\n", csv.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "systole-bench-fluid: %s\n", e.what());
    return 1;
  }
}
