// systole-solid: the solid participant.
//
//   systole-solid --scene FILE --participant NAME [--check]     coupled run (or check the scene)
//   systole-solid --standalone FILE [--participant NAME] [--output DIR]
//                                                               solid-fe alone, prescribed loads
// Under mpirun -np N, solid-fe partitions its cells over the N ranks (linear-solver: petsc).
//
// Models (participants.NAME.model):
//  - tube-wall-1d: the tube wall of the 1D elastic-tube benchmark. Reads Pressure, writes
//    CrossSectionLength (the cross-section area a(p) of the tube law, despite the
//    preCICE-inherited name). The wall's vertices are (x_i, r0, 0) listed outlet first: the fluid
//    lists the same x in the opposite order, so the coupler's mapping has real work to do.
//  - solid-fe: nonlinear finite elements on a gmsh mesh (solid-solver/fe). Coupled, its vertices
//    are the nodes of the `interface` group (its faces too: edges in 2D, triangles and quads in
//    3D, normals out of the solid); it reads settings.read-data there and writes Displacement, and
//    DisplacementDelta (the change since the window's start) when an exchange carries it.
//    read-data: Pressure [Pa] (follower, -p n da on the deformed surface), Traction [Pa] (a
//    Cauchy traction: force per DEFORMED area, ∫ N t da, as a fluid writes it) or Force [N; N/m
//    in 2D] (nodal forces added as they are, e.g. from convert: pressure-to-force). The scene's
//    own loads.surface tractions stay dead loads per reference area. Implicit coupling
//    checkpoints the full state (u, v, a, t). Every completed window adds a row to
//    <output dir>/interface-load.csv: the total force of the coupled load as applied.
// --standalone runs solid-fe with the loads of its settings (participant defaults to "Solid").
// Exit codes: 0 success, 1 run-time error (systole::Error), 2 configuration error
// (systole::guardedMain).
#include "common/Error.hpp"
#include "common/GuardedMain.hpp"
#include "common/Log.hpp"
#include "common/yaml/SceneParticipant.hpp"
#include "common/fem/PetscSession.hpp"
#include "solid-solver/fe/SolidFeCase.hpp"
#include "solid-solver/model/TubeWall1d.hpp"
#include "systole/Participant.hpp"

#include <cstdlib>
#include <string>
#include <vector>

namespace {

constexpr const char* usage =
    "usage: systole-solid --scene FILE --participant NAME [--check] | --standalone FILE "
    "[--participant NAME] [--output DIR]";

struct CommandLine {
  std::string scene, participant, output;
  bool check = false, standalone = false;
};

CommandLine parse(int argc, char** argv) {
  CommandLine result;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--check") {
      result.check = true;
    } else if (arg == "--output" && i + 1 < argc) {
      result.output = argv[++i];
    } else if ((arg == "--scene" || arg == "--participant" || arg == "--standalone") && i + 1 < argc) {
      (arg == "--participant" ? result.participant : result.scene) = argv[++i];
      result.standalone = result.standalone || arg == "--standalone";
    } else {
      throw systole::ConfigError("unknown or incomplete argument '" + arg + "'; " + usage);
    }
  }
  if (result.standalone && result.participant.empty()) result.participant = "Solid";
  if (result.scene.empty() || result.participant.empty()) throw systole::ConfigError(usage);
  return result;
}

// This process's place among the participant's ranks, as mpirun sets it; 0 of 1 when alone.
int envInt(const char* key, int fallback) {
  const char* value = std::getenv(key);
  return value && *value ? std::atoi(value) : fallback;
}

