#pragma once
#include "coupler/config/Scene.hpp"

#include <string>

namespace systole::adapter {

struct CouplerAddress {
  std::string address; ///< tcp://HOST:PORT or mpi-port:NAME
  std::string token;
};

/// $SYSTOLE_COUPLER and the run token ($SYSTOLE_TOKEN or $SYSTOLE_TOKEN_FILE, see
/// transport::runTokenFromEnvironment) when set; else the coupler's address file in the output dir,
/// waited for up to coupler.connect-timeout. Throws PeerError naming the file on expiry.
CouplerAddress findCoupler(const config::Scene& scene);

} // namespace systole::adapter
