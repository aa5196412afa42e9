#include "common/fem/XdmfWriter.hpp"

#include "common/Error.hpp"

#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace systole::fem {
namespace {

int xdmfCode(CellType linear) {
  switch (linear) {
  case CellType::Tri3: return 4;
  case CellType::Quad4: return 5;
  case CellType::Tet4: return 6;
  case CellType::Hex8: return 9;
  default: return 0;
  }
}

std::string xdmfName(CellType linear) {
  switch (linear) {
  case CellType::Tri3: return "Triangle";
  case CellType::Quad4: return "Quadrilateral";
  case CellType::Tet4: return "Tetrahedron";
  case CellType::Hex8: return "Hexahedron";
  default: return "Mixed";
  }
}

template <class T>
void writeDataset(hid_t file, const std::string& name, hid_t type, const std::vector<T>& data,
                  hsize_t rows, hsize_t cols, const std::string& path) {
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t set = H5Dcreate2(file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = set < 0 ? -1 : H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  if (set >= 0) H5Dclose(set);
  H5Sclose(space);
  if (status < 0) throw Error(path + ": cannot write dataset " + name);
}

} // namespace

XdmfWriter::XdmfWriter(std::string base, const Mesh& mesh)
    : base_(std::move(base)), nodeCount_(mesh.nodeCount()) {
  const auto parent = std::filesystem::path(base_).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  h5Name_ = std::filesystem::path(base_ + ".h5").filename().string();
  const std::string h5Path = base_ + ".h5";
  const hid_t file = H5Fcreate(h5Path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) throw Error(h5Path + ": cannot create the HDF5 file");
  writeDataset(file, "/geometry", H5T_NATIVE_DOUBLE, mesh.coordinates, nodeCount_, 3, h5Path);

  const bool single = mesh.cells.size() == 1;
  std::vector<int> topology;
  for (const auto& block : mesh.cells) {
    const CellType linear = linearTypeOf(block.type);
    const int corners = cornerCountOf(block.type);
    for (int c = 0; c < block.size(); ++c) {
      if (!single) topology.push_back(xdmfCode(linear));
      topology.insert(topology.end(), block.cell(c), block.cell(c) + corners);
    }
    cellCount_ += block.size();
    nodesPerCell_ = corners;
    topologyType_ = single ? xdmfName(linear) : "Mixed";
  }
  topologySize_ = static_cast<int>(topology.size());
  if (single)
    writeDataset(file, "/topology", H5T_NATIVE_INT, topology, cellCount_, nodesPerCell_, h5Path);
  else
    writeDataset(file, "/topology", H5T_NATIVE_INT, topology, topology.size(), 1, h5Path);
  H5Fclose(file);
  rewriteXml();
}

void XdmfWriter::write(double time, const std::vector<PointField>& fields) {
  const std::string h5Path = base_ + ".h5";
  const hid_t file = H5Fopen(h5Path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) throw Error(h5Path + ": cannot reopen the HDF5 file");
  Step step{time, {}};
  const int index = static_cast<int>(steps_.size());
  for (const auto& field : fields) {
    const int written = field.components == 1 ? 1 : 3;
    std::vector<double> data(static_cast<std::size_t>(nodeCount_) * written, 0.0);
    for (int n = 0; n < nodeCount_; ++n)
      for (int k = 0; k < field.components; ++k)
        data[n * written + k] = (*field.values)[n * field.components + k];
    writeDataset(file, "/step" + std::to_string(index) + "_" + field.name, H5T_NATIVE_DOUBLE,
                 data, nodeCount_, written, h5Path);
    step.fields.push_back({field.name, written});
  }
  H5Fclose(file);
  steps_.push_back(std::move(step));
  rewriteXml();
}

void XdmfWriter::rewriteXml() const {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
      << "<Grid Name=\"series\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  auto grid = [&](const Step* step) {
    xml << "<Grid Name=\"mesh\" GridType=\"Uniform\">\n";
    if (step) xml << "<Time Value=\"" << step->time << "\"/>\n";
    xml << "<Topology TopologyType=\"" << topologyType_ << "\" NumberOfElements=\"" << cellCount_
        << "\"";
    if (topologyType_ != "Mixed") xml << " NodesPerElement=\"" << nodesPerCell_ << "\"";
    xml << ">\n<DataItem Format=\"HDF\" NumberType=\"Int\" Dimensions=\"";
    if (topologyType_ != "Mixed") xml << cellCount_ << " " << nodesPerCell_;
    else xml << topologySize_;
    xml << "\">" << h5Name_ << ":/topology</DataItem>\n</Topology>\n"
        << "<Geometry GeometryType=\"XYZ\">\n<DataItem Format=\"HDF\" Precision=\"8\" Dimensions=\""
        << nodeCount_ << " 3\">" << h5Name_ << ":/geometry</DataItem>\n</Geometry>\n";
    if (step) {
      const int index = static_cast<int>(step - steps_.data());
      for (const auto& [name, components] : step->fields) {
        xml << "<Attribute Name=\"" << name << "\" AttributeType=\""
            << (components == 1 ? "Scalar" : "Vector") << "\" Center=\"Node\">\n"
            << "<DataItem Format=\"HDF\" Precision=\"8\" Dimensions=\"" << nodeCount_ << " "
            << components << "\">" << h5Name_ << ":/step" << index << "_" << name
            << "</DataItem>\n</Attribute>\n";
      }
    }
    xml << "</Grid>\n";
  };
  if (steps_.empty()) grid(nullptr);
  for (const auto& step : steps_) grid(&step);
  xml << "</Grid>\n</Domain>\n</Xdmf>\n";
  std::ofstream out(base_ + ".xdmf");
  out << xml.str();
  if (!out) throw Error(base_ + ".xdmf: cannot write");
}

} // namespace systole::fem
