#include "fluid-solver/ns/ForceWriter.hpp"

#include "common/Error.hpp"

#include <algorithm>
#include <filesystem>

namespace systole::fluid::ns {

void ForceWriter::check(const std::vector<ForceOutput>& forces, const NavierStokesSolver& solver) {
  const FluidMesh& mesh = solver.mesh();
  const auto& conditions = solver.settings().boundaries;
  for (const auto& entry : forces)
    for (const auto& group : entry.groups) {
      if (!mesh.boundaries.count(group)) {
        std::string known;
        for (const auto& [name, facets] : mesh.boundaries) known += (known.empty() ? "" : ", ") + name;
        throw ConfigError(entry.key + ": no boundary group '" + group + "' in " + mesh.source +
                          "; the mesh has: " + (known.empty() ? "none" : known));
      }
      // The residual is the force only where the velocity is prescribed in full; elsewhere the
      // momentum equation is solved and its residual is zero.
      const bool prescribed = std::any_of(conditions.begin(), conditions.end(), [&](const auto& c) {
        return c.group == group && (c.kind == BoundaryCondition::Kind::Wall ||
                                    c.kind == BoundaryCondition::Kind::VelocityInlet);
      });
      if (!prescribed)
        throw ConfigError(entry.key + ": group '" + group + "' is not a wall (its velocity is not "
                          "prescribed, so it carries no residual force); list wall groups only");
    }
}

ForceWriter::ForceWriter(const std::string& dir, std::vector<ForceOutput> forces)
    : forces_(std::move(forces)) {
  std::filesystem::create_directories(dir);
  for (const auto& entry : forces_) {
    const std::string path = dir + "/forces-" + entry.name + ".csv";
    auto file = std::make_unique<std::ofstream>(path);
    if (!*file) throw Error(path + ": cannot create the forces file");
    *file << "time,fx,fy,fz\n";
    file->precision(17);
    files_.push_back(std::move(file));
  }
}

void ForceWriter::write(const NavierStokesSolver& solver) {
  for (std::size_t k = 0; k < forces_.size(); ++k) {
    const Eigen::Vector3d f = solver.force(forces_[k].groups);
    *files_[k] << solver.state().time << "," << f.x() << "," << f.y() << "," << f.z() << "\n";
    files_[k]->flush(); // a run stopped later keeps every row written so far
  }
}

} // namespace systole::fluid::ns
