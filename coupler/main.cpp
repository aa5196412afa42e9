// systole-coupler SCENE — the coupling daemon. Exit codes: 0 done, 1 the run failed, 2 the scene
// is invalid. The run token comes from $SYSTOLE_TOKEN or $SYSTOLE_TOKEN_FILE (set by `systole run`)
// or is generated.
#include "coupler/config/SceneLoader.hpp"
#include "coupler/daemon/Coupler.hpp"
#include "common/Error.hpp"
#include "common/Log.hpp"
#include "common/transport/BufferMemory.hpp"
#include "common/transport/MpiEngine.hpp"
#include "common/transport/RunTokenSource.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>

namespace {
std::string makeToken() {
  std::random_device random;
  std::string token;
  const char* hex = "0123456789abcdef";
  for (int i = 0; i < 32; ++i) token += hex[random() % 16];
  return token;
}
} // namespace

int main(int argc, char** argv) {
  systole::log::setTag("coupler");
  systole::transport::keepFreedMemory();
  if (argc != 2 || std::strcmp(argv[1], "--help") == 0) {
    std::fprintf(stderr, "usage: systole-coupler SCENE.yaml\n");
    return argc == 2 ? 0 : 2;
  }
  try {
    const auto scene = systole::config::loadScene(argv[1]);
    const std::string token = systole::transport::runTokenFromEnvironment();
    systole::daemon::Coupler coupler(scene, token.empty() ? makeToken() : token);
    const int code = coupler.run();
    systole::transport::MpiEngine::shutdown(code); // mpi-port only; bounded
    return code;
  } catch (const systole::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    systole::log::error(e.what());
    systole::transport::MpiEngine::shutdown(1);
    return 1;
  }
}
