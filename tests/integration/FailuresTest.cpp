// Failure paths with real processes: a participant that dies, a malformed scene, a wrong token,
// garbage on the coupler's port, participants that never come. Each must end with a clear
// message and a non-zero exit, never a hang.
#include "tests/integration/support/Transport.hpp"
#include "common/protocol/Messages.hpp"

#include <fstream>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>

using namespace systole::test;
namespace launcher = systole::launcher;

namespace {
launcher::Environment envFor(const std::string& out) { return {{"SYSTOLE_OUTPUT_DIR", out}}; }
/// A directory per test and transport, so the TCP and mpi-port variants may run in parallel.
std::string dirFor(const std::string& name) { return freshDir(name + transportSuffix()); }

std::vector<std::string> participantArgs(const std::string& scene, const std::string& name) {
  return {"--scene", scene, "--participant", name};
}
} // namespace

TEST_CASE("a participant killed mid-run: everyone exits non-zero within 5 s, naming it",
          "[integration][failure][transport]") {
  const std::string out = dirFor("crash");
  const std::string scene = sceneFor(source("tests/integration/scenes/dummies-crash.yaml"), out);
  Running coupler(bin("systole-coupler"), {scene}, envFor(out));
  coupler.waitForLine("@systole listening ", 10);
  Running cpp(bin("systole-dummy-cpp"),
              {"--scene", scene, "--participant", "DummyCpp", "--crash-at-window", "3"}, envFor(out));
  Running c(bin("systole-dummy-c"), participantArgs(scene, "DummyC"), envFor(out));

  auto crashed = cpp.finish(30);
  CHECK(crashed.status == launcher::ExitStatus::signaled(SIGKILL));
  // From the moment the participant died, the others have 5 s.
  auto couplerEnd = coupler.finish(5);
  auto cEnd = c.finish(5);
  CHECK(couplerEnd.status == launcher::ExitStatus::exited(1));
  CHECK(cEnd.status.kind == launcher::ExitStatus::Kind::Exited);
  CHECK(cEnd.status.value != 0);
  CHECK_THAT(couplerEnd.err, Catch::Contains("participant 'DummyCpp'") &&
                                 Catch::Contains("window 4"));
  CHECK_THAT(cEnd.err, Catch::Contains("aborted") && Catch::Contains("DummyCpp") &&
                           Catch::Contains("window 4"));
}

TEST_CASE("a participant killed mid-run under the launcher: non-zero exit, message names it",
          "[integration][failure][transport]") {
  const std::string out = dirFor("crash-launcher");
  auto run = runToEnd(bin("systole"),
                      {"run", sceneFor(source("tests/integration/scenes/dummies-crash.yaml"), out)},
                      envFor(out), 30);
  CHECK_FALSE(run.status.success());
  CHECK_THAT(run.out + run.err, Catch::Contains("DummyCpp") && Catch::Contains("window 4"));
}

TEST_CASE("a malformed scene: exit code 2 and the message has file and line",
          "[integration][failure]") {
  const std::string scene = source("tests/integration/scenes/malformed.yaml");
  for (const auto& [exe, args] :
       std::vector<std::pair<std::string, std::vector<std::string>>>{
           {bin("systole"), {"check", scene}}, {bin("systole-coupler"), {scene}},
           {bin("systole"), {"run", scene}}}) {
    auto run = runToEnd(exe, args, {}, 20);
    INFO(exe << " " << run.err);
    CHECK(run.status == launcher::ExitStatus::exited(2));
    CHECK_THAT(run.err, Catch::Contains("malformed.yaml:13:") && Catch::Contains("max-iteratons") &&
                            Catch::Contains("did you mean 'max-iterations'"));
  }
}

TEST_CASE("a wrong run token is refused and the coupler keeps waiting",
          "[integration][failure][transport]") {
  const std::string out = dirFor("token");
  const std::string scene = sceneFor(source("configs/solverdummies.yaml"), out);
  auto env = envFor(out);
  env.push_back({"SYSTOLE_TOKEN", "right-token"});
  Running coupler(bin("systole-coupler"), {scene}, env);
  const std::string address = coupler.waitForLine("@systole listening ", 10);

  auto intruder = runToEnd(bin("systole-dummy-c"), participantArgs(scene, "DummyC"),
                           {{"SYSTOLE_COUPLER", address}, {"SYSTOLE_TOKEN", "wrong-token"},
                            {"SYSTOLE_OUTPUT_DIR", out}}, 20);
  CHECK(intruder.status == launcher::ExitStatus::exited(1));
  CHECK_THAT(intruder.err, Catch::Contains("refused") && Catch::Contains("wrong run token"));

  // The real participants, with the right token (read from the address file), still couple.
  Running cpp(bin("systole-dummy-cpp"), participantArgs(scene, "DummyCpp"), envFor(out));
  Running c(bin("systole-dummy-c"), participantArgs(scene, "DummyC"), envFor(out));
  CHECK(cpp.finish(30).status.success());
  CHECK(c.finish(30).status.success());
  auto end = coupler.finish(10);
  CHECK(end.status.success());
  CHECK_THAT(end.err, Catch::Contains("refused connection") && Catch::Contains("wrong run token"));
}

