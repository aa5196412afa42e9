#pragma once
// Time series of point fields on a mesh, as XDMF 3 (XML, opened by ParaView with the "Xdmf3
// Reader") referencing one HDF5 file. Cells are written by their corner nodes (Tri6 as Tri3, ...);
// point data covers every node. The .xdmf is rewritten after each step, so a run that stops
// early leaves a readable file.
#include "common/fem/Mesh.hpp"

#include <string>
#include <vector>

namespace systole::fem {

struct PointField {
  std::string name;
  int components = 1;                 ///< 1 (scalar) or the mesh dimension (vector)
  const std::vector<double>* values;  ///< nodeCount × components, node-major
};

class XdmfWriter {
public:
  /// Writes `<base>.h5` (geometry and topology now) and `<base>.xdmf`. Throws Error when the
  /// files cannot be created (naming the path).
  XdmfWriter(std::string base, const Mesh& mesh);
  /// Appends one time step. Vectors of plane meshes are padded to 3 components.
  void write(double time, const std::vector<PointField>& fields);

private:
  void rewriteXml() const;
  std::string base_, h5Name_;
  int nodeCount_ = 0, cellCount_ = 0, topologySize_ = 0;
  std::string topologyType_;
  int nodesPerCell_ = 0;
  struct Step {
    double time;
    std::vector<std::pair<std::string, int>> fields; // name, components as written
  };
  std::vector<Step> steps_;
};

} // namespace systole::fem
