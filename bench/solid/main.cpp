// systole-bench-solid: solid-fe against CalculiX on the same mesh (issue 6).
//
//   scripts/bench solid [--radial N --hoop N --axial N] [--solvers cholmod,umfpack,hypre,mumps,...]
//
// A quarter of a thick tube wall (a = 1, b = 1.5, L = 2; E = 2.1e5, ν = 0.3) of structured Hex8
// cells, 2×2×2 Gauss points in both codes (CalculiX C3D8 = full integration, no incompatible
// modes), under a follower internal pressure giving ≈ 1 % hoop strain; symmetry planes x = 0,
// y = 0 and both ends held axially (uz = 0: plane strain, so Lamé applies). St Venant–Kirchhoff
// in solid-fe ≡ CalculiX *ELASTIC with NLGEOM. Both are static with the same fixed load
// increments. Both run as child processes, one thread each (OMP/BLAS/CCX_NPROC = 1), and are
// measured alike: wall time and ru_maxrss from wait4. Prints the table and writes --csv with
// case,ours_s,peer_s,ratio,ours_mib,peer_mib (one row per solid-fe linear solver; peer = ccx).
#include "bench/solid/ChildProcess.hpp"
#include "bench/solid/TubeMesh.hpp"
#include "common/fem/GmshSession.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using systole::bench::ChildResult;
using systole::bench::TubeCase;

namespace {

struct Run {
  std::string name;
  ChildResult child;
  int iterations = 0;
  double radial = 0; ///< ux at the watch node
};

struct LinearSolverChoice {
  std::string name, type, options;
  std::string newton; ///< extra newton settings ("" = solid-fe defaults, 1e-8)
};

// solid-fe's tangent includes the follower-pressure load stiffness: its symmetric part with
// CHOLMOD/CG (exact here: uniform pressure, the bore's edges on symmetry planes), all of it with
// UMFPACK or MUMPS LU ("-full"); "-noload" drops it (Newton then converges linearly).
const std::vector<LinearSolverChoice> allSolvers{
    {"cholmod", "cholmod", "", ""},
    {"umfpack", "umfpack", "", ""},
    {"mumps-full", "petsc", "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps", "{load-stiffness: full}"},
    {"cholmod-noload", "cholmod", "", "{load-stiffness: off}"},
    {"hypre", "petsc", "-ksp_type cg -pc_type hypre -pc_hypre_type boomeramg -ksp_rtol 1e-10", ""},
    {"mumps", "petsc", "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps", ""},
    // CalculiX stops at a residual of 0.5 % of the average force; solid-fe's default 1e-8 costs
    // extra iterations: this row loosens it to 1e-4 (the answer moves by < 1e-5 relative).
    {"cholmod-tol1e-4", "cholmod", "", "{residual-tolerance: 1e-4, increment-tolerance: 1e-4}"}};

// OMP_THREAD_LIMIT: CHOLMOD asks for 4 OpenMP threads in its supernodal loops whatever
// OMP_NUM_THREADS says (num_threads clause); only the limit holds it to one.
const std::vector<std::string> oneThread{"OMP_NUM_THREADS=1", "OMP_THREAD_LIMIT=1", "OPENBLAS_NUM_THREADS=1",
                                         "CCX_NPROC_EQUATION_SOLVER=1", "CCX_NPROC_STIFFNESS=1",
                                         "CCX_NPROC_RESULTS=1", "NUMBER_OF_CPUS=1"};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": missing");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void ensureCalculix() {
  if (std::system("command -v ccx >/dev/null 2>&1") == 0) return;
  std::cerr << "systole-bench-solid: CalculiX (ccx) is missing; installing the Debian package "
               "calculix-ccx with apt-get (needs root; or run: apt-get install calculix-ccx)\n";
  if (std::system("apt-get install -y calculix-ccx >/dev/null") != 0 ||
      std::system("command -v ccx >/dev/null 2>&1") != 0)
    throw std::runtime_error("could not install calculix-ccx; install it and rerun");
}

