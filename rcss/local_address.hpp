#pragma once

#include <sys/socket.h>
#include <sys/un.h>

#include <cstdint>
#include <string>

namespace hamr::rcss {

// The address of hamr-sim's local transport (docs/simulator.md, Local
// transport), shared by the simulator, the robots and the manager: beside
// UDP port P the welcome socket is the AF_UNIX datagram name `hamr-rcss:P`
// in Linux's abstract namespace.
struct LocalAddress {
  sockaddr_un address{};
  socklen_t length = 0;

  [[nodiscard]] const sockaddr* data() const {
    return reinterpret_cast<const sockaddr*>(&address);
  }
};

// "hamr-rcss:P", the name without the abstract namespace's leading NUL.
[[nodiscard]] std::string local_welcome_name(std::uint16_t port);
// The welcome socket's address: a leading NUL, then the name; the length
// counts no trailing NUL.
[[nodiscard]] LocalAddress local_welcome_address(std::uint16_t port);
// The family alone: binding it lets the kernel name the socket (autobind),
// so that a server can answer a client.
[[nodiscard]] LocalAddress local_autobind_address();

}  // namespace hamr::rcss
