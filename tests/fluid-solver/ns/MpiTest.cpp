// systole-fluid --standalone on 1 rank and under mpirun on 2 ranks (cells partitioned, the
// residual summed over the ranks, the Jacobian summed into a distributed PETSc matrix and
// factored by MUMPS): a moving-wall channel with a windkessel outlet must give the same
// watch-point velocity and pressure at every step to the solver tolerance. Newton stops at a
// relative update of 1e-10 and the two runs differ only in summation order, so 1e-8 relative
// (of each column's largest value) leaves a wide margin; a wrong partition (a cell assembled
// twice or not at all) moves them by O(1). The second case does the same on a coarse 3D pipe
// with the 3D default linear solver, the field split (pressure block found by its zero diagonal
// over ranks), to 1e-7 of the axial velocity and pressure. The third runs the channel with the
// stabilized P1–P1 element (semi-implicit steps, one MUMPS solve each) to the same 1e-8.
#include "tests/support/Csv.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kBin = SYSTOLE_BIN_DIR "/systole-fluid";

// `extra`: further settings lines (indented by 6), e.g. the element.
std::string writeScene(const std::filesystem::path& dir, const std::string& extra = "") {
  std::filesystem::create_directories(dir);
  std::ostringstream s;
  s << "scene: fluid-mpi\ntime: {window: 0.005, end: 0.02}\n"
    << "participants:\n  Fluid:\n    solver: systole-fluid\n    model: navier-stokes\n"
    << "    mesh: Fluid-Wall\n    settings:\n"
    << "      mesh: " << SYSTOLE_SOURCE_DIR << "/meshes/fluid/channel.geo\n"
    << "      density: 1060\n      viscosity: 0.0035\n      time-step: 0.005\n"
    << "      linear-solver: direct\n" << extra
    << "      boundaries:\n"
    << "        inlet: {type: velocity-inlet, peak: 0.3, time: {type: ramp, duration: 0.01}}\n"
    << "        outlet: {type: windkessel, resistance: 1.0e4, distal-resistance: 1.0e5, "
       "compliance: 1.0e-5}\n"
    << "        top: {type: wall}\n        bottom: {type: wall}\n"
    << "      mesh-motion: {method: harmonic}\n"
    << "      wall-motion: {group: top, amplitude: 2.0e-4, period: 0.04}\n"
    << "      output: {dir: " << dir.string() << ", every: 0, watch: {mid: [0.05, 0.005, 0], "
       "out: [0.1, 0.004, 0]}}\n";
  const auto path = dir / "scene.yaml";
  std::ofstream(path) << s.str();
  return path.string();
}

// A coarse pipe (R = 0.5, L = 2 along z, tetrahedra of 0.25), one step, with the default 3D
// linear solver, the field split (FGMRES + Schur complement, hypre), to linear tolerance 1e-10.
std::string writePipeScene(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "pipe.geo")
      << "SetFactory(\"OpenCASCADE\");\nCylinder(1) = {0, 0, 0, 0, 0, 2, 0.5};\n"
      << "Physical Surface(\"wall\") = {1};\nPhysical Surface(\"outlet\") = {2};\n"
      << "Physical Surface(\"inlet\") = {3};\nPhysical Volume(\"fluid\") = {1};\n"
      << "Mesh.MeshSizeMin = 0.25;\nMesh.MeshSizeMax = 0.25;\n";
  std::ostringstream s;
  s << "scene: fluid-mpi-pipe\ntime: {window: 0.01, end: 0.01}\n"
    << "participants:\n  Fluid:\n    solver: systole-fluid\n    model: navier-stokes\n"
    << "    mesh: Fluid-Wall\n    settings:\n"
    << "      mesh: " << (dir / "pipe.geo").string() << "\n"
    << "      density: 1\n      viscosity: 0.01\n      time-step: 0.01\n"
    << "      linear-tolerance: 1.0e-10\n"
    << "      boundaries:\n"
    << "        inlet: {type: velocity-inlet, peak: 1.0, time: {type: ramp, duration: 0.01}}\n"
    << "        outlet: {type: traction-free}\n        wall: {type: wall}\n"
    << "      output: {dir: " << dir.string() << ", every: 0, watch: {mid: [0, 0.1, 1.0]}}\n";
  const auto path = dir / "scene.yaml";
  std::ofstream(path) << s.str();
  return path.string();
}

