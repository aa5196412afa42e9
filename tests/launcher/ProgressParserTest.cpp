#include "ProgressParser.hpp"

#include <catch2/catch.hpp>

using namespace systole::launcher;

namespace {
std::string reasonOf(const CouplerLine& line) {
  auto* unrecognized = std::get_if<Unrecognized>(&line);
  return unrecognized ? unrecognized->reason : "<recognized>";
}
} // namespace

TEST_CASE("ProgressParser reads the listening line", "[launcher][ProgressParser]") {
  auto line = ProgressParser::parse("@systole listening tcp://127.0.0.1:40123");
  REQUIRE(std::holds_alternative<Listening>(line));
  CHECK(std::get<Listening>(line).address == "tcp://127.0.0.1:40123");
}

TEST_CASE("ProgressParser reads progress lines in any key order", "[launcher][ProgressParser]") {
  auto line = ProgressParser::parse("@systole progress converged=0 window=37 windows=100 time=0.37 iterations=12 extra=1");
  REQUIRE(std::holds_alternative<Progress>(line));
  auto p = std::get<Progress>(line);
  CHECK(p.window == 37);
  CHECK(p.windows == 100);
  CHECK(p.time == Approx(0.37));
  CHECK(p.iterations == 12);
  CHECK_FALSE(p.converged);
}

TEST_CASE("ProgressParser reads the summary line", "[launcher][ProgressParser]") {
  auto line = ProgressParser::parse("@systole summary windows=100 iterations=1234 unconverged=2 wall=12.5");
  REQUIRE(std::holds_alternative<Summary>(line));
  auto s = std::get<Summary>(line);
  CHECK(s.windows == 100);
  CHECK(s.iterations == 1234);
  CHECK(s.unconverged == 2);
  CHECK(s.wall == Approx(12.5));
}

TEST_CASE("ProgressParser reads the timing line, participants in the line's order", "[launcher][ProgressParser]") {
  auto line = ProgressParser::parse("@systole timing windows=10 wall=2.5 solve.Solid=0.75 solve.Fluid=1.5 "
                                    "mapping=0.05 acceleration=0.025 convergence=0.0125 waiting=0.1625 overlapping=0");
  REQUIRE(std::holds_alternative<Timing>(line));
  auto t = std::get<Timing>(line);
  CHECK(t.windows == 10);
  CHECK(t.wall == 2.5);
  CHECK(t.solves == std::vector<std::pair<std::string, double>>{{"Solid", 0.75}, {"Fluid", 1.5}});
  CHECK(t.mapping == 0.05);
  CHECK(t.acceleration == 0.025);
  CHECK(t.convergence == 0.0125);
  CHECK(t.waiting == 0.1625);
  CHECK_FALSE(t.overlapping);
  CHECK(reasonOf(ProgressParser::parse("@systole timing windows=1 wall=1 solve.A=x mapping=0 acceleration=0 "
                                       "convergence=0 waiting=0 overlapping=0")) == "solve.A='x' is not a finite number");
  CHECK(reasonOf(ProgressParser::parse("@systole timing windows=1 wall=1 mapping=0 acceleration=0 convergence=0 "
                                       "waiting=-1 overlapping=0")) == "a time is negative");
  CHECK(reasonOf(ProgressParser::parse("@systole timing windows=1 wall=1 mapping=0 acceleration=0 convergence=0 "
                                       "overlapping=0")) == "missing waiting=");
}

TEST_CASE("ProgressParser leaves ordinary lines alone", "[launcher][ProgressParser]") {
  CHECK(std::holds_alternative<PlainLine>(ProgressParser::parse("")));
  CHECK(std::holds_alternative<PlainLine>(ProgressParser::parse("[coupler] info: window 3 converged")));
  CHECK(std::holds_alternative<PlainLine>(ProgressParser::parse(" @systole progress window=1")));
}

TEST_CASE("ProgressParser reports malformed lines instead of failing", "[launcher][ProgressParser]") {
  CHECK(reasonOf(ProgressParser::parse("@systole")) == "no message kind after @systole");
  CHECK(reasonOf(ProgressParser::parse("@systolexyz listening a")).find("unknown tag") != std::string::npos);
  CHECK(reasonOf(ProgressParser::parse("@systole dance now")).find("unknown message kind 'dance'") != std::string::npos);
  CHECK(reasonOf(ProgressParser::parse("@systole listening")).find("one address") != std::string::npos);
  CHECK(reasonOf(ProgressParser::parse("@systole listening a b")).find("one address") != std::string::npos);
  const char* bad[] = {
      "@systole progress window=x windows=10 time=0 iterations=1 converged=1",
      "@systole progress window=1 windows=10 time=0 iterations=-1 converged=1",
      "@systole progress window=1 windows=10 time=nan iterations=1 converged=1",
      "@systole progress window=1 windows=10 time=0.1s iterations=1 converged=1",
      "@systole progress window=1 windows=10 time=0 iterations=1 converged=2",
      "@systole progress window=11 windows=10 time=0 iterations=1 converged=1",
      "@systole progress window=1 windows=0 time=0 iterations=1 converged=1",
      "@systole progress window=1 window=2 windows=10 time=0 iterations=1 converged=1",
      "@systole progress window=1 windows=10 garbage time=0 iterations=1 converged=1",
      "@systole progress =1 window=1 windows=10 time=0 iterations=1 converged=1",
      "@systole progress window=99999999999999999999999 windows=10 time=0 iterations=1 converged=1",
      "@systole summary windows=1 iterations=1 unconverged=0 wall=-1",
  };
  for (const char* line : bad) {
    INFO(line);
    CHECK(std::holds_alternative<Unrecognized>(ProgressParser::parse(line)));
  }
}

TEST_CASE("ProgressParser names the missing field", "[launcher][ProgressParser]") {
  CHECK(reasonOf(ProgressParser::parse("@systole progress window=1 windows=10 iterations=1 converged=1")) == "missing time=");
  CHECK(reasonOf(ProgressParser::parse("@systole summary windows=1 iterations=1 wall=1")) == "missing unconverged=");
  CHECK(reasonOf(ProgressParser::parse("@systole progress")) == "missing window=");
}
