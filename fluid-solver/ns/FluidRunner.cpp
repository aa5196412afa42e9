#include "fluid-solver/ns/FluidRunner.hpp"

#include "common/Error.hpp"
#include "common/fem/Mesh.hpp"
#include "common/fem/PetscSession.hpp"
#include "common/fem/WatchPoints.hpp"
#include "common/fem/XdmfWriter.hpp"
#include "fluid-solver/ns/ForceWriter.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace systole::fluid::ns {

FluidRunner::FluidRunner(const FluidSceneSettings& settings)
    : FluidRunner(settings, readGmshFile(settings.meshPath)) {}

FluidRunner::FluidRunner(const FluidSceneSettings& settings, FluidMesh mesh) : settings_(settings) {
  // MUMPS is the faster choice on 2D meshes, for Taylor–Hood's Newton steps lagged
  // (bench/fluid/coupled2d.cpp); on 3D ones the field split for Taylor–Hood and ILU for the
  // stabilized element (bench/fluid).
  const bool p1 = settings_.flow.element == FlowElement::StabilizedP1;
  if (!settings_.linearSolverGiven)
    settings_.flow.linear.kind = mesh.dim == 2 ? (p1 ? LinearSolverKind::Direct : LinearSolverKind::LaggedLu)
                                 : p1          ? LinearSolverKind::Ilu
                                               : LinearSolverKind::FieldSplit;
  solver_ = std::make_unique<NavierStokesSolver>(std::move(mesh), settings_.flow);
  const FluidMesh& reference = solver_->mesh();
  motion_ = std::make_unique<MeshMotion>(reference, settings_.motion);
  interfaceGroup_ = !settings_.interfaceGroup.empty() ? settings_.interfaceGroup
                    : settings_.wallMotion           ? settings_.wallMotion->group
                                                     : std::string();
  if (!interfaceGroup_.empty()) interface_ = reference.boundaryVertices(interfaceGroup_);
  ForceWriter::check(settings_.forces, *solver_);
  displacement_ = Eigen::Matrix3Xd::Zero(3, reference.vertexCount());
  boundary_ = displacement_;
  quality_ = measureQuality(reference, reference.points);

  // Every rank holds the whole state (NavierStokesSolver.hpp): rank 0 alone writes the output.
  if (!settings_.forces.empty() && fem::worldRank() == 0)
    forces_ = std::make_unique<ForceWriter>(settings_.outputDir, settings_.forces);
  if ((settings_.outputEvery > 0 || !settings_.watchPoints.empty()) && fem::worldRank() == 0) {
    std::filesystem::create_directories(settings_.outputDir);
    outputMesh_ = std::make_unique<fem::Mesh>(reference.linearMesh());
    const auto& out = *outputMesh_;
    if (settings_.outputEvery > 0)
      fields_ = std::make_unique<fem::XdmfWriter>(settings_.outputDir + "/fluid", out);
    if (!settings_.watchPoints.empty()) {
      std::vector<fem::WatchPoint> points;
      for (const auto& [name, x] : settings_.watchPoints) points.push_back({name, {x[0], x[1], x[2]}});
      std::vector<std::string> columns{"ux", "uy"};
      if (reference.dim == 3) columns.push_back("uz");
      columns.push_back("p");
      watch_ = std::make_unique<fem::WatchPointWriter>(settings_.outputDir, out, points, columns);
    }
  }
}

FluidRunner::~FluidRunner() = default;

std::vector<double> FluidRunner::interfaceCoordinates() const {
  std::vector<double> coordinates;
  for (int v : interface_)
    for (int c = 0; c < 3; ++c) coordinates.push_back(solver_->mesh().points(c, v));
  return coordinates;
}

void FluidRunner::setInterfaceDisplacement(const std::vector<double>& values) {
  if (values.size() != 3 * interface_.size())
    throw DataError("fluid interface: " + std::to_string(values.size()) + " displacement values "
                    "for " + std::to_string(interface_.size()) + " vertices, expected 3 per vertex");
  for (std::size_t k = 0; k < interface_.size(); ++k)
    for (int c = 0; c < solver_->mesh().dim; ++c) boundary_(c, interface_[k]) = values[3 * k + c];
}

void FluidRunner::applyWallMotion(double t) {
  if (!settings_.wallMotion) return;
  const auto& mesh = solver_->mesh();
  for (int v : interface_)
    boundary_.col(v) = settings_.wallMotion->at(mesh.points.col(v), mesh.dim, t);
}

StepReport FluidRunner::step(double dt) {
  const auto& mesh = solver_->mesh();
  Eigen::Matrix3Xd vertices = solver_->state().vertices;
  Eigen::Matrix3Xd next = displacement_;
  if (!interface_.empty()) {
    next = motion_->solve(boundary_, displacement_, &motionReport_);
    vertices = mesh.points + next;
    quality_ = measureQuality(mesh, vertices);
    std::ostringstream where;
    where << "at step " << solver_->state().step + 1 << " (t = " << solver_->state().time + dt
          << " s)";
    requirePositiveVolumes(quality_, where.str());
  }
  const StepReport report = solver_->step(dt, vertices);
  displacement_ = next;
  return report;
}