void runTubeWall(const CommandLine& args, const std::string& meshName,
                 const systole::solid::TubeWall1dSettings& settings) {
  // On N ranks (participants.NAME.ranks) the wall is really split: the tube law is pointwise, so
  // each rank owns a contiguous share of the (outlet-first) vertex list and solves only that,
  // with no MPI between the ranks. The coupler joins the shares in rank order: the 1-rank mesh.
  const int rank = envInt("OMPI_COMM_WORLD_RANK", 0), size = envInt("OMPI_COMM_WORLD_SIZE", 1);
  const systole::solid::TubeWall1d wall(settings);
  const int total = wall.vertexCount();
  const int first = static_cast<int>(static_cast<long>(rank) * total / size);
  const int n = static_cast<int>(static_cast<long>(rank + 1) * total / size) - first;
  const std::vector<double> x = wall.vertexPositions();

  std::vector<double> coordinates;
  coordinates.reserve(3 * n);
  for (int j = first; j < first + n; ++j) {
    coordinates.insert(coordinates.end(), {x[total - 1 - j], wall.law().radius(), 0.0});
  }

  systole::Participant participant(args.participant, args.scene, rank, size);
  std::vector<systole::VertexID> ids(n);
  participant.setMeshVertices(meshName, coordinates, ids);

  std::vector<double> pressure(n, settings.wall.pressure);
  std::vector<double> area(n, settings.wall.area);
  if (participant.requiresInitialData()) {
    participant.writeData(meshName, "CrossSectionLength", ids, area);
  }
  participant.initialize();

  long steps = 0;
  while (participant.isCouplingOngoing()) {
    // The wall has no state: a checkpoint is empty, but the request must still be consumed.
    (void)participant.requiresWritingCheckpoint();
    const double dt = participant.getMaxTimeStepSize();
    participant.readData(meshName, "Pressure", ids, dt, pressure);
    wall.solve(pressure, area);
    participant.writeData(meshName, "CrossSectionLength", ids, area);
    participant.advance(dt);
    const bool repeat = participant.requiresReadingCheckpoint();
    ++steps;
    systole::log::debug("step ", steps, " dt ", dt, repeat ? " (window repeated)" : "",
                        " area at rank's first vertex ", area[0], " at its last ", area[n - 1]);
  }
  participant.finalize();
}

// A coupled solid-fe needs its interface group; checked by --check too, before any mesh is read.
void requireInterface(const CommandLine& args, const systole::solid::SolidFeSettings& settings) {
  if (settings.interfaceGroup.empty())
    throw systole::ConfigError(args.scene + ": participants." + args.participant +
                               ".settings.interface: name the boundary group coupled to the fluid");
}

