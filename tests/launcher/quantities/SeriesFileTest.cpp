// Reading a run's CSV time series: what is read, and the exact note for each thing that is wrong.
#include "tests/launcher/TestSupport.hpp"
#include "quantities/SeriesFile.hpp"

#include <catch2/catch.hpp>

using namespace systole::quantities;
using systole::launcher::test::TempDir;
using systole::launcher::test::writeFile;

TEST_CASE("readSeries takes the time column and the named one", "[quantities][SeriesFile]") {
  TempDir dir;
  const std::string path = writeFile(dir.file("forces.csv"), "time, fx,fy ,fz\r\n0,1,2,3\r\n0.5,4,5,6\n\n1,7,8,9\n");
  const SeriesRead read = readSeries(path, "fy");
  INFO(read.note);
  REQUIRE(read.series);
  CHECK(read.series->time == std::vector<double>{0, 0.5, 1});
  CHECK(read.series->value == std::vector<double>{2, 5, 8});
}

TEST_CASE("rows that go back in time replace the ones they repeat", "[quantities][SeriesFile]") {
  // A solver logging every coupling iteration: window 2 (t = 0.2) was computed three times.
  TempDir dir;
  const std::string path = writeFile(dir.file("f.csv"), "time,fx\n0.1,1\n0.2,5\n0.2,6\n0.15,9\n0.2,7\n0.3,8\n");
  const SeriesRead read = readSeries(path, "fx");
  REQUIRE(read.series);
  CHECK(read.series->time == std::vector<double>{0.1, 0.15, 0.2, 0.3});
  CHECK(read.series->value == std::vector<double>{1, 9, 7, 8});
}

TEST_CASE("readSeries names the file, the column and the columns it has", "[quantities][SeriesFile]") {
  TempDir dir;
  const std::string forces = writeFile(dir.file("forces.csv"), "time,fx,fy,fz\n0,1,2,3\n");
  CHECK(readSeries(forces, "fx2").note ==
        forces + " has no column 'fx2' (it has: time, fx, fy, fz); did you mean 'fx'?");
  CHECK(readSeries(forces, "lift").note == forces + " has no column 'lift' (it has: time, fx, fy, fz)");
  const std::string watch = writeFile(dir.file("watch.csv"), "window,t,Pressure\n1,0.1,3\n");
  CHECK(readSeries(watch, "Pressure").note == watch + " has no column 'time' (it has: window, t, Pressure)");
  CHECK(readSeries(dir.file("missing.csv"), "fx").note == "cannot read " + dir.file("missing.csv") +
                                                              ": No such file or directory (" + dir.path().string() +
                                                              " has forces.csv, watch.csv)");
  CHECK(readSeries(dir.file("fluid/forces.csv"), "fx").note ==
        "cannot read " + dir.file("fluid/forces.csv") + ": No such file or directory (there is no directory " +
            dir.file("fluid") + ")");
  CHECK(readSeries(writeFile(dir.file("empty.csv"), ""), "fx").note ==
        dir.file("empty.csv") + " is empty (no header line)");
  CHECK(readSeries(writeFile(dir.file("header.csv"), "time,fx\n"), "fx").note ==
        dir.file("header.csv") + " has no rows (only its header)");
}

TEST_CASE("readSeries names the line of a cell it cannot use", "[quantities][SeriesFile]") {
  TempDir dir;
  const std::string bad = writeFile(dir.file("bad.csv"), "time,fx,fy\n0,1,2\n0.1,abc,3\n");
  CHECK(readSeries(bad, "fx").note == bad + ":3: column 'fx' is not a number: 'abc'");
  CHECK(readSeries(bad, "fy").series.has_value()); // only the columns used are read
  const std::string nan = writeFile(dir.file("nan.csv"), "time,fx\n0,1\n0.1,nan\n");
  CHECK(readSeries(nan, "fx").note == nan + ":3: column 'fx' is nan");
  const std::string short_ = writeFile(dir.file("short.csv"), "time,fx,fy\n0,1,2\n0.1,3\n");
  CHECK(readSeries(short_, "fx").note == short_ + ":3: 2 cells, the header has 3");
}
