// configs/solid-csm2.yaml standalone on 1 rank and under mpirun on 2 ranks (cells partitioned,
// PETSc + MUMPS over both). The tip displacement must agree to the solver tolerance: Newton
// stops at relative increment 1e-10, so 1e-8 relative leaves a wide margin for the different
// summation order; and both must be within 1 % of Turek & Hron's CSM2 (uy = -1.690e-2 m).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

std::pair<double, double> lastTip(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::istringstream row(last);
  double t = 0, ux = 0, uy = 0;
  char comma;
  row >> t >> comma >> ux >> comma >> uy;
  return {ux, uy};
}

} // namespace

TEST_CASE("CSM2 standalone gives the same tip displacement on 1 and 2 MPI ranks") {
  const std::filesystem::path root = SYSTOLE_SOURCE_DIR;
  const auto out1 = std::filesystem::temp_directory_path() / "systole-csm2-1rank";
  const auto out2 = std::filesystem::temp_directory_path() / "systole-csm2-2ranks";
  std::filesystem::remove_all(out1);
  std::filesystem::remove_all(out2);
  const std::string exe = SYSTOLE_BIN_DIR "/systole-solid --standalone configs/solid-csm2.yaml";
  const std::string one = "cd " + root.string() + " && timeout 100 " + exe + " --output " +
                          out1.string() + " > /dev/null 2>&1";
  const std::string two = "cd " + root.string() +
                          " && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 timeout 100 "
                          "mpirun -np 2 --oversubscribe " + exe + " --output " + out2.string() +
                          " > /dev/null 2>&1";
  REQUIRE(std::system(one.c_str()) == 0);
  REQUIRE(std::system(two.c_str()) == 0);
  const auto [ux1, uy1] = lastTip(out1 / "watch-A.csv");
  const auto [ux2, uy2] = lastTip(out2 / "watch-A.csv");
  CHECK(ux2 == Approx(ux1).epsilon(1e-8));
  CHECK(uy2 == Approx(uy1).epsilon(1e-8));
  CHECK(uy1 == Approx(-1.690e-2).epsilon(0.01));
  std::filesystem::remove_all(out1);
  std::filesystem::remove_all(out2);
}
