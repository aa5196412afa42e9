// The solvers' one command line (common/runtime/SolverArguments.hpp): both forms accepted, every
// other one a ConfigError (exit 2) that shows the usage.
#include "common/Error.hpp"
#include "common/runtime/SolverArguments.hpp"

#include <catch2/catch.hpp>

#include <vector>

using systole::runtime::SolverArguments;

namespace {
SolverArguments parse(std::vector<const char*> args) {
  args.insert(args.begin(), "systole-x");
  return systole::runtime::parseSolverArguments(static_cast<int>(args.size()),
                                                const_cast<char**>(args.data()), "systole-x");
}
const std::string kUsage = "usage: systole-x --scene FILE --participant NAME [--check] | systole-x "
                           "--standalone FILE [--participant NAME] [--output DIR] [--check]";
} // namespace

TEST_CASE("solver arguments: the coupled and the standalone form", "[common][runtime]") {
  const auto coupled = parse({"--scene", "s.yaml", "--participant", "Fluid", "--check"});
  CHECK(coupled.scene == "s.yaml");
  CHECK(coupled.participant == "Fluid");
  CHECK(coupled.check);
  CHECK_FALSE(coupled.standalone);
  const auto alone = parse({"--standalone", "s.yaml", "--output", "out/x"});
  CHECK(alone.standalone);
  CHECK(alone.participant.empty()); // the scene's only participant of this solver
  CHECK(alone.output == "out/x");
  CHECK_FALSE(alone.check);
}

TEST_CASE("solver arguments: each mistake is a usage error", "[common][runtime]") {
  using systole::ConfigError;
  CHECK_THROWS_AS(parse({"--bogus"}), ConfigError);
  CHECK_THROWS_WITH(parse({"--scene", "s.yaml", "--participant", "F", "--bogus"}),
                    "unknown or incomplete argument '--bogus'; " + kUsage);
  CHECK_THROWS_WITH(parse({"--scene", "s.yaml", "--participant"}),
                    "unknown or incomplete argument '--participant'; " + kUsage);
  CHECK_THROWS_WITH(parse({"--scene", "s.yaml"}), kUsage); // a coupled run names its participant
  CHECK_THROWS_WITH(parse({"--participant", "F"}), kUsage);
  CHECK_THROWS_WITH(parse({"--scene", "a.yaml", "--standalone", "b.yaml", "--participant", "F"}),
                    "give one of --scene or --standalone, once: got a second '--standalone'; " + kUsage);
  CHECK_THROWS_WITH(parse({"--scene", "a.yaml", "--participant", "F", "--output", "x"}),
                    Catch::StartsWith("--output is for --standalone runs"));
}

TEST_CASE("solver arguments: the small participants' form has no standalone", "[common][runtime]") {
  std::vector<const char*> args{"dummy", "--standalone", "s.yaml"};
  CHECK_THROWS_WITH(systole::runtime::parseSolverArguments(3, const_cast<char**>(args.data()), "dummy", false),
                    "unknown or incomplete argument '--standalone'; usage: dummy --scene FILE "
                    "--participant NAME [--check]");
}

TEST_CASE("launched rank: contiguous shares in rank order cover every item once", "[common][runtime]") {
  int next = 0;
  for (int rank = 0; rank < 3; ++rank) {
    const auto share = systole::runtime::LaunchedRank{rank, 3}.shareOf(10);
    CHECK(share.first == next);
    next += share.count;
  }
  CHECK(next == 10);
  CHECK(systole::runtime::LaunchedRank{}.shareOf(7).count == 7);
}
