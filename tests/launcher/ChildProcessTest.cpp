#include "ChildProcess.hpp"
#include "Supervisor.hpp"
#include "tests/launcher/TestSupport.hpp"
#include "common/Error.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <csignal>
#include <unistd.h>

using namespace systole::launcher;
using namespace systole::launcher::test;

namespace {
/// Runs the supervisor until every child exited and its output ended, at most `seconds`.
std::vector<ChildEvent> runToEnd(Supervisor& supervisor, double seconds = 10.0) {
  std::vector<ChildEvent> events;
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while ((!supervisor.allExited() || supervisor.outputOpen()) && std::chrono::steady_clock::now() < deadline)
    for (auto& e : supervisor.poll(0.1)) events.push_back(std::move(e));
  for (auto& e : supervisor.closeOutput()) events.push_back(std::move(e));
  return events;
}

std::vector<std::string> lines(const std::vector<ChildEvent>& events, Stream stream) {
  std::vector<std::string> result;
  for (const auto& e : events)
    if (e.kind == ChildEvent::Kind::Line && e.stream == stream) result.push_back(e.line);
  return result;
}
} // namespace

TEST_CASE("ChildProcess captures stdout and stderr separately", "[launcher][ChildProcess]") {
  Supervisor supervisor;
  supervisor.start("sh", "/bin/sh", {"-c", "echo out1; echo err1 >&2; printf 'no newline'"}, {});
  auto events = runToEnd(supervisor);
  CHECK(lines(events, Stream::Stdout) == std::vector<std::string>{"out1", "no newline"});
  CHECK(lines(events, Stream::Stderr) == std::vector<std::string>{"err1"});
  REQUIRE(supervisor.status(0).has_value());
  CHECK(supervisor.status(0)->success());
  CHECK(events.back().kind != ChildEvent::Kind::Line); // output first, then the exit
}

TEST_CASE("ChildProcess reports exit codes and signals", "[launcher][ChildProcess]") {
  auto exits = ChildProcess::spawn("/bin/sh", {"-c", "exit 3"});
  auto status = exits.waitFor(10.0);
  REQUIRE(status.has_value());
  CHECK(*status == ExitStatus::exited(3));
  CHECK(status->describe() == "exited with code 3");

  auto crashes = ChildProcess::spawn("/bin/sh", {"-c", "kill -USR1 $$"});
  status = crashes.waitFor(10.0);
  REQUIRE(status.has_value());
  CHECK(*status == ExitStatus::signaled(SIGUSR1));
  CHECK(status->describe() == "was killed by SIGUSR1");
}

TEST_CASE("ChildProcess passes arguments and environment", "[launcher][ChildProcess]") {
  ::setenv("SYSTOLE_TEST_INHERITED", "kept", 1);
  ::setenv("SYSTOLE_TEST_REPLACED", "old", 1);
  Supervisor supervisor;
  supervisor.start("sh", "/bin/sh",
                   {"-c", "echo \"$0|$1|$SYSTOLE_TEST_INHERITED|$SYSTOLE_TEST_REPLACED|$SYSTOLE_TEST_NEW\"", "a b", "c"},
                   {{"SYSTOLE_TEST_REPLACED", "new"}, {"SYSTOLE_TEST_NEW", "x=y"}});
  auto events = runToEnd(supervisor);
  CHECK(lines(events, Stream::Stdout) == std::vector<std::string>{"a b|c|kept|new|x=y"});
}

TEST_CASE("ChildProcess puts the child in its own process group, stdin from /dev/null", "[launcher][ChildProcess]") {
  Supervisor supervisor;
  supervisor.start("sh", "/bin/sh", {"-c", "cut -d\" \" -f5 /proc/$$/stat; cat; echo done"}, {});
  auto events = runToEnd(supervisor);
  auto out = lines(events, Stream::Stdout);
  REQUIRE(out.size() == 2);
  CHECK(out[0] == std::to_string(supervisor.pid(0)));
  CHECK(out[1] == "done");
}

TEST_CASE("ChildProcess throws a clear error when exec fails", "[launcher][ChildProcess]") {
  TempDir dir;
  std::string noShebang = writeFile(dir.file("plain.txt"), "echo hi\n", true);
  CHECK_THROWS_WITH(ChildProcess::spawn(dir.file("missing")), Catch::Contains("cannot start") && Catch::Contains("No such file"));
  CHECK_THROWS_WITH(ChildProcess::spawn(noShebang), Catch::Contains("#!"));
}

TEST_CASE("ChildProcess kills a sleeping child's whole process group", "[launcher][ChildProcess]") {
  TempDir dir;
  // The shell starts a grandchild and waits: killing only the shell would orphan the sleep.
  std::string script = writeScript(dir.file("sleeper.sh"), "sleep 30 &\necho $! > " + dir.file("grandchild") + "\nwait\n");
  auto child = ChildProcess::spawn(script);
  pid_t grandchild = readPid(dir.file("grandchild"));
  REQUIRE(grandchild > 0);
  CHECK(child.running());
  auto start = std::chrono::steady_clock::now();
  child.signalGroup(SIGTERM);
  auto status = child.waitFor(5.0);
  REQUIRE(status.has_value());
  CHECK(*status == ExitStatus::signaled(SIGTERM));
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(3));
  CHECK(processGone(child.pid()));
  CHECK(processGone(grandchild));
}

TEST_CASE("ChildProcess destructor leaves no orphans", "[launcher][ChildProcess]") {
  TempDir dir;
  std::string script = writeScript(dir.file("sleeper.sh"), "sleep 30 &\necho $! > " + dir.file("grandchild") + "\nwait\n");
  pid_t leader = -1, grandchild = -1;
  {
    auto child = ChildProcess::spawn(script);
    leader = child.pid();
    grandchild = readPid(dir.file("grandchild"));
  }
  CHECK(processGone(leader));
  REQUIRE(grandchild > 0);
  CHECK(processGone(grandchild));
}
