#include "CommandLine.hpp"

#include <catch2/catch.hpp>

using namespace systole::launcher;
using Command = CommandLine::Command;

TEST_CASE("CommandLine parses check and run", "[launcher][CommandLine]") {
  auto check = parseCommandLine({"check", "scene.yaml"});
  CHECK(check.command == Command::Check);
  CHECK(check.scene == "scene.yaml");
  auto run = parseCommandLine({"run", "--quiet", "scene.yaml"});
  CHECK(run.command == Command::Run);
  CHECK(run.quiet);
  CHECK(run.scene == "scene.yaml");
}

TEST_CASE("CommandLine parses quantities with an optional output directory", "[launcher][CommandLine]") {
  auto plain = parseCommandLine({"quantities", "fsi2.yaml"});
  CHECK(plain.command == Command::Quantities);
  CHECK(plain.scene == "fsi2.yaml");
  CHECK(plain.output.empty());
  auto given = parseCommandLine({"quantities", "--output", "runs/fsi2", "fsi2.yaml"});
  CHECK(given.command == Command::Quantities);
  CHECK(given.scene == "fsi2.yaml");
  CHECK(given.output == "runs/fsi2");
  CHECK(parseCommandLine({"quantities", "fsi2.yaml", "--output"}).error == "--output needs a directory");
  CHECK(parseCommandLine({"run", "--output", "x", "fsi2.yaml"}).error == "unknown option '--output' for 'run'");
  CHECK(parseCommandLine({"quantities", "--quiet", "fsi2.yaml"}).error == "unknown option '--quiet' for 'quantities'");
  CHECK(usage().find("quantities SCENE [--output DIR]") != std::string::npos);
}

TEST_CASE("CommandLine knows help in every spelling", "[launcher][CommandLine]") {
  for (auto args : std::vector<std::vector<std::string>>{{"help"}, {"--help"}, {"-h"}, {"run", "--help"}})
    CHECK(parseCommandLine(args).command == Command::Help);
  CHECK(usage().find("systole <command>") != std::string::npos);
}

TEST_CASE("CommandLine rejects what it does not know", "[launcher][CommandLine]") {
  CHECK(parseCommandLine({}).command == Command::Invalid);
  CHECK(parseCommandLine({"frobnicate"}).error == "unknown command 'frobnicate'");
  CHECK(parseCommandLine({"check"}).error == "'check' needs a scene file");
  CHECK(parseCommandLine({"check", "--quiet", "a.yaml"}).command == Command::Invalid);
  CHECK(parseCommandLine({"run", "a.yaml", "b.yaml"}).command == Command::Invalid);
  CHECK(parseCommandLine({"run", "a.yaml", "--fast"}).error == "unknown option '--fast' for 'run'");
}
