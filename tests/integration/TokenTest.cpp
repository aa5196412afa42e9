// The run token on a run whose processes are placed on "hosts": they get it as a 0600 file in the
// run directory, never on a command line, where `ps` would show it to every local user. The
// remote command here is `timeout 60 env ... {command}`, which, like ssh, stays alive with its
// command line for the whole run (and bounds it).
#include "tests/integration/support/Processes.hpp"

#include <sys/stat.h>

#include <fstream>
#include <sstream>

using namespace systole::test;

namespace {
std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Command lines of all processes, NULs turned into spaces.
std::string allCommandLines() {
  std::string all;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string line = readFile(entry.path().string() + "/cmdline");
    for (char& c : line)
      if (c == '\0') c = ' ';
    all += line + '\n';
  }
  return all;
}
} // namespace

TEST_CASE("processes placed on hosts get the run token from a 0600 file, never on a command line",
          "[integration]") {
  const std::string out = freshDir("token-hosts-" + std::to_string(::getpid()));
  const std::string scene = out + "/scene.yaml";
  const std::string args = "args: [--scene, '{scene}', --participant, '{participant}', --sleep-ms, '20']";
  std::ofstream(scene)
      << "scene: token-hosts\ntime: {window: 0.1, end: 2.0}\n"
      << "coupler: {listen: tcp://127.0.0.1:0, host: box, "
      << "remote-command: 'timeout 60 env SYSTOLE_TEST_HOST={host} {command}'}\n"
      << "participants:\n"
      << "  DummyCpp: {solver: systole-dummy-cpp, mesh: DummyCpp-Mesh, host: box, " << args << "}\n"
      << "  DummyC: {solver: systole-dummy-c, mesh: DummyC-Mesh, host: box, " << args << "}\n"
      << "coupling:\n  scheme: serial-implicit\n  order: [DummyCpp, DummyC]\n  exchange:\n"
      << "    - {data: Displacement, from: DummyCpp, to: DummyC}\n"
      << "    - {data: Pressure, from: DummyC, to: DummyCpp}\n"
      << "  convergence: [{data: Pressure, relative: 1.0e-10}]\n  max-iterations: 50\n";
  Running run(bin("systole"), {"run", scene}, {{"SYSTOLE_OUTPUT_DIR", out}});

  // The coupler's address file (0600 itself) says which token the run uses.
  const std::string addressFile = out + "/.systole/coupler";
  std::string address, token;
  for (int i = 0; i < 500 && token.empty(); ++i) {
    run.pump(20);
    std::ifstream(addressFile) >> address >> token;
  }
  REQUIRE(token.size() == 32);

  struct stat info {};
  REQUIRE(::stat((out + "/.systole/token").c_str(), &info) == 0);
  CHECK((info.st_mode & 0777) == 0600);
  CHECK(readFile(out + "/.systole/token") == token + "\n");
  // While the run goes on, its remote commands are alive; none shows the token.
  for (int i = 0; i < 10; ++i) {
    const std::string lines = allCommandLines();
    CHECK_THAT(lines, Catch::Contains("SYSTOLE_TOKEN_FILE=" + out + "/.systole/token"));
    CHECK_THAT(lines, !Catch::Contains(token));
    run.pump(20);
  }

  auto end = run.finish(60);
  INFO(end.out << end.err);
  CHECK(end.status.success());
  CHECK_THAT(end.err, Catch::Contains("every window matched the fixed point"));
  CHECK_FALSE(std::filesystem::exists(out + "/.systole/token")); // removed with the run
}
