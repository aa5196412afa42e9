#include "CouplerAddress.hpp"

#include "common/Error.hpp"
#include "common/transport/RunTokenSource.hpp"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>

namespace systole::adapter {

namespace {
std::string env(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}
} // namespace

CouplerAddress findCoupler(const config::Scene& scene) {
  CouplerAddress found{env("SYSTOLE_COUPLER"), transport::runTokenFromEnvironment()};
  if (!found.address.empty()) return found;
  const std::string path = config::runDirectory(scene.output).addressFile();
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<long long>(scene.coupler.connectTimeout * 1000));
  while (true) {
    std::ifstream in(path);
    CouplerAddress fromFile;
    if (in >> fromFile.address >> fromFile.token) {
      if (!found.token.empty()) fromFile.token = found.token; // an explicit token wins
      return fromFile;
    }
    if (std::chrono::steady_clock::now() > deadline)
      throw PeerError("no coupler found: " + path + " did not appear within " +
                      std::to_string(static_cast<int>(scene.coupler.connectTimeout)) +
                      " s (coupler.connect-timeout); start `systole-coupler " + scene.file +
                      "` first, or set SYSTOLE_COUPLER");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

} // namespace systole::adapter
