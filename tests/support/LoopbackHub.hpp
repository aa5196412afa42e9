#pragma once
// The coupler's side of a run without the daemon: a ParticipantHub on a loopback TCP listener, in
// the test's thread, so a test scripts the Steps itself. While it lives, $SYSTOLE_COUPLER and
// $SYSTOLE_TOKEN send the adapter's Participants (in other threads) to it.
#include "coupler/daemon/ParticipantHub.hpp"
#include "common/transport/IoThread.hpp"
#include "common/transport/SocketChannel.hpp"

#include <cstdlib>
#include <string>

namespace systole::test {

struct LoopbackHub {
  transport::Inbox inbox; // before the IoThread, which delivers into it
  transport::IoThread io{inbox};
  transport::SocketListener listener{io.context(), "tcp://127.0.0.1:0", inbox, {}};
  daemon::ParticipantHub hub;

  LoopbackHub(const config::Scene& scene, const std::string& token)
      : hub(scene, token, inbox, &listener) {
    ::setenv("SYSTOLE_COUPLER", listener.address().c_str(), 1);
    ::setenv("SYSTOLE_TOKEN", token.c_str(), 1);
  }
  ~LoopbackHub() {
    ::unsetenv("SYSTOLE_COUPLER");
    ::unsetenv("SYSTOLE_TOKEN");
  }
  LoopbackHub(const LoopbackHub&) = delete;
  LoopbackHub& operator=(const LoopbackHub&) = delete;
};

} // namespace systole::test