void writeScene(const TubeCase& c, const LinearSolverChoice& solver, const fs::path& dir) {
  std::ofstream y(dir / ("solid-" + solver.name + ".yaml"));
  y.precision(17);
  y << "scene: bench-solid\nparticipants:\n  Solid:\n    solver: systole-solid\n    model: solid-fe\n"
    << "    mesh: Solid-Wall\n    settings:\n      mesh: {file: tube.msh}\n"
    << "      material: {law: saint-venant-kirchhoff, young-modulus: " << c.youngModulus
    << ", poisson: " << c.poisson << ", density: 0}\n"
    << "      boundary:\n";
  for (const char* g : {"symx", "symy", "end0", "end1"}) y << "        - {group: " << g << ", type: symmetry}\n";
  y << "      loads: {surface: [{group: inner, type: pressure, value: " << c.pressure << ", follower: true}]}\n"
    << "      time: {scheme: static}\n      static: {load-steps: " << c.loadSteps << "}\n";
  if (!solver.newton.empty()) y << "      newton: " << solver.newton << "\n";
  y
    << "      linear-solver: {type: " << solver.type;
  if (!solver.options.empty()) y << ", petsc-options: \"" << solver.options << "\"";
  y << "}\n      output: {dir: out-" << solver.name << ", every: 0, watch: [{name: A, point: ["
    << c.watchX() << ", 0, " << c.watchZ() << "]}]}\n";
}

Run runOurs(const TubeCase& c, const LinearSolverChoice& solver, const fs::path& dir, const fs::path& exe) {
  writeScene(c, solver, dir);
  Run r{"solid-fe " + solver.name, {}, 0, 0};
  const std::string log = (dir / ("solid-" + solver.name + ".log")).string();
  r.child = systole::bench::runChild({exe.string(), "--standalone", "solid-" + solver.name + ".yaml"},
                                     dir.string(), log, oneThread);
  if (r.child.exitCode != 0) throw std::runtime_error("systole-solid failed, see " + log);
  std::smatch m;
  const std::string text = slurp(log);
  if (std::regex_search(text, m, std::regex("static solution: (\\d+) Newton iterations")))
    r.iterations = std::stoi(m[1]);
  // Last line of the watch-point CSV: time,ux,uy,uz.
  std::istringstream csv(slurp(dir / ("out-" + solver.name) / "watch-A.csv"));
  std::string line, last;
  while (std::getline(csv, line)) if (!line.empty()) last = line;
  r.radial = std::stod(last.substr(last.find(',') + 1));
  return r;
}

Run runCalculix(const fs::path& dir, int watchNode) {
  Run r{"CalculiX", {}, 0, 0};
  const std::string log = (dir / "ccx.log").string();
  r.child = systole::bench::runChild({"ccx", "-i", "tube"}, dir.string(), log, oneThread);
  if (r.child.exitCode != 0) throw std::runtime_error("ccx failed, see " + log);
  // tube.sta: STEP INC ATT ITRS TOT-TIME STEP-TIME INC-TIME per converged increment.
  std::istringstream sta(slurp(dir / "tube.sta"));
  for (std::string line; std::getline(sta, line);) {
    std::istringstream fields(line);
    int step, inc, att, itrs;
    if (fields >> step >> inc >> att >> itrs) r.iterations += itrs;
  }
  // tube.dat: "<node> ux uy uz" lines under the displacement header; the last one is at t = 1.
  std::istringstream dat(slurp(dir / "tube.dat"));
  for (std::string line; std::getline(dat, line);) {
    std::istringstream fields(line);
    long node;
    double ux;
    if (fields >> node >> ux && node == watchNode) r.radial = ux;
  }
  return r;
}

int parseInt(int argc, char** argv, int& i) {
  if (i + 1 >= argc) throw std::invalid_argument(std::string(argv[i]) + " needs a value");
  return std::stoi(argv[++i]);
}

// Fills the case and the options from the command line; throws std::invalid_argument.
void parseArguments(int argc, char** argv, TubeCase& c, std::string& csvPath,
                    std::vector<LinearSolverChoice>& solvers) {
  std::string solverList = "cholmod,umfpack,hypre,mumps,cholmod-tol1e-4";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--csv" && i + 1 < argc) csvPath = argv[++i];
    else if (arg == "--radial") c.radialCells = parseInt(argc, argv, i);
    else if (arg == "--hoop") c.hoopCells = parseInt(argc, argv, i);
    else if (arg == "--axial") c.axialCells = parseInt(argc, argv, i);
    else if (arg == "--solvers" && i + 1 < argc) solverList = argv[++i];
    else throw std::invalid_argument("unknown argument '" + arg +
                                     "'; usage: systole-bench-solid [--csv PATH] [--radial N] "
                                     "[--hoop N] [--axial N] [--solvers cholmod,umfpack,mumps-full,cholmod-noload,hypre,mumps,cholmod-tol1e-4]");
  }
  for (const auto& s : allSolvers)
    if (("," + solverList + ",").find("," + s.name + ",") != std::string::npos) solvers.push_back(s);
  if (solvers.empty()) throw std::invalid_argument("--solvers: choose from cholmod,umfpack,mumps-full,cholmod-noload,hypre,mumps,cholmod-tol1e-4");
}