TEST_CASE("garbage, truncated and oversized frames close only that connection",
          "[integration][failure]") {
  namespace asio = boost::asio;
  const std::string scene = source("configs/solverdummies.yaml");
  const std::string out = freshDir("garbage");
  Running coupler(bin("systole-coupler"), {scene}, envFor(out));
  const std::string address = coupler.waitForLine("@systole listening ", 10);
  const auto port = address.substr(address.rfind(':') + 1);

  asio::io_context io;
  auto sendRaw = [&](const std::vector<std::uint8_t>& bytes) {
    asio::ip::tcp::socket socket(io);
    asio::ip::tcp::resolver resolver(io);
    asio::connect(socket, resolver.resolve("127.0.0.1", port));
    asio::write(socket, asio::buffer(bytes));
    // Closing mid-frame: the coupler must notice the truncation, not wait for the rest.
  };
  const std::string http = "GET / HTTP/1.1\r\n\r\n";
  sendRaw(std::vector<std::uint8_t>(http.begin(), http.end()));
  auto hello = systole::protocol::encodeFrame(
      systole::protocol::encode(systole::protocol::Hello{"DummyC", 0, 1, "x", "solverdummies"}), 0);
  sendRaw(std::vector<std::uint8_t>(hello.begin(), hello.begin() + 20)); // truncated
  auto huge = hello;
  huge[8] = huge[9] = huge[10] = huge[11] = 0xff; // announces 4 GiB
  sendRaw(huge);

  Running cpp(bin("systole-dummy-cpp"), participantArgs(scene, "DummyCpp"), envFor(out));
  Running c(bin("systole-dummy-c"), participantArgs(scene, "DummyC"), envFor(out));
  CHECK(cpp.finish(30).status.success());
  CHECK(c.finish(30).status.success());
  auto end = coupler.finish(10);
  CHECK(end.status.success());
  CHECK_THAT(end.err, Catch::Contains("bad magic") && Catch::Contains("truncated frame") &&
                          Catch::Contains("oversized frame") && Catch::Contains("127.0.0.1:"));
}

TEST_CASE("participants that never come: the coupler names them after connect-timeout",
          "[integration][failure][transport]") {
  const std::string out = dirFor("never");
  const std::string scene = out + "/scene.yaml";
  std::ofstream(scene) << "scene: lonely\ntime: {window: 1, end: 1}\ncoupler: {connect-timeout: 1"
                       << (testTransport() == "tcp" ? "" : ", listen: " + testTransport()) << "}\n"
                          "participants:\n  A: {solver: a, mesh: MA}\n  B: {solver: b, mesh: MB}\n"
                          "coupling:\n  scheme: serial-explicit\n  order: [A, B]\n  exchange:\n"
                          "    - {data: Pressure, from: A, to: B}\n";
  auto run = runToEnd(bin("systole-coupler"), {scene}, envFor(out), 10);
  CHECK(run.status == launcher::ExitStatus::exited(1));
  CHECK_THAT(run.err, Catch::Contains("never connected: A, B"));
  CHECK(run.seconds < 5);
}

TEST_CASE("the coupler killed mid-run: every participant exits non-zero within 5 s",
          "[integration][failure][transport]") {
  const std::string out = dirFor("coupler-killed");
  const std::string scene = sceneFor(source("tests/integration/scenes/dummies-slow.yaml"), out);
  Running coupler(bin("systole-coupler"), {scene}, envFor(out));
  coupler.waitForLine("@systole listening ", 10);
  Running cpp(bin("systole-dummy-cpp"),
              {"--scene", scene, "--participant", "DummyCpp", "--sleep-ms", "50"}, envFor(out));
  Running c(bin("systole-dummy-c"), participantArgs(scene, "DummyC"), envFor(out));
  coupler.waitForLine("@systole progress window=2 ", 20);
  ::kill(coupler.pid(), SIGKILL);
  auto cppEnd = cpp.finish(5);
  auto cEnd = c.finish(5);
  CHECK(cppEnd.status == launcher::ExitStatus::exited(1));
  CHECK(cEnd.status == launcher::ExitStatus::exited(1));
  CHECK_THAT(cppEnd.err, Catch::Contains("lost the coupler"));
  CHECK_THAT(cEnd.err, Catch::Contains("lost the coupler"));
  coupler.finish(5);
}

TEST_CASE("a frozen participant is detected by its silent heartbeat within peer-timeout",
          "[integration][failure][transport]") {
  const std::string out = dirFor("frozen");
  const std::string scene = sceneFor(source("tests/integration/scenes/dummies-slow.yaml"), out);
  Running coupler(bin("systole-coupler"), {scene}, envFor(out));
  coupler.waitForLine("@systole listening ", 10);
  Running cpp(bin("systole-dummy-cpp"),
              {"--scene", scene, "--participant", "DummyCpp", "--sleep-ms", "50"}, envFor(out));
  Running c(bin("systole-dummy-c"), participantArgs(scene, "DummyC"), envFor(out));
  coupler.waitForLine("@systole progress window=2 ", 20);
  ::kill(c.pid(), SIGSTOP); // alive but silent: a hung solver or a cut link looks like this
  // peer-timeout is 2 s; allow the watchdog period and process exit on top.
  auto couplerEnd = coupler.finish(5);
  auto cppEnd = cpp.finish(5);
  ::kill(c.pid(), SIGKILL);
  c.finish(5);
  CHECK(couplerEnd.status == launcher::ExitStatus::exited(1));
  CHECK_THAT(couplerEnd.err, Catch::Contains("participant 'DummyC' lost") &&
                                 Catch::Contains("no data or heartbeat"));
  CHECK(cppEnd.status == launcher::ExitStatus::exited(1));
  CHECK_THAT(cppEnd.err, Catch::Contains("aborted") && Catch::Contains("DummyC"));
}
