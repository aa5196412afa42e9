// solid-fe standalone on 1 rank and under mpirun on 2 ranks (cells partitioned, PETSc + MUMPS
// over both): the tip displacement must agree to the solver tolerance. Newton stops at relative
// increment 1e-10, so 1e-8 relative leaves a wide margin for the different summation order.
//  - configs/solid-csm2.yaml (static): also within 1 % of Turek & Hron's CSM2 (uy = -1.690e-2 m);
//  - CSM3 for 20 Newmark steps (dynamic): the first operator is the mass matrix, whose zero
//    cross-component entries the tangent later fills (the distributed matrix must keep them).
#include "tests/support/Csv.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::pair<double, double> lastTip(const fs::path& csv) {
  const auto rows = systole::test::readCsvRows(csv).rows;
  REQUIRE(!rows.empty());
  REQUIRE(rows.back().size() >= 3); // time, ux, uy
  return {rows.back()[1], rows.back()[2]};
}

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("systole-solid-mpi-" + name + "-" + std::to_string(getpid()));
}

// Runs `scene` (relative to the source root) on 1 and 2 ranks; returns the two last tip rows.
std::pair<std::pair<double, double>, std::pair<double, double>> runOnOneAndTwo(const std::string& scene,
                                                                               const std::string& name) {
  const fs::path root = SYSTOLE_SOURCE_DIR;
  const auto out1 = scratch(name + "-1rank"), out2 = scratch(name + "-2ranks");
  fs::remove_all(out1);
  fs::remove_all(out2);
  const std::string exe = SYSTOLE_BIN_DIR "/systole-solid --standalone " + scene;
  const std::string one = "cd " + root.string() + " && timeout 100 " + exe + " --output " +
                          out1.string() + " > /dev/null 2>&1";
  const std::string two = "cd " + root.string() +
                          " && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 timeout 100 "
                          "mpirun -np 2 --oversubscribe " + exe + " --output " + out2.string() +
                          " > /dev/null 2>&1";
  REQUIRE(std::system(one.c_str()) == 0);
  REQUIRE(std::system(two.c_str()) == 0);
  auto result = std::make_pair(lastTip(out1 / "watch-A.csv"), lastTip(out2 / "watch-A.csv"));
  fs::remove_all(out1);
  fs::remove_all(out2);
  return result;
}

} // namespace

TEST_CASE("CSM2 standalone gives the same tip displacement on 1 and 2 MPI ranks") {
  const auto [tip1, tip2] = runOnOneAndTwo("configs/solid-csm2.yaml", "csm2");
  CHECK(tip2.first == Approx(tip1.first).epsilon(1e-8));
  CHECK(tip2.second == Approx(tip1.second).epsilon(1e-8));
  CHECK(tip1.second == Approx(-1.690e-2).epsilon(0.01));
}

TEST_CASE("CSM3 dynamic steps give the same tip displacement on 1 and 2 MPI ranks") {
  // configs/solid-csm3.yaml on a coarser mesh, 20 steps, MUMPS (works on both rank counts).
  const auto dir = scratch("csm3-scene");
  fs::create_directories(dir);
  const fs::path root = SYSTOLE_SOURCE_DIR;
  const auto scene = dir / "csm3.yaml";
  std::ofstream(scene)
      << "scene: solid-csm3-mpi\ntime: {window: 0.005, end: 0.1}\nparticipants:\n  Solid:\n"
         "    solver: systole-solid\n    model: solid-fe\n    mesh: Solid-Interface\n    settings:\n"
         "      mesh: {file: " << (root / "meshes/solid/turek-hron-csm.geo").string() << ", order: 2, size: 0.01}\n"
         "      material: {law: saint-venant-kirchhoff, young-modulus: 1.4e6, poisson: 0.4, density: 1000}\n"
         "      boundary: [{group: clamp, type: fixed}]\n      loads: {gravity: [0, -2]}\n"
         "      time: {scheme: newmark}\n"
         "      newton: {residual-tolerance: 1.0e-10, increment-tolerance: 1.0e-10}\n"
         "      linear-solver: {type: petsc, petsc-options: \"-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps\"}\n"
         "      output: {every: 0, watch: [{name: A, point: [0.6, 0.2, 0]}]}\n";
  const auto [tip1, tip2] = runOnOneAndTwo(scene.string(), "csm3");
  fs::remove_all(dir);
  CHECK(tip1.second < -1e-4); // it has moved (a 20-step swing under gravity)
  CHECK(tip2.first == Approx(tip1.first).epsilon(1e-8));
  CHECK(tip2.second == Approx(tip1.second).epsilon(1e-8));
}
