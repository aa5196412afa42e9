#include "CouplingData.hpp"

#include "common/Error.hpp"

#include <cmath>

namespace systole::scheme {

void CouplingData::allocate() {
  output = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(sourceSize()));
  previousOutput = output;
  sent = output;
}

protocol::DataBlock CouplingData::mappedForReader() const {
  protocol::DataBlock block;
  block.mesh = settings.toMesh;
  block.data = settings.readData;
  block.dimension = settings.readDimension;
  block.values.resize(settings.readDimension * target->vertexCount());
  std::span<const double> values(sent.data(), static_cast<std::size_t>(sent.size()));
  std::vector<double> forces;
  if (toForce) {
    forces.resize(3 * source->vertexCount());
    toForce->apply(values, forces);
    values = forces;
  }
  mapping->map(values, block.values, settings.readDimension);
  return block;
}

void CouplingData::acceptFromWriter(const protocol::DataBlock& block, long window) {
  const std::string who = "participant '" + settings.from + "'";
  if (block.dimension != settings.dimension || block.values.size() != sourceSize())
    throw DataError(who + " sent " + std::to_string(block.values.size()) + " values of " +
                    settings.data + " on mesh " + block.mesh + ", expected " +
                    std::to_string(sourceSize()) + " (" + std::to_string(settings.dimension) +
                    " x " + std::to_string(source->vertexCount()) + " vertices)");
  for (std::size_t i = 0; i < block.values.size(); ++i)
    if (!std::isfinite(block.values[i]))
      throw DataError(who + " wrote a non-finite value (" + std::to_string(block.values[i]) +
                      ") of " + settings.data + " at vertex " +
                      std::to_string(i / settings.dimension) + " of mesh " + block.mesh +
                      " in window " + std::to_string(window + 1) +
                      "; the solver diverged: reduce the window size or use stronger relaxation");
  output = Eigen::Map<const Eigen::VectorXd>(block.values.data(),
                                             static_cast<Eigen::Index>(block.values.size()));
}

} // namespace systole::scheme
