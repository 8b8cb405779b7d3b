// hamr-loopback-bind: a preload library (LD_PRELOAD) that keeps a program's
// sockets on loopback. Its bind() takes an IPv4 or IPv6 "any" address
// (0.0.0.0, ::) for the loopback address of the same family (127.0.0.1,
// ::1), port unchanged, and passes every other bind() on as it is.
//
// What it is for: rcssserver has no option for the address it listens on
// and binds every socket (its three well-known ports and one per client) to
// 0.0.0.0; the manager starts it with this library preloaded so a match it
// runs answers only on 127.0.0.1, as hamr-sim does (docs/rcssserver.md).
// A program that binds a given address, or never binds, is unaffected.
#include <dlfcn.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>

namespace {

using BindFunction = int (*)(int, const sockaddr*, socklen_t);

// The C library's bind(), found once.
BindFunction next_bind() {
  static const BindFunction next = [] {
    void* symbol = ::dlsym(RTLD_NEXT, "bind");
    BindFunction function = nullptr;
    static_assert(sizeof(function) == sizeof(symbol));
    std::memcpy(&function, &symbol, sizeof(function));
    return function;
  }();
  return next;
}

int call_next(int fd, const sockaddr* address, socklen_t length) {
  const BindFunction next = next_bind();
  if (next == nullptr) {
    errno = ENOSYS;
    return -1;
  }
  return next(fd, address, length);
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int bind(int fd, const sockaddr* address,
                                                           socklen_t length) {
  if (address != nullptr && address->sa_family == AF_INET && length >= sizeof(sockaddr_in)) {
    sockaddr_in ipv4{};
    std::memcpy(&ipv4, address, sizeof(ipv4));
    if (ipv4.sin_addr.s_addr == htonl(INADDR_ANY)) {
      ipv4.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      return call_next(fd, reinterpret_cast<const sockaddr*>(&ipv4), sizeof(ipv4));
    }
  }
  if (address != nullptr && address->sa_family == AF_INET6 && length >= sizeof(sockaddr_in6)) {
    sockaddr_in6 ipv6{};
    std::memcpy(&ipv6, address, sizeof(ipv6));
    if (std::memcmp(&ipv6.sin6_addr, &in6addr_any, sizeof(in6_addr)) == 0) {
      ipv6.sin6_addr = in6addr_loopback;
      return call_next(fd, reinterpret_cast<const sockaddr*>(&ipv6), sizeof(ipv6));
    }
  }
  return call_next(fd, address, length);
}
