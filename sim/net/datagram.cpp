#include "sim/net/datagram.hpp"

#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/un.h>

#include <cstddef>
#include <cstring>

#include "rcss/local_address.hpp"

namespace hamr::sim::net {

Endpoint local_welcome_name(std::uint16_t port) {
  const auto local = rcss::local_welcome_address(port);
  return Endpoint(local.data(), local.length);
}

Endpoint local_autobind_address() {
  const auto local = rcss::local_autobind_address();
  return Endpoint(local.data(), local.length);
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