void printRow(const Run& r, const Run& peer, double lame) {
  std::printf("%-26s %6d %9.2f %9.2f %10.3f %9.1f %14.7e %+9.3f%% %+10.2e\n", r.name.c_str(),
              r.iterations, r.child.seconds, r.child.cpuSeconds, r.child.seconds / std::max(1, r.iterations),
              r.child.peakMiB, r.radial, 100 * (r.radial / lame - 1), r.radial / peer.radial - 1);
  std::fflush(stdout);
}

// CalculiX, then solid-fe with each linear solver; rows are printed and the CSV written as each
// run ends: a long run leaves partial results.
void runAll(const TubeCase& c, const std::vector<LinearSolverChoice>& solvers, const fs::path& dir,
            const fs::path& exe, const systole::bench::TubeFiles& files, const std::string& csvPath) {
  const int dofs = 3 * files.nodes;
  std::ofstream csv(csvPath);
  if (!csv) throw std::runtime_error(csvPath + ": cannot create");
  csv << "case,ours_s,peer_s,ratio,ours_mib,peer_mib" << std::endl;
  const double lame = c.lameInnerDisplacement();
  std::printf("Lame (linear, plane strain) u_r(a) = %.7e m\n", lame);
  std::printf("\n%-26s %6s %9s %9s %10s %9s %14s %10s %10s\n", "code", "iters", "total_s", "cpu_s",
              "s/iter", "peak_MiB", "u_r(a) [m]", "vs Lame", "vs ccx");
  std::fflush(stdout);
  const Run peer = runCalculix(dir, files.watchNode);
  printRow(peer, peer, lame);
  for (const auto& s : solvers) {
    const Run r = runOurs(c, s, dir, exe);
    printRow(r, peer, lame);
    csv << "tube-hex8-" << dofs << "dof-" << s.name << "," << r.child.seconds << "," << peer.child.seconds
        << "," << r.child.seconds / peer.child.seconds << "," << r.child.peakMiB << "," << peer.child.peakMiB
        << std::endl;
  }
}

} // namespace

int main(int argc, char** argv) {
  try {
    TubeCase c;
    std::string csvPath = "out/bench/solid.csv";
    std::vector<LinearSolverChoice> solvers;
    parseArguments(argc, argv, c, csvPath, solvers);
    ensureCalculix();
    const fs::path exe = fs::canonical("/proc/self/exe").parent_path() / "systole-solid";
    if (!fs::exists(exe)) throw std::runtime_error(exe.string() + " missing: build target systole-solid");
    const fs::path dir = fs::absolute(fs::path(csvPath).parent_path() / "solid-work");
    fs::create_directories(dir);

    systole::fem::ensureGmsh();
    const auto files = systole::bench::writeTubeMeshes(c, (dir / "tube.msh").string(), (dir / "tube.inp").string());
    std::printf("solid benchmark: quarter tube a=%g b=%g L=%g, %d Hex8 cells, %d nodes, %d DOF; "
                "p=%g, %d fixed load increments, NLGEOM, one thread each\n",
                c.innerRadius, c.outerRadius, c.length, files.cells, files.nodes, 3 * files.nodes,
                c.pressure, c.loadSteps);
    runAll(c, solvers, dir, exe, files, csvPath);
    std::printf("\ns/iter = wall time / Newton iterations (setup included); ratio = solid-fe / CalculiX wall time; CSV: %s; inputs and logs: %s\n", csvPath.c_str(),
                dir.c_str());
    return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << "systole-bench-solid: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "systole-bench-solid: " << e.what() << "\n";
    return 1;
  } catch (const std::string& e) { // gmsh 4.8 throws std::string
    std::cerr << "systole-bench-solid: gmsh: " << e << "\n";
    return 1;
  }
}
