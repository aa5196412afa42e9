#pragma once
// One exchanged field (one `coupling.exchange` entry) and its iteration history, all on the
// writer's mesh. Readers receive `sent` mapped onto their mesh (converted to nodal forces first
// when the exchange says `convert: pressure-to-force`).
#include "coupler/config/Scene.hpp"
#include "coupler/mapping/Mapping.hpp"
#include "coupler/mapping/PressureToForce.hpp"
#include "coupler/mesh/Mesh.hpp"
#include "common/protocol/Messages.hpp"

#include <Eigen/Core>

#include <memory>

namespace systole::scheme {

struct CouplingData {
  config::ExchangeSettings settings;
  const mesh::Mesh* source = nullptr; ///< writer's mesh (owned by the daemon)
  const mesh::Mesh* target = nullptr; ///< reader's mesh
  std::unique_ptr<mapping::Mapping> mapping;
  std::unique_ptr<mapping::PressureToForce> toForce; ///< set for convert: pressure-to-force

  Eigen::VectorXd output;         ///< the writer's latest values
  Eigen::VectorXd previousOutput; ///< the writer's values one iteration earlier
  Eigen::VectorXd sent;           ///< what readers get (after acceleration)
  /// The converged output of the window before the last (empty until two windows ended): the
  /// linear predictor's second level.
  Eigen::VectorXd olderConverged;

  /// Sizes the vectors (zeros) once the meshes are known.
  void allocate();
  std::size_t sourceSize() const { return settings.dimension * source->vertexCount(); }
  /// `sent` (converted, if the exchange says so), mapped onto the reader's mesh, as a protocol
  /// block of settings.readData with settings.readDimension values per vertex.
  protocol::DataBlock mappedForReader() const;
  /// Copies a block the writer sent into `output` after checking mesh, size and finiteness.
  /// Throws DataError naming participant, data, vertex and window.
  void acceptFromWriter(const protocol::DataBlock& block, long window);
};

} // namespace systole::scheme