std::vector<double> FluidRunner::interfacePressure() const {
  std::vector<double> p;
  for (int v : interface_) p.push_back(solver_->state().pressure[v]);
  return p;
}

std::vector<int> FluidRunner::interfaceFacets() const {
  if (interface_.empty()) return {};
  const auto& mesh = solver_->mesh();
  const auto& x = mesh.points; // orientation survives any motion that inverts no cell
  const auto& facets = mesh.boundary(interfaceGroup_);
  const auto& fluidSide = solver_->fluidSideVertices(interfaceGroup_);
  auto position = [&](int vertex) {
    return static_cast<int>(std::lower_bound(interface_.begin(), interface_.end(), vertex) -
                            interface_.begin());
  };
  std::vector<int> result;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    std::array<int, 3> v = facets[f];
    const Eigen::Vector3d a = x.col(v[0]), b = x.col(v[1]);
    const Eigen::Vector3d normal = mesh.dim == 2 ? Eigen::Vector3d(b.y() - a.y(), a.x() - b.x(), 0)
                                                 : Eigen::Vector3d((b - a).cross(x.col(v[2]) - a));
    // The fluid lies on the side of the cell's opposite vertex: the normal must point away.
    if (normal.dot(x.col(fluidSide[f]) - a) > 0) std::swap(v[0], v[1]);
    for (int k = 0; k < mesh.dim; ++k) result.push_back(position(v[k]));
  }
  return result;
}

std::vector<double> FluidRunner::interfaceForce() const {
  // Nodal forces of the residual; (P2) each edge node's shared equally by its two vertices.
  const auto& space = solver_->space();
  const Eigen::Matrix3Xd nodal = solver_->nodalForces();
  std::vector<double> force(3 * interface_.size(), 0.0);
  auto add = [&](int vertex, const Eigen::Vector3d& f) {
    const auto k = std::lower_bound(interface_.begin(), interface_.end(), vertex) - interface_.begin();
    for (int c = 0; c < 3; ++c) force[3 * k + c] += f[c];
  };
  for (int node : space.groupNodes(interfaceGroup_)) {
    if (node < space.vertexCount()) {
      add(node, nodal.col(node));
    } else {
      const auto [a, b] = space.edgeVertices(node);
      add(a, 0.5 * nodal.col(node));
      add(b, 0.5 * nodal.col(node));
    }
  }
  return force;
}

std::vector<double> FluidRunner::interfaceTraction() const {
  // Each vertex's share of the interface measure: 1/d of each facet it bounds, current mesh.
  const auto& mesh = solver_->mesh();
  const Eigen::Matrix3Xd& x = solver_->state().vertices;
  std::vector<double> area(interface_.size(), 0.0);
  for (const auto& facet : mesh.boundary(interfaceGroup_)) {
    const double measure =
        mesh.dim == 2 ? (x.col(facet[1]) - x.col(facet[0])).norm()
                      : 0.5 * (x.col(facet[1]) - x.col(facet[0])).cross(x.col(facet[2]) - x.col(facet[0])).norm();
    for (int k = 0; k < mesh.dim; ++k)
      area[std::lower_bound(interface_.begin(), interface_.end(), facet[k]) - interface_.begin()] +=
          measure / mesh.dim;
  }
  std::vector<double> traction = interfaceForce();
  for (std::size_t k = 0; k < interface_.size(); ++k)
    for (int c = 0; c < 3; ++c) traction[3 * k + c] = area[k] > 0 ? traction[3 * k + c] / area[k] : 0.0;
  return traction;
}

std::vector<double> FluidRunner::interfaceData() const {
  switch (settings_.interfaceData) {
  case InterfaceData::Traction: return interfaceTraction();
  case InterfaceData::Force: return interfaceForce();
  case InterfaceData::Pressure: break;
  }
  return interfacePressure();
}

void FluidRunner::restore(const Checkpoint& c) {
  solver_->setState(c.flow);
  displacement_ = c.displacement;
  boundary_ = c.boundary;
}

void FluidRunner::writeOutput() {
  const auto& state = solver_->state();
  const int d = solver_->mesh().dim, n = solver_->mesh().vertexCount();
  if (watch_) {
    std::vector<double> values;
    for (int v = 0; v < n; ++v) {
      for (int c = 0; c < d; ++c) values.push_back(state.velocity(c, v));
      values.push_back(state.pressure[v]);
    }
    watch_->write(state.time, values);
  }
  if (forces_ && state.step > 0) forces_->write(*solver_); // no residual before the first solve
  if (fields_ && state.step % settings_.outputEvery == 0) {
    std::vector<double> velocity, pressure(state.pressure.data(), state.pressure.data() + n),
        displacement;
    for (int v = 0; v < n; ++v)
      for (int c = 0; c < d; ++c) {
        velocity.push_back(state.velocity(c, v));
        displacement.push_back(displacement_(c, v));
      }
    fields_->write(state.time, {{"velocity", d, &velocity}, {"pressure", 1, &pressure},
                                {"mesh-displacement", d, &displacement}});
  }
}

} // namespace systole::fluid::ns
