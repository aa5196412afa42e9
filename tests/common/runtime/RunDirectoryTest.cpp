// The run directory (common/runtime/RunDirectory.hpp): $SYSTOLE_OUTPUT_DIR over output.dir, the
// .systole/ files, and a participant's own output directory moving with the run.
#include "common/runtime/RunDirectory.hpp"
#include "common/yaml/Settings.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

using systole::runtime::RunDirectory;

namespace {
// Sets $SYSTOLE_OUTPUT_DIR for one test (or clears it) and restores the outer value after.
struct OutputDirEnvironment {
  std::string saved;
  bool had = false;
  explicit OutputDirEnvironment(const char* value) {
    if (const char* outer = std::getenv("SYSTOLE_OUTPUT_DIR")) had = true, saved = outer;
    if (value) ::setenv("SYSTOLE_OUTPUT_DIR", value, 1);
    else ::unsetenv("SYSTOLE_OUTPUT_DIR");
  }
  ~OutputDirEnvironment() {
    if (had) ::setenv("SYSTOLE_OUTPUT_DIR", saved.c_str(), 1);
    else ::unsetenv("SYSTOLE_OUTPUT_DIR");
  }
};
} // namespace

TEST_CASE("run directory: the scene's output.dir, its default and the .systole files", "[common][runtime]") {
  const OutputDirEnvironment none(nullptr);
  const auto scene = systole::yaml::Settings::loadString("scene: demo\n", "s.yaml");
  const RunDirectory run = RunDirectory::ofScene(scene);
  CHECK(run.path() == "out/demo");
  CHECK_FALSE(run.overridden());
  CHECK(run.addressFile() == "out/demo/.systole/coupler");
  CHECK(run.internalDirectory() == "out/demo/.systole");
  CHECK(std::filesystem::path(run.tokenFile()).is_absolute());
  CHECK(run.tokenFile() == (std::filesystem::current_path() / "out/demo/.systole/token").string());
  CHECK(run.socketFile() == (std::filesystem::current_path() / "out/demo/.systole/coupler.sock").string());
  CHECK(run.ompiServerUriFile() == "out/demo/.systole/ompi-server.uri");
  CHECK(run.ompiServerLogFile() == "out/demo/.systole/ompi-server.log");
  CHECK(run.mpiConnectLockFile() == "out/demo/.systole/mpi-connect.lock");
  CHECK(RunDirectory::ofScene(systole::yaml::Settings::loadString("output: {dir: r}\n", "s.yaml")).path() == "r");
  CHECK(RunDirectory::ofScene(systole::yaml::Settings::loadString("{}\n", "s.yaml")).path() == "out");
  CHECK(run.participantDirectory("out/demo/fluid", "Fluid") == "out/demo/fluid");
}

TEST_CASE("run directory: $SYSTOLE_OUTPUT_DIR moves the run and every participant's output",
          "[common][runtime]") {
  const OutputDirEnvironment moved("/tmp/runs/7");
  const RunDirectory run("out/fsi");
  CHECK(run.path() == "/tmp/runs/7");
  CHECK(run.overridden());
  CHECK(run.addressFile() == "/tmp/runs/7/.systole/coupler");
  CHECK(run.tokenFile() == "/tmp/runs/7/.systole/token");
  // Under the scene's output.dir: moves with it; the scene's dir itself: the run directory.
  CHECK(run.participantDirectory("out/fsi/fluid", "Fluid") == "/tmp/runs/7/fluid");
  CHECK(run.participantDirectory("./out/fsi/solid", "Solid") == "/tmp/runs/7/solid");
  CHECK(run.participantDirectory("out/fsi", "Solid") == "/tmp/runs/7");
  // Anywhere else: the participant's own directory in the run directory.
  CHECK(run.participantDirectory("out/elsewhere", "Solid") == "/tmp/runs/7/Solid");
  CHECK(run.participantDirectory("/abs/fluid", "Fluid") == "/tmp/runs/7/Fluid");
}
