#pragma once
// What the coupler listens with, whatever the transport: accepted connections arrive as Connected
// events in the Inbox given at construction.
#include <string>

namespace systole::transport {

class Listener {
public:
  virtual ~Listener() = default;
  /// Where participants connect: tcp://HOST:PORT, or mpi-port:NAME.
  virtual std::string address() const = 0;
  virtual void stop() = 0;
  /// A connection was refused or dropped before its handshake: a listener that accepts a counted
  /// number of connections (MPI ports) must wait for one more.
  virtual void expectAnother() {}
};

} // namespace systole::transport
