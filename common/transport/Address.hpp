#pragma once
#include <string>

namespace systole::transport {

/// A parsed "tcp://HOST:PORT": HOST a name or IPv4 address (letters, digits, '.', '-') or an
/// IPv6 address in brackets ("tcp://[::1]:7000"; `host` holds it without them), PORT 0..65535.
/// The one parser of such addresses (scene, adapter, listener); UnixAddress and MpiPortAddress
/// below are the other two forms a coupler listens on. Throws systole::ConfigError
/// naming the text and what is wrong when malformed.
struct TcpAddress {
  std::string host;
  unsigned short port = 0;

  static TcpAddress parse(const std::string& text);
  /// Brackets an IPv6 host again, so that parse(toString()) gives the same address.
  std::string toString() const;
};

/// A parsed "unix:PATH" (a Unix-domain socket on this host). Throws systole::ConfigError naming
/// the text when malformed or when PATH is longer than a socket address holds.
struct UnixAddress {
  std::string path;

  static constexpr const char* kScheme = "unix:";
  static bool matches(const std::string& text) { return text.rfind(kScheme, 0) == 0; }
  static UnixAddress parse(const std::string& text);
  std::string toString() const { return kScheme + path; }
};

/// A parsed "mpi-port:NAME" (an MPI port the coupler opened, MPI_Open_port's name). Throws
/// systole::ConfigError naming the text when malformed.
struct MpiPortAddress {
  std::string port;

  static constexpr const char* kScheme = "mpi-port:";
  static bool matches(const std::string& text) { return text.rfind(kScheme, 0) == 0; }
  static MpiPortAddress parse(const std::string& text);
  std::string toString() const { return kScheme + port; }
};

} // namespace systole::transport
