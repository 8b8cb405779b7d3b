#include "sim/net/datagram.hpp"

#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/un.h>

#include <cstddef>
#include <cstring>

#include <fmt/format.h>

namespace hamr::sim::net {

Endpoint local_welcome_name(std::uint16_t port) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  // sun_path[0] stays NUL: an abstract name, gone with its socket.
  const auto name = fmt::format("hamr-rcss:{}", port);
  std::memcpy(address.sun_path + 1, name.data(), name.size());
  return Endpoint(&address, offsetof(sockaddr_un, sun_path) + 1 + name.size());
}

Endpoint local_autobind_address() {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  return Endpoint(&address, sizeof(sa_family_t));
}

bool is_local(const Endpoint& endpoint) { return endpoint.data()->sa_family == AF_UNIX; }

std::uint16_t udp_port(const Endpoint& endpoint) {
  if (endpoint.data()->sa_family != AF_INET || endpoint.size() < sizeof(sockaddr_in)) {
    return 0;
  }
  sockaddr_in address{};
  std::memcpy(&address, endpoint.data(), sizeof(address));
  return ntohs(address.sin_port);
}

}  // namespace hamr::sim::net
