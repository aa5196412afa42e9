#include "coupler/acceleration/AccelerationFactory.hpp"

#include "common/Error.hpp"
#include "coupler/acceleration/AitkenRelaxation.hpp"
#include "coupler/acceleration/ConstantRelaxation.hpp"
#include "coupler/acceleration/IqnIls.hpp"
#include "coupler/acceleration/IqnImvj.hpp"

#include <string>

namespace systole::acceleration {

std::unique_ptr<Acceleration> makeAcceleration(const config::AccelerationSettings& settings,
                                               std::vector<Eigen::Index> blocks) {
  if (blocks.empty()) blocks.push_back(0); // sized on first use is not needed: one block
  auto preconditioner = [&] {
    return Preconditioner(settings.preconditioner, blocks, settings.preconditionerFactors);
  };
  QuasiNewtonSettings qn{settings.initialRelaxation, settings.columns, settings.reuseWindows,
                         settings.filter, settings.filterLimit, settings.complementRelaxation};
  switch (settings.method) {
  case config::AccelerationMethod::None: return nullptr;
  case config::AccelerationMethod::Constant:
    return std::make_unique<ConstantRelaxation>(settings.relaxation);
  case config::AccelerationMethod::Aitken:
    return std::make_unique<AitkenRelaxation>(settings.initialRelaxation, preconditioner());
  case config::AccelerationMethod::IqnIls:
    return std::make_unique<IqnIls>(qn, preconditioner());
  case config::AccelerationMethod::IqnImvj:
    return std::make_unique<IqnImvj>(qn, preconditioner(), settings.restart, settings.chunkWindows);
  }
  // No default above, so the compiler warns when a new method is added but not handled here.
  throw ConfigError("unknown acceleration method " +
                    std::to_string(static_cast<int>(settings.method)) +
                    "; supported: none, constant, aitken, iqn-ils, iqn-imvj");
}

} // namespace systole::acceleration
