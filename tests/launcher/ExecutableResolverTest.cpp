#include "ExecutableResolver.hpp"
#include "tests/launcher/TestSupport.hpp"
#include "common/Error.hpp"

#include <catch2/catch.hpp>
#include <unistd.h>

using namespace systole::launcher;
using systole::launcher::test::TempDir;
using systole::launcher::test::writeFile;
using systole::launcher::test::writeScript;

TEST_CASE("ExecutableResolver prefers the launcher's own directory over PATH", "[launcher][ExecutableResolver]") {
  TempDir own, onPath;
  std::string mine = writeScript(own.file("solver"), "exit 0\n");
  writeScript(onPath.file("solver"), "exit 0\n");
  ExecutableResolver resolver(own.path().string(), "/nonexistent:" + onPath.path().string());
  CHECK(resolver.find("solver") == mine);
}

TEST_CASE("ExecutableResolver searches PATH for bare names", "[launcher][ExecutableResolver]") {
  TempDir own, first, second;
  writeFile(first.file("tool"), "not executable\n"); // skipped: no x bit
  std::string wanted = writeScript(second.file("tool"), "exit 0\n");
  ExecutableResolver resolver(own.path().string(), first.path().string() + ":" + second.path().string());
  CHECK(resolver.find("tool") == wanted);
  CHECK(ExecutableResolver("", "/bin:/usr/bin").find("sh").has_value());
  CHECK_FALSE(ExecutableResolver("", "/nonexistent").find("sh").has_value());
}

TEST_CASE("ExecutableResolver takes names with a slash as paths", "[launcher][ExecutableResolver]") {
  TempDir dir, own;
  std::string script = writeScript(dir.file("run.sh"), "exit 0\n");
  writeScript(own.file("run.sh"), "exit 0\n");
  ExecutableResolver resolver(own.path().string(), "");
  CHECK(resolver.find(script) == script);
  // Relative paths are relative to the working directory, never to the own directory.
  char* cwd = ::getcwd(nullptr, 0);
  REQUIRE(::chdir(dir.path().c_str()) == 0);
  auto found = resolver.find("./run.sh");
  REQUIRE(::chdir(cwd) == 0);
  std::free(cwd);
  CHECK(found == script);
  CHECK_FALSE(resolver.find(dir.path().string()).has_value()); // a directory is not an executable
}

TEST_CASE("ExecutableResolver names the participant and the solver when it finds nothing", "[launcher][ExecutableResolver]") {
  TempDir own;
  ExecutableResolver resolver(own.path().string(), "/nonexistent");
  try {
    resolver.resolve("systole-nope", "participant 'Fluid'");
    FAIL("resolve() should have thrown");
  } catch (const systole::ConfigError& e) {
    std::string message = e.what();
    CHECK(message.find("participant 'Fluid'") == 0);
    CHECK(message.find("solver 'systole-nope' not found") != std::string::npos);
    CHECK(message.find(own.path().string()) != std::string::npos);
    CHECK(message.find("PATH") != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);
  }
  CHECK_THROWS_WITH(resolver.resolve("", "participant 'Solid'"), Catch::Contains("participant 'Solid': solver is empty"));
  CHECK_THROWS_WITH(resolver.resolve("/no/such/file", "participant 'Solid'"),
                    Catch::Equals("participant 'Solid': solver '/no/such/file' does not exist"));
  CHECK_THROWS_WITH(resolver.resolve(own.path().string(), "the coupler", "executable"),
                    Catch::Contains("the coupler: executable '") && Catch::Contains("is not an executable file"));
}
