// XDMF/HDF5 and watch-point output: files exist, the XML references the written datasets, and the
// HDF5 data read back equals what was written.
#include "common/fem/GmshMesh.hpp"
#include "common/fem/WatchPoints.hpp"
#include "common/fem/XdmfWriter.hpp"

#include "tests/support/Csv.hpp"

#include <catch2/catch.hpp>
#include <gmsh.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace systole::fem;

TEST_CASE("XDMF time series and watch points are written and read back") {
  ensureGmsh();
  gmsh::clear();
  gmsh::model::add("box");
  gmsh::model::occ::addBox(0, 0, 0, 1, 1, 1);
  gmsh::model::occ::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMax", 0.5);
  gmsh::option::setNumber("Mesh.RecombineAll", 0); // options outlive gmsh::clear()
  gmsh::model::mesh::generate(3);
  gmsh::model::mesh::setOrder(2);
  const Mesh mesh = meshFromGmshModel("box");
  gmsh::clear();
  const auto dir = std::filesystem::temp_directory_path() / "systole-fem-output";
  std::filesystem::remove_all(dir);
  std::vector<double> u(3 * mesh.nodeCount());
  {
    XdmfWriter writer((dir / "fields").string(), mesh);
    WatchPointWriter watch(dir.string(), mesh, {{"corner", {1, 1, 1}}}, {"ux", "uy", "uz"});
    CHECK(watch.distanceOf(0) < 1e-12);
    for (int step = 0; step < 2; ++step) {
      for (int n = 0; n < mesh.nodeCount(); ++n)
        for (int k = 0; k < 3; ++k) u[3 * n + k] = (step + 1) * mesh.point(n)[k];
      writer.write(0.5 * step, {{"displacement", 3, &u}});
      watch.write(0.5 * step, u);
    }
  }
  std::ifstream xml(dir / "fields.xdmf");
  std::stringstream text;
  text << xml.rdbuf();
  CHECK(text.str().find("fields.h5:/step1_displacement") != std::string::npos);
  CHECK(text.str().find("TopologyType=\"Tetrahedron\"") != std::string::npos);

  const hid_t file = H5Fopen((dir / "fields.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(file >= 0);
  const hid_t set = H5Dopen2(file, "/step1_displacement", H5P_DEFAULT);
  std::vector<double> back(u.size());
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, back.data());
  H5Dclose(set);
  H5Fclose(file);
  CHECK(back == u);

  const auto csv = systole::test::readCsvCells((dir / "watch-corner.csv").string());
  CHECK(csv.header == std::vector<std::string>{"time", "ux", "uy", "uz"});
  REQUIRE(csv.rows.size() == 2);
  CHECK(csv.rows[1] == std::vector<std::string>{"0.5", "2", "2", "2"});
  std::filesystem::remove_all(dir);
}
