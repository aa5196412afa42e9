// watch-<name>.csv: the values at the vertex nearest to a point, per window: on the writer's mesh
// what readers get (sent), on a reader's mesh that mapped.
#include "coupler/io/WatchPoints.hpp"
#include "coupler/mapping/NearestNeighborMapping.hpp"
#include "common/Error.hpp"
#include "tests/support/Csv.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace systole;

namespace {

mesh::Mesh line(const std::string& name, const std::string& owner, std::vector<double> xs) {
  mesh::Mesh m;
  m.name = name;
  m.owner = owner;
  for (double x : xs) m.coordinates.insert(m.coordinates.end(), {x, 0.0, 0.0});
  return m;
}

scheme::CouplingData exchange(const std::string& data, int dimension, const mesh::Mesh& from,
                              const mesh::Mesh& to) {
  scheme::CouplingData d;
  d.settings.data = d.settings.readData = data;
  d.settings.dimension = d.settings.readDimension = dimension;
  d.settings.from = from.owner;
  d.settings.fromMesh = from.name;
  d.settings.to = to.owner;
  d.settings.toMesh = to.name;
  d.source = &from;
  d.target = &to;
  d.mapping = std::make_unique<mapping::NearestNeighborMapping>();
  d.mapping->compute(from, to);
  d.allocate();
  return d;
}

struct Run {
  std::string dir = (std::filesystem::temp_directory_path() / "systole-watch-test").string();
  mesh::Mesh fluid = line("Fluid-Mesh", "Fluid", {0.0, 1.0, 2.0});
  mesh::Mesh solid = line("Solid-Mesh", "Solid", {0.1, 1.9});
  std::vector<scheme::CouplingData> data;
  std::map<std::string, const mesh::Mesh*> meshes{{"Fluid-Mesh", &fluid}, {"Solid-Mesh", &solid}};
  Run() {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    data.push_back(exchange("Pressure", 1, fluid, solid));
    data.push_back(exchange("Displacement", 3, solid, fluid));
  }
  ~Run() { std::filesystem::remove_all(dir); }
};

config::OutputSettings watching(std::vector<config::WatchPoint> points) {
  config::OutputSettings out;
  out.watch = std::move(points);
  return out;
}

} // namespace

TEST_CASE("a watch point records every exchange on its mesh at the nearest vertex", "[io][watch]") {
  Run run;
  io::WatchPoints watch(watching({{"tip", "Fluid-Mesh", {1.8, 0.2, 0.0}}, {"base", "Solid-Mesh", {0.0, 0.0, 0.0}}}),
                        run.dir, run.data, run.meshes);
  run.data[0].sent << 10.0, 11.0, 12.0;          // Pressure on the fluid's 3 vertices
  run.data[1].sent << 1, 2, 3, 4, 5, 6;          // Displacement on the solid's 2 vertices
  watch.write(0, 0.1);
  run.data[0].sent << 20.0, 21.0, 22.0;
  watch.write(1, 0.2);

  // The tip: the fluid's vertex x = 2 (nearest to 1.8); Pressure written there, Displacement
  // read there (mapped from the solid's vertex x = 1.9).
  const test::CsvTable tip = test::readCsvRows(run.dir + "/watch-tip.csv");
  CHECK(tip.header == std::vector<std::string>{"window", "time", "Pressure", "Displacement_x",
                                               "Displacement_y", "Displacement_z"});
  REQUIRE(tip.rows.size() == 2);
  CHECK(tip.rows[0] == std::vector<double>{1, 0.1, 12, 4, 5, 6});
  CHECK(tip.rows[1] == std::vector<double>{2, 0.2, 22, 4, 5, 6});
  // The base: the solid's vertex x = 0.1; Pressure read (mapped from the fluid's x = 0).
  const test::CsvTable base = test::readCsvRows(run.dir + "/watch-base.csv");
  CHECK(base.header == std::vector<std::string>{"window", "time", "Pressure", "Displacement_x",
                                                "Displacement_y", "Displacement_z"});
  CHECK(base.rows.at(1) == std::vector<double>{2, 0.2, 20, 1, 2, 3});
}

TEST_CASE("a watch point's file that cannot be created is an error naming it", "[io][watch]") {
  Run run;
  const std::string missing = run.dir + "/no-such-dir";
  CHECK_THROWS_WITH(io::WatchPoints(watching({{"tip", "Fluid-Mesh", {0, 0, 0}}}), missing, run.data,
                                    run.meshes),
                    "cannot write " + missing + "/watch-tip.csv");
  // No watch points: nothing is written, and nothing needs the directory.
  io::WatchPoints none(watching({}), missing, run.data, run.meshes);
  CHECK_NOTHROW(none.write(0, 0.1));
  CHECK_FALSE(std::filesystem::exists(missing));
}
