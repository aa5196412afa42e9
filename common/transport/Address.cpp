#include "Address.hpp"

#include "../Error.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <sys/un.h>

namespace systole::transport {

TcpAddress TcpAddress::parse(const std::string& text) {
  const std::string scheme = "tcp://";
  auto fail = [&](const std::string& why) -> TcpAddress {
    throw ConfigError("address '" + text + "': " + why + " (expected tcp://HOST:PORT)");
  };
  if (text.rfind(scheme, 0) != 0) return fail("unknown scheme");
  const std::string rest = text.substr(scheme.size());
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0) return fail("no host or port");
  TcpAddress address;
  address.host = rest.substr(0, colon);
  const bool bracketed = address.host.size() >= 2 && address.host.front() == '[' && address.host.back() == ']';
  if (bracketed) address.host = address.host.substr(1, address.host.size() - 2);
  const auto allowed = [bracketed](char c) {
    if (bracketed) return std::isxdigit(static_cast<unsigned char>(c)) || c == ':' || c == '.';
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-';
  };
  if (address.host.empty() || !std::all_of(address.host.begin(), address.host.end(), allowed))
    return fail(bracketed ? "host '" + address.host + "' is not an IPv6 address"
                          : "host '" + address.host + "' is not a name or an address (an IPv6 one "
                                                      "goes in brackets: tcp://[::1]:PORT)");
  const std::string port = rest.substr(colon + 1);
  unsigned value = 0;
  auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || ec != std::errc() || end != port.data() + port.size() || value > 65535)
    return fail("port '" + port + "' is not a number in 0..65535");
  address.port = static_cast<unsigned short>(value);
  return address;
}

std::string TcpAddress::toString() const {
  const bool ipv6 = host.find(':') != std::string::npos;
  return "tcp://" + (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

UnixAddress UnixAddress::parse(const std::string& text) {
  if (!matches(text)) throw ConfigError("address '" + text + "': unknown scheme (expected unix:PATH)");
  UnixAddress address{text.substr(std::char_traits<char>::length(kScheme))};
  if (address.path.empty()) throw ConfigError("address '" + text + "': no path (expected unix:PATH)");
  constexpr std::size_t room = sizeof(sockaddr_un::sun_path) - 1;
  if (address.path.size() > room)
    throw ConfigError("socket path " + address.path + " has " + std::to_string(address.path.size()) +
                      " characters, over the " + std::to_string(room) +
                      " a Unix socket address holds; use a shorter output.dir, or listen on "
                      "tcp://127.0.0.1:0");
  return address;
}

MpiPortAddress MpiPortAddress::parse(const std::string& text) {
  if (!matches(text))
    throw ConfigError("address '" + text + "' is not an MPI port (expected mpi-port:NAME)");
  MpiPortAddress address{text.substr(std::char_traits<char>::length(kScheme))};
  if (address.port.empty()) throw ConfigError("address '" + text + "': no port name (expected mpi-port:NAME)");
  return address;
}

} // namespace systole::transport
