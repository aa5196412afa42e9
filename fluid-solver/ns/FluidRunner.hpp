#pragma once
// One fluid participant's run, without the coupling library: the mesh, the Navier–Stokes solver,
// the mesh motion, the mesh-quality check of every step and the output. systole-fluid drives it
// either from the coupler (Displacement in, Pressure or Traction out) or standalone with a
// prescribed wall motion.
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

class FluidRunner {
public:
  explicit FluidRunner(const FluidSceneSettings& settings);
  ~FluidRunner();

  NavierStokesSolver& solver() { return *solver_; }
  const NavierStokesSolver& solver() const { return *solver_; }
  const FluidSceneSettings& settings() const { return settings_; }

  /// Vertices of the interface group (sorted) and their reference coordinates, 3 per vertex.
  const std::vector<int>& interfaceVertices() const { return interface_; }
  std::vector<double> interfaceCoordinates() const;
  /// The interface displacement from the reference mesh at the end of the next step, 3 per
  /// interface vertex.
  void setInterfaceDisplacement(const std::vector<double>& values);
  /// The prescribed wall motion of the scene at time t (standalone runs).
  void applyWallMotion(double t);

  /// Moves the mesh, checks its quality (DataError naming step and cell when inverted), solves.
  StepReport step(double dt);
  const MeshQuality& quality() const { return quality_; }
  const MeshMotionReport& motionReport() const { return motionReport_; }

  /// Pressure at each interface vertex [Pa].
  std::vector<double> interfacePressure() const;
  /// Traction (force per area) of the fluid on the wall at each interface vertex, 3 per vertex.
  std::vector<double> interfaceTraction() const;

  struct Checkpoint {
    FlowState flow;
    Eigen::Matrix3Xd displacement, boundary;
  };
  Checkpoint checkpoint() const { return {solver_->state(), displacement_, boundary_}; }
  void restore(const Checkpoint& c);

  /// Fields (XDMF + HDF5) every `output.every` steps and watch points every step.
  void writeOutput();

private:
  FluidSceneSettings settings_;
  std::unique_ptr<NavierStokesSolver> solver_;
  std::unique_ptr<MeshMotion> motion_;
  std::vector<int> interface_;
  Eigen::Matrix3Xd displacement_; // current, all vertices
  Eigen::Matrix3Xd boundary_;     // target at the next step, read at prescribed vertices
  MeshQuality quality_;
  MeshMotionReport motionReport_;
  std::unique_ptr<fem::Mesh> outputMesh_;
  std::unique_ptr<fem::XdmfWriter> fields_;
  std::unique_ptr<fem::WatchPointWriter> watch_;
};

} // namespace systole::fluid::ns
