#include "solid-solver/SolidFeParticipant.hpp"

#include "common/Error.hpp"
#include "common/runtime/CoupledRun.hpp"
#include "solid-solver/fe/SolidFeCase.hpp"
#include "systole/Participant.hpp"

namespace systole::solid {
namespace {

class CoupledSolid : public runtime::CoupledModel {
public:
  CoupledSolid(SolidFeCase& problem, int load, int writeDimension, bool writeDelta)
      : problem_(problem), integrator_(problem.integrator()), load_(load),
        nodes_(problem.model().surfaceLoad(load).nodes), writeDimension_(writeDimension),
        writeDelta_(writeDelta), checkpoint_(integrator_.state()), windowStart_(integrator_.state().u) {}

  void save() override { checkpoint_ = integrator_.state(); }
  void restore() override { integrator_.restore(checkpoint_); }
  std::string inputName() const override { return dataNameOf(problem_.settings().readData); }
  void setInputs(const std::vector<double>& read, double, double) override {
    auto& load = problem_.model().surfaceLoad(load_);
    const int per = load.valuesPerNode(problem_.model().dimension());
    const std::size_t readDimension = read.size() / nodes_.size();
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      for (int k = 0; k < per; ++k) load.values[i * per + k] = read[i * readDimension + k];
  }
  void step(double dt) override { integrator_.step(dt); }
  std::vector<runtime::CouplingData> outputs() const override {
    const Eigen::VectorXd& u = integrator_.state().u;
    std::vector<runtime::CouplingData> result{{"Displacement", atNodes(u)}};
    if (writeDelta_) result.push_back({"DisplacementDelta", atNodes(u - windowStart_)});
    return result;
  }
  void windowComplete(bool) override {
    windowStart_ = integrator_.state().u;
    problem_.writeOutput(++outputs_);
  }

private:
  // The nodal vector `u` at the interface nodes, writeDimension_ values each (zeros past the
  // mesh's dimension).
  std::vector<double> atNodes(const Eigen::VectorXd& u) const {
    const int dim = problem_.model().dimension();
    std::vector<double> out(nodes_.size() * writeDimension_, 0.0);
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      for (int k = 0; k < writeDimension_ && k < dim; ++k) out[i * writeDimension_ + k] = u[nodes_[i] * dim + k];
    return out;
  }

  SolidFeCase& problem_;
  TimeIntegrator& integrator_;
  int load_;
  std::vector<int> nodes_;
  int writeDimension_;
  bool writeDelta_;
  SolidState checkpoint_;
  Eigen::VectorXd windowStart_; // DisplacementDelta's reference
  int outputs_ = 0;
};

// The interface's faces, for nearest-projection and pressure-to-force: its facets as linear
// pieces over the vertices (edges in 2D, triangles and quads in 3D), normals out of the solid.
void registerFaces(Participant& participant, const std::string& mesh, const SurfacePieces& pieces,
                   const std::vector<VertexID>& ids) {
  auto mapped = [&](const auto& faces) {
    std::vector<VertexID> result;
    for (const auto& face : faces)
      for (int v : face) result.push_back(ids[v]);
    return result;
  };
  if (!pieces.edges.empty()) participant.setMeshEdges(mesh, mapped(pieces.edges));
  if (!pieces.triangles.empty()) participant.setMeshTriangles(mesh, mapped(pieces.triangles));
  if (!pieces.quads.empty()) participant.setMeshQuads(mesh, mapped(pieces.quads));
}

} // namespace

void runSolidFeCoupled(const runtime::SolverRun& run, const SolidFeSettings& settings) {
  SolidFeCase problem(settings);
  auto& model = problem.model();
  const int dim = model.dimension();
  const SurfaceLoadKind kind = settings.readData;
  // Pressure and Traction act on the deformed surface (the reference one for linear-elastic).
  const int load = model.addSurfaceLoad(settings.interfaceGroup, kind, !settings.material.geometricallyLinear(),
                                        std::vector<double>(kind == SurfaceLoadKind::Pressure ? 1 : dim, 0.0));
  problem.recordInterfaceLoad(load);
  const std::vector<int> nodes = model.surfaceLoad(load).nodes;
  std::vector<double> coordinates(3 * nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (int k = 0; k < 3; ++k) coordinates[3 * i + k] = model.mesh().coordinates[3 * nodes[i] + k];

  const std::string& mesh = run.entry.mesh;
  Participant participant(run.args.participant, run.args.scene);
  std::vector<VertexID> ids(nodes.size());
  participant.setMeshVertices(mesh, coordinates, ids);
  registerFaces(participant, mesh, model.surfacePieces(load), ids);
  const std::string readName = dataNameOf(kind);
  const int per = model.surfaceLoad(load).valuesPerNode(dim);
  if (participant.getDataDimensions(mesh, readName) < per)
    throw ConfigError(run.args.scene + ": " + readName + " must have " + std::to_string(per) + " components");
  CoupledSolid coupled(problem, load, participant.getDataDimensions(mesh, "Displacement"),
                       participant.writesData(mesh, "DisplacementDelta"));
  problem.writeOutput(0);
  runtime::runCoupled(participant, coupled, mesh, ids);
}

} // namespace systole::solid
