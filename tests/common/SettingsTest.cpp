#include "common/yaml/Settings.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

using systole::ConfigError;
using systole::yaml::ErrorList;
using systole::yaml::Range;
using systole::yaml::Settings;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;

namespace {

Settings load(const std::string& text) { return Settings::loadString(text, "s.yaml"); }

// The single recorded message; fails the test when there is not exactly one.
std::string onlyError(const Settings& s) {
  const auto& messages = s.errors().messages();
  for (const auto& m : messages) UNSCOPED_INFO(m);
  REQUIRE(messages.size() == 1);
  return messages.front();
}

} // namespace

TEST_CASE("Settings reports 1-based lines and dotted paths", "[settings]") {
  const Settings root = load("a: 1\n"          // 1
                             "b:\n"            // 2
                             "  c: x\n"        // 3
                             "  list:\n"       // 4
                             "    - 10\n"      // 5
                             "    - {d: 2}\n"  // 6
                             "empty:\n");      // 7
  CHECK(root.path().empty());
  CHECK(root.child("a").line() == 1);
  const Settings b = root.child("b");
  CHECK(b.line() == 2); // the key's line, also for a block mapping below it
  CHECK(b.child("c").line() == 3);
  CHECK(b.child("c").path() == "b.c");
  const auto list = b.child("list").elements();
  REQUIRE(list.size() == 2);
  CHECK(list[0].line() == 5);
  CHECK(list[1].path() == "b.list[1]");
  CHECK(list[1].child("d").path() == "b.list[1].d");
  CHECK(list[1].child("d").line() == 6);
  CHECK(b.child("missing").line() == 2); // a missing key: the enclosing mapping's line
  CHECK(root.child("empty").line() == 7);
  CHECK_FALSE(root.child("empty").present());

  list[1].child("d").error("boom");
  CHECK_THAT(onlyError(root), Equals("s.yaml:6: b.list[1].d: boom"));
}

TEST_CASE("finish() reports unknown keys with the nearest known one", "[settings]") {
  const Settings root = load("max-iterations: 3\nmaxiteration: 4\nzzz: 1\n");
  root.integer("max-iterations", 1);
  root.finish();
  const auto& messages = root.errors().messages();
  REQUIRE(messages.size() == 2);
  CHECK(messages[0] == "s.yaml:2: maxiteration: unknown key 'maxiteration'; did you mean "
                       "'max-iterations'?");
  CHECK(messages[1] == "s.yaml:3: zzz: unknown key 'zzz' (known keys here: max-iterations)");
}

TEST_CASE("known keys are shared by every view of the same mapping", "[settings]") {
  const Settings root = load("section:\n  a: 1\n  b: 2\n");
  const Settings first = root.child("section");
  const Settings second = root.child("section"); // a separate view of the same node
  const Settings copy = first;
  first.number("a", 0);
  copy.number("b", 0);
  second.finish();
  root.finish();
  CHECK(root.errors().empty());
}

TEST_CASE("keys() counts every key as known; finish() reports duplicates", "[settings]") {
  const Settings root = load("participants:\n  A: 1\n  B: 2\n  A: 3\n");
  const Settings participants = root.child("participants");
  CHECK(participants.keys() == std::vector<std::string>{"A", "B"});
  participants.finish();
  CHECK_THAT(onlyError(root), Equals("s.yaml:4: participants.A: duplicate key (first given at line "
                                     "2); remove one of them"));
}

TEST_CASE("required keys", "[settings]") {
  const Settings root = load("time:\n  window: 0.1\nend:\n");
  const Settings time = root.child("time");
  CHECK(time.requiredNumber("window") == 0.1);
  CHECK(time.requiredNumber("end") == 0.0);
  CHECK(root.requiredString("end").empty());
  root.child("nothing").required("below"); // the parent is absent: nothing to report here
  const auto& messages = root.errors().messages();
  REQUIRE(messages.size() == 2);
  CHECK(messages[0] == "s.yaml:1: time: missing required key 'end'");
  CHECK(messages[1] == "s.yaml:3: end: required key has no value");
}

