// The small participants' command line: what the launcher passes is accepted, anything else is
// a ConfigError that shows the usage.
#include "common/ParticipantArguments.hpp"
#include "common/Error.hpp"

#include <catch2/catch.hpp>

#include <vector>

namespace {
systole::ParticipantArguments parse(std::vector<const char*> args) {
  args.insert(args.begin(), "dummy");
  return systole::parseParticipantArguments(static_cast<int>(args.size()),
                                            const_cast<char**>(args.data()), "dummy");
}
} // namespace

TEST_CASE("participant arguments: the launcher's command line, and a usage error otherwise",
          "[common]") {
  const auto args = parse({"--participant", "Fluid", "--scene", "s.yaml", "--check"});
  CHECK(args.scene == "s.yaml");
  CHECK(args.participant == "Fluid");
  CHECK(args.check);
  CHECK_FALSE(parse({"--scene", "s.yaml", "--participant", "Fluid"}).check);
  const std::string usage = "usage: dummy --scene FILE --participant NAME [--check]";
  CHECK_THROWS_AS(parse({"--scene", "s.yaml"}), systole::ConfigError);
  CHECK_THROWS_WITH(parse({"--scene", "s.yaml"}), usage);
  CHECK_THROWS_WITH(parse({"--scene", "s.yaml", "--participant"}),
                    "unknown or incomplete argument '--participant'; " + usage);
  CHECK_THROWS_WITH(parse({"--scene", "s.yaml", "--participant", "F", "--verbose"}),
                    "unknown or incomplete argument '--verbose'; " + usage);
}
