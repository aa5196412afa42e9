#pragma once
// One fluid participant's run, without the coupling library: the mesh, the Navier–Stokes solver,
// the mesh motion, the mesh-quality check of every step and the output. systole-fluid drives it
// either from the coupler (Displacement in, Pressure, Traction or Force out; FluidRunLoops.hpp)
// or standalone with a prescribed wall motion.
#include "fluid-solver/ns/FluidSceneSettings.hpp"
#include "fluid-solver/ns/MeshMotion.hpp"
#include "fluid-solver/ns/MeshQuality.hpp"
#include "fluid-solver/ns/NavierStokesSolver.hpp"

#include <memory>
#include <string>
#include <vector>

namespace systole::fem {
class XdmfWriter;
class WatchPointWriter;
class Mesh;
}

namespace systole::fluid::ns {

class ForceWriter;

class FluidRunner {
public:
  /// Reads the mesh from settings.meshPath.
  explicit FluidRunner(const FluidSceneSettings& settings);
  /// On a mesh already in memory (settings.meshPath unused). Both throw ConfigError for an
  /// output.forces group the mesh does not have or that is no wall (ForceWriter::check).
  FluidRunner(const FluidSceneSettings& settings, FluidMesh mesh);
  ~FluidRunner();

  NavierStokesSolver& solver() { return *solver_; }
  const NavierStokesSolver& solver() const { return *solver_; }
  const FluidSceneSettings& settings() const { return settings_; }

  /// Vertices of the interface group (sorted) and their reference coordinates, 3 per vertex.
  const std::vector<int>& interfaceVertices() const { return interface_; }
  std::vector<double> interfaceCoordinates() const;
  /// The interface group's facets as indices into interfaceVertices(): 2 per edge (2D) or 3 per
  /// triangle (3D), ordered so that the right-hand-rule normal points out of the fluid (into the
  /// wall, the way the fluid's pressure pushes): for an edge a→b, (b − a) × e_z; for a triangle
  /// a, b, c, (b − a) × (c − a).
  std::vector<int> interfaceFacets() const;
  /// The interface displacement from the reference mesh at the end of the next step, 3 per
  /// interface vertex.
  void setInterfaceDisplacement(const std::vector<double>& values);
  /// The prescribed wall motion of the scene at time t (standalone runs).
  void applyWallMotion(double t);

  /// Moves the mesh, checks its quality (DataError naming step and cell when inverted), solves.
  StepReport step(double dt);
  const MeshQuality& quality() const { return quality_; }
  const MeshMotionReport& motionReport() const { return motionReport_; }

  /// Pressure at each interface vertex [Pa] (the P1 vertex value).
  std::vector<double> interfacePressure() const;
  /// Force of the fluid on the wall per interface vertex, 3 per vertex [N; N/m in 2D]: the nodal
  /// forces of the residual, a Taylor–Hood edge node's shared equally by the edge's two vertices.
  /// Their sum is solver().force({group}) up to round-off.
  std::vector<double> interfaceForce() const;
  /// interfaceForce() over each vertex's share of the interface length/area in the current
  /// (deformed) configuration [Pa], 3 per vertex.
  std::vector<double> interfaceTraction() const;
  /// What settings().interfaceData asks for: one of the three above.
  std::vector<double> interfaceData() const;

  struct Checkpoint {
    FlowState flow;
    Eigen::Matrix3Xd displacement, boundary;
  };
  Checkpoint checkpoint() const { return {solver_->state(), displacement_, boundary_}; }
  void restore(const Checkpoint& c);

  /// Fields (XDMF + HDF5) every `output.every` steps, watch points at every call and, after the
  /// first step, the output.forces rows.
  void writeOutput();

private:
  FluidSceneSettings settings_;
  std::unique_ptr<NavierStokesSolver> solver_;
  std::unique_ptr<MeshMotion> motion_;
  std::string interfaceGroup_; // the coupled interface, or the standalone wall-motion group
  std::vector<int> interface_;
  Eigen::Matrix3Xd displacement_; // current, all vertices
  Eigen::Matrix3Xd boundary_;     // target at the next step, read at prescribed vertices
  MeshQuality quality_;
  MeshMotionReport motionReport_;
  std::unique_ptr<fem::Mesh> outputMesh_;
  std::unique_ptr<fem::XdmfWriter> fields_;
  std::unique_ptr<fem::WatchPointWriter> watch_;
  std::unique_ptr<ForceWriter> forces_;
};

} // namespace systole::fluid::ns
