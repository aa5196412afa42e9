#include "solid-solver/fe/SolidFeCase.hpp"

#include "common/Error.hpp"
#include "common/Log.hpp"
#include "common/fem/GmshMesh.hpp"
#include "common/fem/PetscSession.hpp"

#include <mpi.h>

#include <filesystem>

namespace systole::solid {
namespace {

fem::Mesh loadMesh(const SolidFeSettings& s) {
  const std::string extension = std::filesystem::path(s.meshFile).extension().string();
  if (extension == ".msh" && s.meshSize == 0 && s.meshOrder == 1) return fem::readGmshMesh(s.meshFile);
  return fem::generateGmshMesh(s.meshFile, s.meshOrder, s.meshSize);
}

void requireSize(const std::vector<double>& values, int dim, const std::string& what) {
  if (static_cast<int>(values.size()) != dim)
    throw ConfigError(what + ": give " + std::to_string(dim) + " components for this " +
                      std::to_string(dim) + "D mesh (got " + std::to_string(values.size()) + ")");
}

} // namespace

SolidFeCase::SolidFeCase(const SolidFeSettings& settings) : settings_(settings) {
  settings_.material.check("settings.material");
  model_ = std::make_unique<SolidModel>(loadMesh(settings_), settings_.material);
  const int dim = model_->dimension();
  for (const auto& bc : settings_.boundary) {
    if (bc.type == "symmetry") {
      model_->symmetryGroup(bc.group);
    } else {
      for (int k = 0; k < dim; ++k) model_->fixGroup(bc.group, k, 0.0);
    }
  }
  if (!settings_.gravity.empty()) {
    requireSize(settings_.gravity, dim, "settings.loads.gravity");
    model_->setGravity(Eigen::Map<const Eigen::VectorXd>(settings_.gravity.data(), dim));
  }
  for (const auto& load : settings_.surfaceLoads) {
    if (load.kind != SurfaceLoadKind::Pressure)
      requireSize(load.value, dim, "settings.loads.surface '" + load.group + "'");
    model_->addSurfaceLoad(load.group, load.kind,
                           load.follower && !settings_.material.geometricallyLinear(), load.value);
  }
  if (!settings_.interfaceGroup.empty()) (void)model_->mesh().group(settings_.interfaceGroup, dim - 1);
  const int ranks = fem::worldSize();
  if (ranks > 1) {
    // Many ranks: each assembles its part, PETSc sums and solves over all of them.
    const std::string& kind = settings_.integrator.linearSolver.kind;
    if (kind == "cholmod" || kind == "umfpack")
      throw ConfigError("settings.linear-solver.type: " + kind + " runs on one rank only; with " +
                        std::to_string(ranks) + " ranks use type: petsc");
    settings_.integrator.linearSolver.kind = "petsc-mpi";
    // Every rank meshes the geometry itself: the meshes must be identical.
    double local[2] = {static_cast<double>(model_->mesh().nodeCount()), 0.0};
    for (double x : model_->mesh().coordinates) local[1] += x;
    double lo[2], hi[2];
    MPI_Allreduce(local, lo, 2, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
    MPI_Allreduce(local, hi, 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    if (lo[0] != hi[0] || lo[1] != hi[1])
      throw DataError(settings_.meshFile + ": the ranks built different meshes (" +
                      std::to_string(lo[0]) + " vs " + std::to_string(hi[0]) +
                      " nodes); give a .msh file instead of a .geo");
    model_->setOwnership(fem::worldRank(), ranks);
  }
  integrator_ = std::make_unique<TimeIntegrator>(*model_, settings_.integrator);
  if (fem::worldRank() != 0) return; // rank 0 writes the output
  if (settings_.fieldsEvery > 0)
    fields_ = std::make_unique<fem::XdmfWriter>(settings_.outputDir + "/fields", model_->mesh());
  if (!settings_.watch.empty()) {
    std::vector<std::string> columns{"ux", "uy"};
    if (dim == 3) columns.push_back("uz");
    watch_ = std::make_unique<fem::WatchPointWriter>(settings_.outputDir, model_->mesh(),
                                                     settings_.watch, columns);
    for (std::size_t p = 0; p < settings_.watch.size(); ++p)
      if (watch_->distanceOf(static_cast<int>(p)) > 0)
        log::warning("watch point '", settings_.watch[p].name, "' reads the nearest node, ",
                     watch_->distanceOf(static_cast<int>(p)), " m away");
  }
}

void SolidFeCase::writeOutput(int index) {
  const auto& state = integrator_->state();
  std::vector<double> u(state.u.data(), state.u.data() + state.u.size());
  if (watch_) watch_->write(state.time, u);
  if (fields_ && index % settings_.fieldsEvery == 0) {
    std::vector<double> v(state.v.data(), state.v.data() + state.v.size());
    const int dim = model_->dimension();
    fields_->write(state.time, {{"displacement", dim, &u}, {"velocity", dim, &v}});
  }
  if (interfaceLoadFile_) {
    const Eigen::Vector3d f = model_->loadResultant(interfaceLoad_, state.u);
    *interfaceLoadFile_ << state.time << ',' << f.x() << ',' << f.y() << ',' << f.z() << '\n' << std::flush;
  }
}

void SolidFeCase::recordInterfaceLoad(int index) {
  interfaceLoad_ = index;
  if (fem::worldRank() != 0) return; // rank 0 writes the output
  const std::string path = settings_.outputDir + "/interface-load.csv";
  std::filesystem::create_directories(settings_.outputDir);
  interfaceLoadFile_ = std::make_unique<std::ofstream>(path);
  if (!*interfaceLoadFile_) throw Error(path + ": cannot create the file (is the output directory writable?)");
  interfaceLoadFile_->precision(17);
  *interfaceLoadFile_ << "time,fx,fy,fz\n";
}

int runStandalone(SolidFeCase& problem) {
  auto& integrator = problem.integrator();
  const auto& s = problem.settings();
  problem.writeOutput(0);
  if (s.integrator.scheme == TimeScheme::Static) {
    const NewtonResult r = integrator.solveStaticIncrementally(s.loadSteps);
    log::info("static solution: ", r.iterations, " Newton iterations in ", s.loadSteps, " load steps");
    problem.writeOutput(0);
    return 1;
  }
  if (!(s.timeStep > 0) || !(s.endTime > 0))
    throw ConfigError("a dynamic solid-fe run needs time.window (the step) and time.end > 0 in the scene");
  const int steps = static_cast<int>(std::llround(s.endTime / s.timeStep));
  for (int n = 1; n <= steps; ++n) {
    const NewtonResult r = integrator.step(s.timeStep);
    log::debug("step ", n, " t ", integrator.state().time, " newton ", r.iterations);
    problem.writeOutput(n);
  }
  return steps;
}

} // namespace systole::solid
