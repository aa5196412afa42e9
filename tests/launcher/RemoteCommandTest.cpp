// Processes placed on hosts: the remote-command template filled in, and a whole run through a
// fake "ssh" that, like ssh, drops the launcher's environment, so the run's address, run directory
// and token file can only arrive on the command line (the token itself never does: `ps` shows it).
#include "Launcher.hpp"
#include "RemoteCommand.hpp"
#include "tests/launcher/TestSupport.hpp"
#include "common/Error.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <sstream>

using namespace systole;
using namespace systole::launcher;
using namespace systole::launcher::test;

TEST_CASE("placeOnHost fills in {host} anywhere and expands the word {command}", "[launcher][RemoteCommand]") {
  const RemoteCommand remote{"node7", {"/usr/bin/ssh", "-l", "me", "gw-{host}.lan", "{command}", "--", "{host}"}};
  const CommandLine line = placeOnHost(remote, "/opt/bin/solver", {"--scene", "/s.yaml"},
                                       {{"SYSTOLE_COUPLER", "tcp://10.0.0.1:5"}, {"SYSTOLE_TOKEN", "abc"}});
  CHECK(line.executable == "/usr/bin/ssh");
  CHECK(line.args == std::vector<std::string>{"-l", "me", "gw-node7.lan", "env", "SYSTOLE_COUPLER=tcp://10.0.0.1:5",
                                              "SYSTOLE_TOKEN=abc", "/opt/bin/solver", "--scene", "/s.yaml", "--",
                                              "node7"});
}

TEST_CASE("{shell-command} is one word a shell splits back into the exact arguments",
          "[launcher][RemoteCommand]") {
  // What ssh does with it: joins its arguments and runs them with the remote user's shell.
  const std::vector<std::string> args{"%s|", "a b", "it's", "$HOME", "*", "", "x\"y", "tab\there", "--k=v"};
  const RemoteCommand remote{"node7", {"/bin/sh", "-c", "{shell-command}"}};
  const CommandLine line = placeOnHost(remote, "printf", args, {{"SYSTOLE_OUTPUT_DIR", "/runs/my run"}});
  REQUIRE(line.args.size() == 2);
  CHECK(line.args[1].find("'SYSTOLE_OUTPUT_DIR=/runs/my run'") != std::string::npos);
  std::string shell = "/bin/sh -c " + shellQuoted(line.args[1]); // popen adds one more shell
  std::FILE* pipe = ::popen(shell.c_str(), "r");
  REQUIRE(pipe);
  std::string out;
  for (int c; (c = std::fgetc(pipe)) != EOF;) out += static_cast<char>(c);
  CHECK(::pclose(pipe) == 0);
  CHECK(out == "a b|it's|$HOME|*||x\"y|tab\there|--k=v|");
  CHECK(shellQuoted("plain/path-1.yaml") == "plain/path-1.yaml");
  CHECK(shellQuoted("") == "''");
}

TEST_CASE("makeRemoteCommand resolves the template's program and names it when missing",
          "[launcher][RemoteCommand]") {
  TempDir dir;
  ExecutableResolver resolver(dir.path().string(), "/usr/bin:/bin");
  const auto words = makeRemoteCommand("h", "sh -c {command} {host}", "participant 'A'", resolver).words;
  CHECK(words == std::vector<std::string>{words.front(), "-c", "{command}", "{host}"});
  CHECK_THAT(words.front(), Catch::StartsWith("/") && Catch::EndsWith("/sh"));
  CHECK_THROWS_AS(makeRemoteCommand("h", "no-such-remote-shell {host} {command}", "participant 'A' (host: h)", resolver),
                  ConfigError);
  try {
    makeRemoteCommand("h", "no-such-remote-shell {host} {command}", "participant 'A' (host: h)", resolver);
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Catch::Contains("participant 'A' (host: h)") && Catch::Contains("no-such-remote-shell"));
  }
}

TEST_CASE("Launcher starts the coupler and participants on their hosts through the remote command",
          "[launcher][RemoteCommand]") {
  TempDir dir;
  // Like ssh: the first argument is the host, the rest the command; the environment is not ours.
  writeScript(dir.file("fake-ssh.sh"), "host=$1; shift\necho \"on $host: $*\" >> " + dir.file("remote.log") +
                                           "\nexec env -i PATH=/usr/bin:/bin \"$@\"\n");
  config::Scene scene;
  scene.file = writeFile(dir.file("scene.yaml"), "# the fakes do not read it\n");
  scene.name = "placed";
  scene.time = {0.1, 0.1, 1};
  scene.coupler.connectTimeout = 5.0;
  scene.coupler.host = "box-c";
  scene.coupler.remoteCommand = "fake-ssh.sh {host} {command}";
  scene.output.dir = dir.file("out");
  writeScript(dir.file("coupler.sh"), "echo '@systole listening tcp://10.1.2.3:4567'\n"
                                      "t=${SYSTOLE_TOKEN:-$(cat \"$SYSTOLE_TOKEN_FILE\")}\n"
                                      "echo \"coupler dir=$SYSTOLE_OUTPUT_DIR token=${#t}\" >&2\nsleep 0.5\n");
  for (const std::string name : {"Fluid", "Solid"}) {
    writeScript(dir.file(name + ".sh"),
                "for a in \"$@\"; do [ \"$a\" = --check ] && exit 0; done\n"
                "t=${SYSTOLE_TOKEN:-$(cat \"$SYSTOLE_TOKEN_FILE\")}\n"
                "echo \"got $SYSTOLE_COUPLER $SYSTOLE_PARTICIPANT ${#t} $SYSTOLE_OUTPUT_DIR\"\n");
    config::ParticipantSettings p;
    p.name = name;
    p.solver = name + ".sh";
    if (name == "Fluid") p.host = "box-f"; // Solid stays on the launcher's host
    scene.participants[name] = p;
    scene.participantOrder.push_back(name);
  }
  std::ostringstream out, err;
  LauncherOptions options;
  options.ownDirectory = dir.path().string();
  options.searchPath = "/usr/bin:/bin";
  options.couplerExecutable = "coupler.sh";
  options.out = &out;
  options.err = &err;
  REQUIRE(Launcher(options).run(scene) == exitOk);
  INFO("stdout:\n" << out.str() << "\nstderr:\n" << err.str());
  const std::string outDir = dir.file("out");
  CHECK_THAT(err.str(), Catch::Contains("[coupler] coupler dir=" + outDir + " token=32"));
  CHECK_THAT(out.str(), Catch::Contains("[Fluid] got tcp://10.1.2.3:4567 Fluid 32 " + outDir));
  // Solid ran here, with our environment (its output dir comes from the scene, not the env).
  CHECK_THAT(out.str(), Catch::Contains("[Solid] got tcp://10.1.2.3:4567 Solid 32 \n"));
  std::ifstream log(dir.file("remote.log"));
  std::stringstream placed;
  placed << log.rdbuf();
  CHECK_THAT(placed.str(), Catch::Contains("on box-c: env SYSTOLE_TOKEN_FILE=" + outDir + "/.systole/token") &&
                               Catch::Contains(dir.file("coupler.sh")));
  CHECK_THAT(placed.str(), !Catch::Contains("SYSTOLE_TOKEN="));
  CHECK_THAT(placed.str(), Catch::Contains("on box-f: env SYSTOLE_COUPLER=tcp://10.1.2.3:4567"));
  CHECK_THAT(placed.str(), !Catch::Contains("on box-s") && !Catch::Contains("Solid.sh"));
}