TEST_CASE("type errors quote what was written", "[settings]") {
  const Settings root = load("n: abc\nl: [1]\nb: maybe\ns: {x: 1}\ni: 1.5\nm: 3\n");
  CHECK(root.number("n", 7.0) == 7.0);
  CHECK_THAT(root.errors().messages().at(0), Equals("s.yaml:1: n: expected a number, got 'abc'"));
  root.number("l", 0);
  CHECK_THAT(root.errors().messages().at(1), Equals("s.yaml:2: l: expected a number, got a list"));
  CHECK(root.boolean("b", true));
  CHECK_THAT(root.errors().messages().at(2),
             Equals("s.yaml:3: b: expected true or false, got 'maybe'"));
  root.string("s", "");
  CHECK_THAT(root.errors().messages().at(3),
             Equals("s.yaml:4: s: expected a string, got a mapping"));
  CHECK(root.integer("i", 2) == 2);
  CHECK_THAT(root.errors().messages().at(4), Equals("s.yaml:5: i: expected an integer, got '1.5'"));
  root.child("m").child("x");
  CHECK_THAT(root.errors().messages().at(5),
             Equals("s.yaml:6: m: expected a mapping, got '3'"));
  CHECK(root.errors().messages().size() == 6);
}

TEST_CASE("values that parse", "[settings]") {
  const Settings root = load("x: 1.0e-5\ny: +3\nz: 1e3\nt: yes\nf: false\nq: \"text\"\n"
                             "v: [1, 2.5, -3]\nw: [a, b]\n");
  CHECK(root.number("x", 0) == 1.0e-5);
  CHECK(root.integer("y", 0) == 3);
  CHECK(root.integer("z", 0) == 1000);
  CHECK(root.boolean("t", false));
  CHECK_FALSE(root.boolean("f", true));
  CHECK(root.string("q", "") == "text");
  CHECK(root.child("v").numbers() == std::vector<double>{1, 2.5, -3});
  CHECK(root.child("w").strings() == std::vector<std::string>{"a", "b"});
  CHECK(root.number("absent", 4.5) == 4.5);
  CHECK(root.child("absent").numbers().empty());
  CHECK(root.errors().empty());
}

TEST_CASE("non-finite numbers are rejected", "[settings]") {
  const Settings root = load("a: .inf\nb: nan\n");
  root.number("a", 0);
  root.number("b", 0);
  CHECK(root.errors().messages().size() == 2);
}

TEST_CASE("range errors say the bound and the value", "[settings]") {
  const Settings root = load("a: -1\nb: 0\nc: 5000\nd: 2\ne: 0\nf: 1\n");
  root.number("a", 1, Range::positive());
  root.integer("b", 1, Range::atLeast(1));
  root.integer("c", 1, Range::between(1, 4096));
  root.number("d", 0.5, Range{0.0, 1.0, true});
  root.number("e", 1, Range::nonNegative()); // inside
  root.number("f", 0, Range{-1.0, 0.0, false});
  const auto& m = root.errors().messages();
  REQUIRE(m.size() == 5);
  CHECK(m[0] == "s.yaml:1: a: must be > 0, got -1");
  CHECK(m[1] == "s.yaml:2: b: must be >= 1, got 0");
  CHECK(m[2] == "s.yaml:3: c: must be between 1 and 4096, got 5000");
  CHECK(m[3] == "s.yaml:4: d: must be > 0 and <= 1, got 2");
  CHECK(m[4] == "s.yaml:6: f: must be between -1 and 0, got 1");
}

