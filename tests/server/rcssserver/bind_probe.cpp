// bind-probe: binds a UDP socket to the "any" address of IPv4 and of IPv6
// (port 0) and prints the address each one got, one line each:
// "ipv4 0.0.0.0", "ipv6 ::" (or "ipv6 none" without IPv6). The loopback
// bind test runs it with and without hamr-loopback-bind preloaded.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>

namespace {

void probe_ipv4() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  socklen_t length = sizeof(address);
  char text[INET_ADDRSTRLEN] = "?";
  if (fd >= 0 && ::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0) {
    ::inet_ntop(AF_INET, &address.sin_addr, text, sizeof(text));
  }
  std::printf("ipv4 %s\n", text);
  ::close(fd);
}

void probe_ipv6() {
  const int fd = ::socket(AF_INET6, SOCK_DGRAM, 0);
  if (fd < 0) {
    std::printf("ipv6 none\n");
    return;
  }
  sockaddr_in6 address{};
  address.sin6_family = AF_INET6;
  address.sin6_addr = in6addr_any;
  socklen_t length = sizeof(address);
  char text[INET6_ADDRSTRLEN] = "?";
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0) {
    ::inet_ntop(AF_INET6, &address.sin6_addr, text, sizeof(text));
  } else {
    // No IPv6 loopback (IPv6 disabled): nothing to check.
    std::printf("ipv6 none\n");
    ::close(fd);
    return;
  }
  std::printf("ipv6 %s\n", text);
  ::close(fd);
}

}  // namespace

int main() {
  probe_ipv4();
  probe_ipv6();
  return 0;
}
