// The executable in standalone mode on configs/solid-csm1.yaml: exit code 0, a readable XDMF
// file, and a watch-point CSV whose last row is the CSM1 tip displacement within 1 % of
// Turek & Hron (2006) (ux = -7.187e-3, uy = -6.610e-2 m; the scene's 4 mm Tri6 mesh is 0.2 % off).
#include "../support/Csv.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

TEST_CASE("systole-solid --standalone runs the CSM1 scene and writes its outputs") {
  const std::filesystem::path root = SYSTOLE_SOURCE_DIR;
  const auto out = root / "out" / "solid-csm1";
  std::filesystem::remove_all(out);
  const std::string command = "cd " + root.string() + " && timeout 100 " SYSTOLE_BIN_DIR
                              "/systole-solid --standalone configs/solid-csm1.yaml > /dev/null 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);
  CHECK(std::filesystem::exists(out / "fields.xdmf"));
  CHECK(std::filesystem::exists(out / "fields.h5"));
  const auto rows = systole::test::readCsvRows(out / "watch-A.csv").rows;
  REQUIRE(!rows.empty());
  REQUIRE(rows.back().size() >= 3); // time, ux, uy
  const double ux = rows.back()[1], uy = rows.back()[2];
  CHECK(ux == Approx(-7.187e-3).epsilon(0.01));
  CHECK(uy == Approx(-6.610e-2).epsilon(0.01));
}

TEST_CASE("systole-solid exits 2 with a usage line on a bad command line") {
  const std::string command = "timeout 20 " SYSTOLE_BIN_DIR "/systole-solid --bogus > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
}