TEST_CASE("choice() lists the allowed values and suggests the nearest", "[settings]") {
  const Settings root = load("scheme: serial-implict\nother: xyz\nok: abort\n");
  const std::vector<std::string> schemes = {"serial-explicit", "serial-implicit"};
  CHECK(root.child("scheme").choice(schemes, "none") == "none");
  CHECK(root.child("other").choice(schemes, "").empty());
  CHECK(root.child("ok").choice({"continue", "abort"}, "continue") == "abort");
  CHECK(root.child("absent").choice(schemes, "serial-explicit") == "serial-explicit");
  const auto& m = root.errors().messages();
  REQUIRE(m.size() == 2);
  CHECK(m[0] == "s.yaml:1: scheme: 'serial-implict' is not one of: serial-explicit, "
                "serial-implicit; did you mean 'serial-implicit'?");
  CHECK(m[1] == "s.yaml:2: other: 'xyz' is not one of: serial-explicit, serial-implicit");
}

TEST_CASE("lists", "[settings]") {
  const Settings root = load("p: [1, x, 3]\nq: 5\nr: [a, [b]]\n");
  CHECK(root.child("p").numbers().size() == 3); // a bad element keeps its slot
  CHECK(root.child("q").numbers().empty());
  CHECK(root.child("q").elements().empty());
  CHECK(root.child("r").strings().size() == 2);
  const auto& m = root.errors().messages();
  REQUIRE(m.size() == 4);
  CHECK(m[0] == "s.yaml:1: p[1]: expected a number, got 'x'");
  CHECK(m[1] == "s.yaml:2: q: expected a list of numbers, got '5'");
  CHECK(m[2] == "s.yaml:2: q: expected a list, got '5'");
  CHECK(m[3] == "s.yaml:3: r[1]: expected a string, got a list");
}

TEST_CASE("the same message is recorded once", "[settings]") {
  const Settings root = load("t: 3\n");
  root.child("t").child("a");
  root.child("t").child("b");
  CHECK(root.errors().messages().size() == 1);
}

TEST_CASE("ErrorList::throwIfAny joins all messages", "[settings]") {
  ErrorList list;
  CHECK_NOTHROW(list.throwIfAny());
  list.add("one");
  list.add("two");
  try {
    list.throwIfAny();
    FAIL("no exception");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()) == "one\ntwo");
  }
}

TEST_CASE("YAML syntax errors carry the line", "[settings]") {
  try {
    load("a: 1\nb: [1, 2\nc: 3\n");
    FAIL("no exception");
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Equals("s.yaml:3: invalid YAML: end of sequence flow not found"));
  }
  try {
    load("a: 1\n  b: 2\n");
    FAIL("no exception");
  } catch (const ConfigError& e) {
    CHECK_THAT(std::string(e.what()).substr(0, 23), Equals("s.yaml:2: invalid YAML:"));
  }
}

TEST_CASE("loadFile", "[settings]") {
  try {
    Settings::loadFile("/nonexistent/scene.yaml");
    FAIL("no exception");
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Equals("cannot read scene '/nonexistent/scene.yaml': No such file or "
                                "directory"));
  }
  const std::string path = "/tmp/systole-test-settings-" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream out(path);
    out << "# comment\nvalue: 42\n";
  }
  const Settings root = Settings::loadFile(path);
  std::remove(path.c_str());
  CHECK(root.file() == path);
  CHECK(root.integer("value", 0) == 42);
  CHECK(root.child("value").line() == 2);
}

TEST_CASE("editDistance and nearest", "[settings]") {
  using systole::yaml::editDistance;
  using systole::yaml::nearest;
  CHECK(editDistance("", "") == 0);
  CHECK(editDistance("kitten", "sitting") == 3);
  CHECK(editDistance("abc", "") == 3);
  CHECK(nearest("Fuid", {"Fluid", "Solid"}) == "Fluid");
  CHECK(nearest("windw", {"window", "end"}) == "window");
  CHECK(nearest("xyz", {"window", "end"}).empty());
  CHECK(nearest("ab", {"cd"}).empty()); // rewriting every character is no typo
  // Longer words tolerate more edits: len/3.
  CHECK(nearest("connecttimeoutt", {"connect-timeout"}) == "connect-timeout");
  CHECK(nearest("acceleration-methd", {"acceleration-method"}) == "acceleration-method");
}