// The moving-wall channel on 1 and 2 ranks: watch points equal to 1e-8 of each column's scale.
void channelOnOneAndTwoRanks(const std::string& name, const std::string& extra) {
  const auto base = std::filesystem::temp_directory_path() /
                    ("systole-fluid-mpi-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(base);
  const std::string one = writeScene(base / "one", extra), two = writeScene(base / "two", extra);
  const std::string env = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ";
  REQUIRE(std::system(("timeout 60 " + kBin + " --standalone " + one + " > " +
                       (base / "one.log").string() + " 2>&1").c_str()) == 0);
  REQUIRE(std::system((env + "timeout 60 mpirun -np 2 --oversubscribe " + kBin + " --standalone " +
                       two + " > " + (base / "two.log").string() + " 2>&1").c_str()) == 0);
  CHECK(systole::test::readText((base / "one.log").string()).find("on 1 MPI rank(s)") != std::string::npos);
  CHECK(systole::test::readText((base / "two.log").string()).find("on 2 MPI rank(s)") != std::string::npos);
  for (const std::string point : {"mid", "out"}) {
    const auto a = systole::test::readCsvRows(base / "one" / ("watch-" + point + ".csv")).rows;
    const auto b = systole::test::readCsvRows(base / "two" / ("watch-" + point + ".csv")).rows;
    REQUIRE(a.size() == 5); // t = 0 and four steps
    REQUIRE(b.size() == a.size());
    for (std::size_t column = 1; column < a.front().size(); ++column) {
      double scale = 0.0;
      for (const auto& row : a) scale = std::max(scale, std::abs(row[column]));
      REQUIRE(scale > 0.0);
      for (std::size_t r = 0; r < a.size(); ++r) {
        INFO("watch " << point << ", row " << r << ", column " << column);
        REQUIRE(b[r].size() == a[r].size());
        CHECK(std::abs(b[r][column] - a[r][column]) <= 1e-8 * scale);
      }
    }
  }
  std::filesystem::remove_all(base);
}

} // namespace

TEST_CASE("systole-fluid --standalone gives the same flow on 1 and 2 MPI ranks") {
  channelOnOneAndTwoRanks("th", "");
}

TEST_CASE("systole-fluid --standalone: the P1-P1 element gives the same flow on 1 and 2 MPI ranks") {
  channelOnOneAndTwoRanks("p1p1", "      element: p1p1\n");
}

TEST_CASE("systole-fluid --standalone: a 3D pipe with the field-split solver on 1 and 2 MPI ranks") {
  const auto base = std::filesystem::temp_directory_path() /
                    ("systole-fluid-mpi-pipe-" + std::to_string(getpid()));
  std::filesystem::remove_all(base);
  const std::string one = writePipeScene(base / "one"), two = writePipeScene(base / "two");
  const std::string env = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ";
  REQUIRE(std::system(("timeout 60 " + kBin + " --standalone " + one + " > " +
                       (base / "one.log").string() + " 2>&1").c_str()) == 0);
  REQUIRE(std::system((env + "timeout 60 mpirun -np 2 --oversubscribe " + kBin + " --standalone " +
                       two + " > " + (base / "two.log").string() + " 2>&1").c_str()) == 0);
  CHECK(systole::test::readText((base / "two.log").string()).find("on 2 MPI rank(s)") != std::string::npos);
  const auto a = systole::test::readCsvRows(base / "one" / "watch-mid.csv").rows;
  const auto b = systole::test::readCsvRows(base / "two" / "watch-mid.csv").rows;
  REQUIRE(a.size() == 2); // t = 0 and the step
  REQUIRE(b.size() == a.size());
  // Krylov solves to 1e-10 and Newton to 1e-10: the axial velocity and the pressure agree to 1e-7
  // of their largest value (the transverse components are roundoff-sized and not compared).
  for (std::size_t column : {3u, 4u}) {
    double scale = 0.0;
    for (const auto& row : a) scale = std::max(scale, std::abs(row[column]));
    REQUIRE(scale > 0.0);
    for (std::size_t r = 0; r < a.size(); ++r) {
      INFO("row " << r << ", column " << column);
      CHECK(std::abs(b[r][column] - a[r][column]) <= 1e-7 * scale);
    }
  }
  std::filesystem::remove_all(base);
}
