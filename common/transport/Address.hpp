#pragma once
#include <string>

namespace systole::transport {

/// A parsed "tcp://HOST:PORT". Throws systole::ConfigError naming the text when malformed.
struct TcpAddress {
  std::string host;
  unsigned short port = 0;

  static TcpAddress parse(const std::string& text);
  std::string toString() const { return "tcp://" + host + ":" + std::to_string(port); }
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

} // namespace systole::transport
