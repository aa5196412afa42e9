#include "ErrorLine.hpp"
#include "RunSummary.hpp"

#include <catch2/catch.hpp>
#include <csignal>

using namespace systole::launcher;

TEST_CASE("RunSummary counts from progress lines when the coupler sent no summary", "[launcher][RunSummary]") {
  RunSummary summary;
  summary.addProgress({1, 10, 0.1, 5, true});
  summary.addProgress({2, 10, 0.2, 40, false});
  summary.addProgress({2, 10, 0.2, 7, true}); // reported again: the later report counts
  summary.addProgress({3, 10, 0.3, 40, false});
  CHECK(summary.windowsDone() == 3);
  CHECK(summary.totalIterations() == 52);
  CHECK(summary.unconvergedWindows() == 1);
  summary.addProcess("coupler", ExitStatus::signaled(SIGTERM), "stopped by the launcher");
  summary.addProcess("Fluid", std::nullopt);
  std::string text = summary.format("tube", 10, 1.25, "/tmp/out", "FAILED");
  CHECK(text.find("scene tube: FAILED\n") == 0);
  CHECK(text.find("  windows       3 of 10\n") != std::string::npos);
  CHECK(text.find("  iterations    52 total, 17.3 per window\n") != std::string::npos);
  CHECK(text.find("  unconverged   1 window\n") != std::string::npos);
  CHECK(text.find("  wall time     1.2 s\n") != std::string::npos);
  CHECK(text.find("  coupler       was killed by SIGTERM (stopped by the launcher)\n") != std::string::npos);
  CHECK(text.find("  Fluid         did not start\n") != std::string::npos);
}

TEST_CASE("RunSummary prefers the coupler's summary line", "[launcher][RunSummary]") {
  RunSummary summary;
  summary.addProgress({1, 2, 0.1, 5, true});
  summary.setSummary({2, 11, 0, 3.0});
  CHECK(summary.windowsDone() == 2);
  CHECK(summary.totalIterations() == 11);
  CHECK(summary.format("s", 2, 0.0, "out", "finished").find("0.0 s (coupler 3.0 s)") != std::string::npos);
}

TEST_CASE("RunSummary prints the coupler's time split", "[launcher][RunSummary]") {
  RunSummary summary;
  summary.setSummary({2, 8, 0, 2.7});
  Timing timing{2, 2.5, {{"Fluid", 1.5}, {"Solid", 0.75}}, 0.05, 0.025, 0.01, 0.16, false};
  summary.setTiming(timing);
  const std::string text = summary.format("fsi", 2, 3.0, "out", "finished");
  CHECK(text.find("  wall time     3.0 s (coupler 2.7 s)\n"
                  "  time split    over 2 windows, 2.5 s: Fluid solve 60 %, Solid solve 30 %, mapping 2 %, "
                  "acceleration 1 %, convergence 0 %, waiting/transfer 6 %\n"
                  "                  Fluid solve             1.5 s       0.75 s/window   60 %\n"
                  "                  Solid solve            0.75 s      0.375 s/window   30 %\n"
                  "                  mapping                0.05 s      0.025 s/window    2 %\n"
                  "                  acceleration          0.025 s     0.0125 s/window    1 %\n"
                  "                  convergence            0.01 s      0.005 s/window    0 %\n"
                  "                  waiting/transfer       0.16 s       0.08 s/window    6 %\n"
                  "  output        out\n") != std::string::npos);
  timing.overlapping = true;
  summary.setTiming(timing);
  CHECK(summary.format("fsi", 2, 3.0, "out", "finished")
            .find("waiting/transfer 6 % (parallel scheme: the solves overlap, so the shares may add up to more "
                  "than 100 %)\n") != std::string::npos);
  // Without a timing line (a run that failed midway) there is no split.
  RunSummary failed;
  CHECK(failed.format("fsi", 2, 3.0, "out", "FAILED").find("time split") == std::string::npos);
}

TEST_CASE("isErrorLine picks the lines --quiet keeps", "[launcher][ErrorLine]") {
  CHECK(isErrorLine("[Fluid:0] error: mesh Fluid-Nodes has no vertices"));
  CHECK(isErrorLine("Error: cannot open file"));
  CHECK(isErrorLine("FATAL: out of memory"));
  CHECK(isErrorLine("terminate called after throwing an instance of 'std::bad_alloc'"));
  CHECK_FALSE(isErrorLine("[Fluid:0] info: residual error 1e-3"));
  CHECK_FALSE(isErrorLine("[Fluid:0] warning: slow convergence"));
  CHECK_FALSE(isErrorLine(""));
}