// Coupled solid-fe: interface nodes are the coupling vertices (pre: requireInterface).
void runSolidFe(const CommandLine& args, const std::string& meshName,
                const systole::solid::SolidFeSettings& settings) {
  using namespace systole;
  solid::SolidFeCase problem(settings);
  auto& model = problem.model();
  auto& integrator = problem.integrator();
  const int dim = model.dimension();
  const solid::SurfaceLoadKind kind = settings.readData;
  const std::string readName = solid::dataNameOf(kind);
  // Pressure and Traction act on the deformed surface (the reference one for linear-elastic).
  const int load = model.addSurfaceLoad(settings.interfaceGroup, kind, !settings.material.geometricallyLinear(),
                                        std::vector<double>(kind == solid::SurfaceLoadKind::Pressure ? 1 : dim, 0.0));
  problem.recordInterfaceLoad(load);
  const std::vector<int> nodes = model.surfaceLoad(load).nodes;
  const int per = model.surfaceLoad(load).valuesPerNode(dim);
  const int n = static_cast<int>(nodes.size());
  std::vector<double> coordinates(3 * n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) coordinates[3 * i + k] = model.mesh().coordinates[3 * nodes[i] + k];

  Participant participant(args.participant, args.scene);
  std::vector<VertexID> ids(n);
  participant.setMeshVertices(meshName, coordinates, ids);
  // The interface's faces, for nearest-projection and pressure-to-force: its facets as linear
  // pieces over the vertices (edges in 2D, triangles and quads in 3D), normals out of the solid.
  {
    const solid::SurfacePieces pieces = model.surfacePieces(load);
    std::vector<VertexID> edges, triangles, quads;
    for (const auto& e : pieces.edges)
      for (int v : e) edges.push_back(ids[v]);
    for (const auto& t : pieces.triangles)
      for (int v : t) triangles.push_back(ids[v]);
    for (const auto& q : pieces.quads)
      for (int v : q) quads.push_back(ids[v]);
    if (!edges.empty()) participant.setMeshEdges(meshName, edges);
    if (!triangles.empty()) participant.setMeshTriangles(meshName, triangles);
    if (!quads.empty()) participant.setMeshQuads(meshName, quads);
  }
  const int readDim = participant.getDataDimensions(meshName, readName);
  const int writeDim = participant.getDataDimensions(meshName, "Displacement");
  const bool writeDelta = participant.writesData(meshName, "DisplacementDelta");
  if (readDim < per)
    throw ConfigError(args.scene + ": " + readName + " must have " + std::to_string(per) + " components");
  std::vector<double> readValues(static_cast<std::size_t>(n) * readDim, 0.0);
  std::vector<double> displacement(static_cast<std::size_t>(n) * writeDim, 0.0);
  std::vector<double> delta(writeDelta ? displacement.size() : 0, 0.0);
  auto gatherDisplacement = [&](const Eigen::VectorXd& u, std::vector<double>& out) {
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < writeDim; ++k) out[i * writeDim + k] = k < dim ? u[nodes[i] * dim + k] : 0.0;
  };
  if (participant.requiresInitialData()) {
    participant.writeData(meshName, "Displacement", ids, displacement);
    if (writeDelta) participant.writeData(meshName, "DisplacementDelta", ids, delta);
  }
  participant.initialize();

  solid::SolidState checkpoint = integrator.state();
  Eigen::VectorXd windowStart = integrator.state().u; // DisplacementDelta's reference
  int output = 0;
  problem.writeOutput(output);
  while (participant.isCouplingOngoing()) {
    if (participant.requiresWritingCheckpoint()) checkpoint = integrator.state();
    const double dt = participant.getMaxTimeStepSize();
    participant.readData(meshName, readName, ids, dt, readValues);
    auto& values = model.surfaceLoad(load).values;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < per; ++k) values[i * per + k] = readValues[i * readDim + k];
    integrator.step(dt);
    gatherDisplacement(integrator.state().u, displacement);
    participant.writeData(meshName, "Displacement", ids, displacement);
    if (writeDelta) {
      gatherDisplacement(integrator.state().u - windowStart, delta);
      participant.writeData(meshName, "DisplacementDelta", ids, delta);
    }
    participant.advance(dt);
    if (participant.requiresReadingCheckpoint()) {
      integrator.restore(checkpoint);
    } else if (participant.isTimeWindowComplete()) {
      windowStart = integrator.state().u;
      problem.writeOutput(++output);
    }
  }
  participant.finalize();
}

} // namespace

int main(int argc, char** argv) {
  return systole::guardedMain([&] {
    const CommandLine args = parse(argc, argv);
    systole::log::setTag(args.participant + ":0");
    const auto scene = systole::yaml::Settings::loadFile(args.scene);
    const auto entry = systole::findSceneParticipant(scene, args.participant);
    if (entry.model == "solid-fe" || args.standalone) {
      systole::log::setTag(args.participant + ":" + std::to_string(systole::fem::worldRank()));
      auto settings = systole::solid::SolidFeSettings::fromScene(scene, args.participant);
      if (!args.output.empty()) settings.outputDir = args.output;
      if (!args.standalone) requireInterface(args, settings);
      if (args.check) return 0;
      if (args.standalone) {
        systole::solid::SolidFeCase problem(settings);
        systole::solid::runStandalone(problem);
      } else {
        runSolidFe(args, entry.mesh, settings);
      }
      return 0;
    }
    // The mesh name is all this needs beyond the settings; fromScene throws every problem found.
    const auto settings = systole::solid::TubeWall1dSettings::fromScene(scene, args.participant);
    if (args.check) return 0;
    runTubeWall(args, entry.mesh, settings);
    return 0;
  });
}
