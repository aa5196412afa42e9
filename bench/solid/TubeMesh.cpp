#include "bench/solid/TubeMesh.hpp"

#include <gmsh.h>

#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>
#include <vector>

namespace systole::bench {

double TubeCase::lameInnerDisplacement() const {
  // Plane strain: u(a) = p a (1+ν) [(1-2ν) a² + b²] / (E (b² - a²)).
  const double a = innerRadius, b = outerRadius, nu = poisson;
  return pressure * a * (1 + nu) * ((1 - 2 * nu) * a * a + b * b) / (youngModulus * (b * b - a * a));
}

namespace {

void writeNodeSet(std::ofstream& out, const std::string& name, const std::vector<std::size_t>& nodes) {
  out << "*NSET, NSET=" << name << "\n";
  for (std::size_t i = 0; i < nodes.size(); ++i)
    out << nodes[i] << ((i % 16 == 15 || i + 1 == nodes.size()) ? "\n" : ", ");
}

std::vector<std::size_t> groupNodes(int dim, int tag) {
  std::vector<std::size_t> nodes;
  std::vector<double> coordinates;
  gmsh::model::mesh::getNodesForPhysicalGroup(dim, tag, nodes, coordinates);
  return nodes;
}

// The quarter tube as a gmsh model (structured, recombined, extruded) with its physical groups;
// returns the tag of each surface group.
std::map<std::string, int> buildTubeModel(const TubeCase& c) {
  namespace geo = gmsh::model::geo;
  gmsh::model::add("tube");
  const double a = c.innerRadius, b = c.outerRadius;
  const int o = geo::addPoint(0, 0, 0), p0 = geo::addPoint(a, 0, 0), p1 = geo::addPoint(b, 0, 0);
  const int p2 = geo::addPoint(0, b, 0), p3 = geo::addPoint(0, a, 0);
  // Loop order fixes the order of the extruded side surfaces: y = 0, outer, x = 0, inner.
  const int symy = geo::addLine(p0, p1), outer = geo::addCircleArc(p1, o, p2);
  const int symx = geo::addLine(p2, p3), inner = geo::addCircleArc(p3, o, p0);
  const int loop = geo::addCurveLoop({symy, outer, symx, inner});
  const int face = geo::addPlaneSurface({loop});
  for (int line : {symy, symx}) geo::mesh::setTransfiniteCurve(line, c.radialCells + 1);
  for (int arc : {outer, inner}) geo::mesh::setTransfiniteCurve(arc, c.hoopCells + 1);
  geo::mesh::setTransfiniteSurface(face);
  geo::mesh::setRecombine(2, face);
  gmsh::vectorpair out;
  geo::extrude({{2, face}}, 0, 0, c.length, out, {c.axialCells}, {}, true);
  geo::synchronize();
  // out: top surface, volume, then the side surfaces in loop order.
  if (out.size() < 6) throw std::runtime_error("gmsh extrude returned too few entities");
  const std::vector<std::pair<std::string, gmsh::vectorpair::value_type>> groups{
      {"end0", {2, face}}, {"end1", out[0]}, {"symy", out[2]}, {"outer", out[3]},
      {"symx", out[4]}, {"inner", out[5]}};
  gmsh::model::addPhysicalGroup(3, {out[1].second}, 1);
  gmsh::model::setPhysicalName(3, 1, "wall");
  std::map<std::string, int> tagOf;
  int tag = 10;
  for (const auto& [name, entity] : groups) {
    gmsh::model::addPhysicalGroup(2, {entity.second}, ++tag);
    gmsh::model::setPhysicalName(2, tag, name);
    tagOf[name] = tag;
  }
  return tagOf;
}

// The meshed model's nodes (by tag) and Hex8 cells.
struct HexMesh {
  std::vector<double> xyz;
  std::map<std::size_t, const double*> point; // node tag → its coordinates in xyz
  std::vector<std::size_t> cellTags, cellNodes;
};

HexMesh readHexMesh() {
  HexMesh mesh;
  std::vector<std::size_t> nodeTags;
  std::vector<double> parametric;
  gmsh::model::mesh::getNodes(nodeTags, mesh.xyz, parametric);
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> cellTags, cellNodes;
  gmsh::model::mesh::getElements(types, cellTags, cellNodes, 3);
  if (types.size() != 1 || types[0] != 5) throw std::runtime_error("tube mesh is not all Hex8");
  for (std::size_t i = 0; i < nodeTags.size(); ++i) mesh.point[nodeTags[i]] = &mesh.xyz[3 * i];
  mesh.cellTags = std::move(cellTags[0]);
  mesh.cellNodes = std::move(cellNodes[0]);
  return mesh;
}

// The node nearest the case's watch point.
int watchNodeOf(const TubeCase& c, const HexMesh& mesh) {
  double best = 1e300;
  int watch = 0;
  for (const auto& [node, x] : mesh.point) {
    const double d = std::hypot(x[0] - c.watchX(), x[1], x[2] - c.watchZ());
    if (d < best) best = d, watch = static_cast<int>(node);
  }
  return watch;
}

// *DLOAD on every C3D8 face (CalculiX numbering) whose four nodes all lie on r = a.
void writeInnerPressure(std::ofstream& f, const TubeCase& c, const HexMesh& mesh) {
  static const int faces[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1},
                                  {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};
  const double a = c.innerRadius, tolerance = 1e-6 * a;
  f << "*DLOAD\n";
  for (std::size_t e = 0; e < mesh.cellTags.size(); ++e) {
    for (int s = 0; s < 6; ++s) {
      bool onInner = true;
      for (int k = 0; k < 4 && onInner; ++k) {
        const double* x = mesh.point.at(mesh.cellNodes[8 * e + faces[s][k]]);
        onInner = std::abs(std::hypot(x[0], x[1]) - a) < tolerance;
      }
      if (onInner) f << mesh.cellTags[e] << ", P" << s + 1 << ", " << c.pressure << "\n";
    }
  }
}

void writeCalculixInput(const std::string& inp, const std::string& msh, const TubeCase& c,
                        const HexMesh& mesh, std::map<std::string, int>& tagOf, int watchNode) {
  std::ofstream f(inp);
  if (!f) throw std::runtime_error(inp + ": cannot create");
  f.precision(17);
  f << "** systole-bench-solid: quarter tube wall, Hex8, written from the same gmsh mesh as " << msh << "\n";
  f << "*NODE, NSET=NALL\n";
  for (const auto& [node, x] : mesh.point) f << node << ", " << x[0] << ", " << x[1] << ", " << x[2] << "\n";
  // gmsh's Hex8 node order is CalculiX's C3D8 order (bottom face 1-4, top face 5-8).
  f << "*ELEMENT, TYPE=C3D8, ELSET=EALL\n";
  for (std::size_t e = 0; e < mesh.cellTags.size(); ++e) {
    f << mesh.cellTags[e];
    for (int k = 0; k < 8; ++k) f << ", " << mesh.cellNodes[8 * e + k];
    f << "\n";
  }
  writeNodeSet(f, "SYMX", groupNodes(2, tagOf["symx"]));
  writeNodeSet(f, "SYMY", groupNodes(2, tagOf["symy"]));
  std::vector<std::size_t> ends = groupNodes(2, tagOf["end0"]);
  for (std::size_t n : groupNodes(2, tagOf["end1"])) ends.push_back(n);
  writeNodeSet(f, "ENDS", ends);
  writeNodeSet(f, "WATCH", {static_cast<std::size_t>(watchNode)});
  f << "*BOUNDARY\nSYMX, 1, 1\nSYMY, 2, 2\nENDS, 3, 3\n";
  f << "*MATERIAL, NAME=SVK\n*ELASTIC\n" << c.youngModulus << ", " << c.poisson << "\n";
  f << "*SOLID SECTION, ELSET=EALL, MATERIAL=SVK\n";
  // Fixed increments (DIRECT): the same load steps as solid-fe.
  f << "*STEP, NLGEOM, INC=1000\n*STATIC, DIRECT\n" << 1.0 / c.loadSteps << ", 1.0\n";
  writeInnerPressure(f, c, mesh);
  f << "*NODE PRINT, NSET=WATCH\nU\n*END STEP\n";
  if (!f) throw std::runtime_error(inp + ": write failed");
}

} // namespace

TubeFiles writeTubeMeshes(const TubeCase& c, const std::string& msh, const std::string& inp) {
  auto tagOf = buildTubeModel(c);
  gmsh::model::mesh::generate(3);
  gmsh::write(msh);
  const HexMesh mesh = readHexMesh();
  TubeFiles files;
  files.nodes = static_cast<int>(mesh.point.size());
  files.cells = static_cast<int>(mesh.cellTags.size());
  files.watchNode = watchNodeOf(c, mesh);
  writeCalculixInput(inp, msh, c, mesh, tagOf, files.watchNode);
  return files;
}

} // namespace systole::bench
